// Where the field ends in the image: per scan column the top of the carpet seen from the
// bottom up (lower where a robot or the ball stands on the field), and the upper convex
// hull over those points, which bridges such obstacles and follows the carpet's edge.
// Image coordinates: x right, y down, pixel (i, j) covers [i, i + 1) x [j, j + 1).
#pragma once

#include "Framework/Representation.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

namespace tessera
{
struct FieldBoundary
{
  // One entry a scan column, left to right: x of the column, y of the carpet's top edge
  // (the upper edge of its topmost green pixel); y = image height where the column sees
  // no carpet at all.
  std::vector<Eigen::Vector2f> columns;
  // The upper convex hull over the columns that see carpet, left to right.
  std::vector<Eigen::Vector2f> hull;
  bool isValid = false; // false: no carpet in this image (or no camera matrix)
  int imageHeight = 0;
  double timestamp = 0.0;

  /** The hull's y at x: interpolated, extended flat past its ends; imageHeight when invalid. */
  float yAt(float x) const
  {
    if(!isValid || hull.empty())
      return static_cast<float>(imageHeight);
    if(x <= hull.front().x())
      return hull.front().y();
    for(std::size_t i = 1; i < hull.size(); ++i)
      if(x <= hull[i].x())
      {
        const Eigen::Vector2f& a = hull[i - 1];
        const Eigen::Vector2f& b = hull[i];
        return b.x() > a.x() ? a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x()) : b.y();
      }
    return hull.back().y();
  }

  /**
   * The lowest carpet top of the scan columns within `radius` pixels of x, and of the two
   * around x in any case: a pixel below it has carpet under it in all those columns, so it
   * is neither on nor right beside an obstacle standing there.
   */
  float obstacleFreeYAt(float x, float radius = 0.f) const
  {
    if(!isValid || columns.empty())
      return static_cast<float>(imageHeight);
    // The columns are sorted by x: the first at or right of x, the one before it, and
    // whatever else lies within the radius.
    const auto first = std::lower_bound(columns.begin(), columns.end(), x,
                                        [](const Eigen::Vector2f& c, float value) { return c.x() < value; });
    float y = 0.f;
    if(first != columns.end())
      y = std::max(y, first->y());
    if(first != columns.begin())
      y = std::max(y, std::prev(first)->y());
    for(auto c = first; c != columns.end() && c->x() - x <= radius; ++c)
      y = std::max(y, c->y());
    for(auto c = first; c != columns.begin() && x - std::prev(c)->x() <= radius; --c)
      y = std::max(y, std::prev(c)->y());
    return y;
  }
};
TESSERA_REPRESENTATION(FieldBoundary, columns, hull, isValid, imageHeight, timestamp)
} // namespace tessera
