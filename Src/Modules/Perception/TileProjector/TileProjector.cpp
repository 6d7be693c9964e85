#include "Modules/Perception/TileProjector/TileProjector.h"

#include "Tools/Geometry/Projection.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
namespace
{
/** Twice the signed area of a quad (shoelace). */
float doubleArea(const std::array<Eigen::Vector2f, 4>& q)
{
  float sum = 0.f;
  for(std::size_t i = 0; i < 4; ++i)
  {
    const Eigen::Vector2f& a = q[i];
    const Eigen::Vector2f& b = q[(i + 1) % 4];
    sum += a.x() * b.y() - a.y() * b.x();
  }
  return sum;
}
} // namespace

void TileProjector::update()
{
  BackgroundTiles& out = *backgroundTiles;
  out.tiles.clear();
  out.camera = cameraInfo->camera;
  out.robotPose = robotPose->pose;
  out.isValid = robotPose->isValid && cameraMatrix->isValid;
  if(!out.isValid)
    return;

  const TileProjectorParameters& p = *parameters;
  const float minX = p.imageMargin, minY = p.imageMargin;
  const float maxX = static_cast<float>(cameraInfo->width) - p.imageMargin;
  const float maxY = static_cast<float>(cameraInfo->height) - p.imageMargin;
  const float carpetX = fieldDimensions->carpetHalfLength(), carpetY = fieldDimensions->carpetHalfWidth();
  const Pose2f& pose = robotPose->pose;
  const Eigen::Matrix3f toCamera = cameraMatrix->pose.linear().transpose();
  const Eigen::Vector3f cameraInRobot = cameraMatrix->pose.translation();

  for(const WallTile& tile : backgroundWall->tiles)
  {
    VisibleTile visible;
    bool inView = true;
    for(std::size_t k = 0; k < 4 && inView; ++k)
    {
      const Eigen::Vector3f& corner = tile.corners[k];
      // A corner below the ground or over the carpet would let the tile show the field:
      // the wall provider never builds one; a hand-made wall may.
      inView = corner.z() >= 0.f && (std::abs(corner.x()) > carpetX || std::abs(corner.y()) > carpetY);
      const std::optional<Eigen::Vector2f> pixel =
          cameraToImage(toCamera * (fieldToRobot(corner, pose) - cameraInRobot), *cameraInfo, p.minDepth);
      inView = inView && pixel && pixel->x() >= minX && pixel->x() <= maxX && pixel->y() >= minY &&
               pixel->y() <= maxY;
      if(inView)
        visible.quad[k] = *pixel;
    }
    if(!inView || 0.5f * std::abs(doubleArea(visible.quad)) < p.minTilePixels)
      continue;
    const Eigen::Vector3f centre = fieldToRobot(tile.centre, pose);
    visible.index = tile.index;
    visible.row = tile.row;
    visible.column = tile.column;
    visible.bearing = std::atan2(centre.y(), centre.x());
    visible.distance = centre.head<2>().norm();
    out.tiles.push_back(visible);
  }
  std::sort(out.tiles.begin(), out.tiles.end(), [](const VisibleTile& a, const VisibleTile& b) {
    return a.bearing != b.bearing ? a.bearing < b.bearing : a.row < b.row;
  });
}

MAKE_MODULE(TileProjector)
} // namespace tessera
