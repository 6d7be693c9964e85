#include "Tools/Field/LineDistanceMap.h"

#include <stdexcept>
#include <string>

namespace tessera
{
LineDistanceMap::LineDistanceMap(const FieldModel& field, float cellSize, float margin)
    : cellSize_(cellSize), inverseCell(1.f / cellSize)
{
  if(!(cellSize > 0.f) || margin < 0.f)
    throw std::invalid_argument("LineDistanceMap: cell size must be positive and the margin not negative (cellSize " +
                                std::to_string(cellSize) + ", margin " + std::to_string(margin) + ")");
  const float halfX = field.carpetHalfLength + margin, halfY = field.carpetHalfWidth + margin;
  width = std::max(2, static_cast<int>(std::ceil(2.f * halfX / cellSize)));
  height = std::max(2, static_cast<int>(std::ceil(2.f * halfY / cellSize)));
  origin = {-0.5f * cellSize * static_cast<float>(width), -0.5f * cellSize * static_cast<float>(height)};
  maxX = static_cast<float>(width - 1);
  maxY = static_cast<float>(height - 1);
  cells.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  // The markings are symmetric about both axes and the grid is centred, so one quadrant
  // (with the middle row/column) is computed and mirrored into the others.
  for(int y = height / 2; y < height; ++y)
    for(int x = width / 2; x < width; ++x)
    {
      const Eigen::Vector2f centre =
          origin + cellSize * Eigen::Vector2f(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const float d = field.distanceToMarkings(centre);
      for(const int yy : {y, height - 1 - y})
        for(const int xx : {x, width - 1 - x})
          cells[static_cast<std::size_t>(yy) * static_cast<std::size_t>(width) + static_cast<std::size_t>(xx)] = d;
    }
}
} // namespace tessera
