// A precomputed map of the distance from every point of the carpet to the nearest field
// marking (FieldModel): what the SelfLocator's line-point sensor model reads hundreds of
// times a frame, so it is a grid lookup instead of a search over every marking.
#pragma once

#include "Tools/Field/FieldModel.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace tessera
{
class LineDistanceMap
{
public:
  LineDistanceMap() = default;
  /** The map over the carpet plus `margin` on every side, in cells of `cellSize` (m). */
  LineDistanceMap(const FieldModel& field, float cellSize = 0.02f, float margin = 0.5f);

  /**
   * Distance (m) from a field point to the nearest marking, bilinear between cell centres:
   * within cellSize / sqrt(2) of the exact value on the map (distance is 1-Lipschitz).
   * Outside the map, the value at the nearest border point plus the way to it.
   */
  float distance(const Eigen::Vector2f& point) const
  {
    float gx = (point.x() - origin.x()) * inverseCell - 0.5f;
    float gy = (point.y() - origin.y()) * inverseCell - 0.5f;
    float outside = 0.f;
    if(gx < 0.f || gy < 0.f || gx > maxX || gy > maxY)
    {
      const float cx = std::clamp(gx, 0.f, maxX), cy = std::clamp(gy, 0.f, maxY);
      outside = std::hypot(gx - cx, gy - cy) * cellSize_;
      gx = cx;
      gy = cy;
    }
    const int x0 = std::min(static_cast<int>(gx), width - 2), y0 = std::min(static_cast<int>(gy), height - 2);
    const float fx = gx - static_cast<float>(x0), fy = gy - static_cast<float>(y0);
    const float* row =
        &cells[static_cast<std::size_t>(y0) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x0)];
    const float top = row[0] + fx * (row[1] - row[0]);
    const float bottom = row[width] + fx * (row[width + 1] - row[width]);
    return top + fy * (bottom - top) + outside;
  }

  float cellSize() const { return cellSize_; }
  int columns() const { return width; }
  int rows() const { return height; }
  bool empty() const { return cells.empty(); }

private:
  Eigen::Vector2f origin = Eigen::Vector2f::Zero(); // lower left corner of cell (0, 0)
  float cellSize_ = 0.02f, inverseCell = 50.f;
  int width = 0, height = 0;
  float maxX = 0.f, maxY = 0.f; // largest grid coordinates of cell centres
  std::vector<float> cells;     // row-major, y rows
};
} // namespace tessera
