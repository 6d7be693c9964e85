#include "Modules/Perception/TileProjector/TileProjector.h"

#include "Tools/Geometry/Projection.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
void TileProjectorParameters::validate() const
{
  checkNonNegative("minTilePixels", minTilePixels);
  checkNonNegative("imageMargin", imageMargin);
  checkPositive("minDepth", minDepth);
  checkAtLeast("probeInterval", probeInterval, 0);
}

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
  out.probes.clear();
  out.probeDepths.clear();
  out.camera = cameraInfo->camera;
  out.robotPose = robotPose->pose;
  // A camera matrix of the other camera would put the tiles at the wrong pixels.
  out.isValid = robotPose->isValid && cameraMatrix->isValid && cameraMatrix->camera == cameraInfo->camera;
  if(!out.isValid)
    return;

  const TileProjectorParameters& p = *parameters;
  const float minX = p.imageMargin, minY = p.imageMargin;
  const float maxX = static_cast<float>(cameraInfo->width) - p.imageMargin;
  const float maxY = static_cast<float>(cameraInfo->height) - p.imageMargin;
  const float carpetX = fieldDimensions->carpetHalfLength(), carpetY = fieldDimensions->carpetHalfWidth();
  const Pose2f& pose = robotPose->pose;
  const Eigen::Matrix3f toCamera = cameraMatrix->pose.linear().transpose();
  const Eigen::Vector3f& camera = cameraMatrix->pose.translation();
  const auto overCarpet = [&](const Eigen::Vector2f& inRobot)
  {
    const Eigen::Vector2f onField = pose * inRobot;
    return std::abs(onField.x()) <= carpetX && std::abs(onField.y()) <= carpetY;
  };
  const BackgroundWall& wall = *backgroundWall;
  const auto project = [&](const WallTile& tile, int depth) -> std::optional<VisibleTile>
  {
    VisibleTile visible;
    for(std::size_t k = 0; k < 4; ++k)
    {
      const Eigen::Vector3f corner = fieldToRobot(wall.atDepth(tile.corners[k], depth), pose);
      // A ray to a corner below the camera descends and meets the ground beyond it; there
      // it must be off the carpet, or the tile would show the field. (Rays to corners at or
      // above the camera never meet the ground.) The wall provider builds no such tile; a
      // hand-made wall may.
      if(corner.z() < camera.z())
      {
        const float t = camera.z() / (camera.z() - corner.z());
        if(overCarpet(Eigen::Vector2f(camera.head<2>() + t * (corner - camera).head<2>())))
          return std::nullopt;
      }
      const std::optional<Eigen::Vector2f> pixel = cameraToImage(toCamera * (corner - camera), *cameraInfo, p.minDepth);
      if(!pixel || pixel->x() < minX || pixel->x() > maxX || pixel->y() < minY || pixel->y() > maxY)
        return std::nullopt;
      visible.quad[k] = *pixel;
    }
    if(0.5f * std::abs(doubleArea(visible.quad)) < p.minTilePixels)
      return std::nullopt;
    const Eigen::Vector3f centre = fieldToRobot(wall.atDepth(tile.centre, depth), pose);
    visible.index = tile.index;
    visible.row = tile.row;
    visible.column = tile.column;
    visible.depth = depth;
    visible.bearing = std::atan2(centre.y(), centre.x());
    visible.distance = centre.head<2>().norm();
    return visible;
  };
  // The depth the knowledge base keeps for each column; the wall as set up while it has none
  // (or is not yet the model of this wall's depths).
  const BackgroundModel& model = *backgroundModel;
  const bool modelDepths = model.depthScales == wall.depthScales;
  const auto depthOf = [&](int column) { return modelDepths ? model.depthOf(column) : 0; };
  for(const WallTile& tile : wall.tiles)
    if(const std::optional<VisibleTile> visible = project(tile, depthOf(tile.column)))
      out.tiles.push_back(*visible);
  // Every probeInterval-th frame the other columns at one depth, the depths in turn (or at all).
  if(wall.depths() > 1 && p.probeInterval > 0 && frameCount++ % p.probeInterval == 0)
  {
    if(p.probeAllDepths)
      for(int depth = 0; depth < wall.depths(); ++depth)
        out.probeDepths.push_back(depth);
    else
      out.probeDepths.push_back(probesMade++ % wall.depths());
    for(const int depth : out.probeDepths)
      for(const WallTile& tile : wall.tiles)
        if(depthOf(tile.column) != depth)
          if(const std::optional<VisibleTile> visible = project(tile, depth))
            out.probes.push_back(*visible);
  }
  const auto byBearing = [](const VisibleTile& a, const VisibleTile& b)
  { return a.bearing != b.bearing ? a.bearing < b.bearing : a.row < b.row; };
  std::sort(out.tiles.begin(), out.tiles.end(), byBearing);
  std::sort(out.probes.begin(), out.probes.end(), byBearing);
}

MAKE_MODULE(TileProjector)
} // namespace tessera
