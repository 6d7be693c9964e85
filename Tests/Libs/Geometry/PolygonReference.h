// Whether a pixel centre lies inside a polygon, by definition and independently of
// Libs/Geometry/PolygonScan.h: the centre tested against every edge (crossing number,
// even-odd), corners snapped to 1/256 pixel as scanPolygon snaps them, in exact integers.
// The reference of the scan-conversion and polygon-histogram tests.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace tessera::test
{
/** Is the centre (x + 1/2, y + 1/2) of pixel (x, y) inside `polygon`? */
inline bool referenceInside(const std::vector<Eigen::Vector2f>& polygon, int x, int y)
{
  const auto snap = [](float c)
  { return static_cast<std::int64_t>(std::llround(static_cast<double>(std::clamp(c, -1e6f, 1e6f)) * 256.0)); };
  const std::int64_t px = x * 256 + 128, py = y * 256 + 128;
  bool inside = false;
  for(std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    std::int64_t xi = snap(polygon[i].x()), yi = snap(polygon[i].y());
    std::int64_t xj = snap(polygon[j].x()), yj = snap(polygon[j].y());
    if((yi > py) == (yj > py))
      continue;
    if(yi > yj)
    {
      std::swap(xi, xj);
      std::swap(yi, yj);
    }
    // The edge crosses the centre's row strictly right of it: xi + (xj - xi)(py - yi)/(yj - yi) > px.
    if((xi - px) * (yj - yi) + (xj - xi) * (py - yi) > 0)
      inside = !inside;
  }
  return inside;
}
} // namespace tessera::test
