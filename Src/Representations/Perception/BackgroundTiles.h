// The wall tiles visible in this frame (Bader et al. 2012, Sec. 4.1): those wholly in
// the image and in front of the camera, projected with the camera matrix at the
// estimated robot pose. Tiles partly in view are dropped. Each column stands at the depth the
// knowledge base keeps for it; on a probe frame the `probes` show the columns at another
// depth or several, for learning which depth is right (BackgroundModel).
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"
#include "Representations/Infrastructure/CameraInfo.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace tessera
{
struct VisibleTile
{
  int index = 0; // the wall tile (BackgroundWall::tiles[index]) expected at this place
  int row = 0;
  int column = 0;
  // Eigen leaves its vectors uninitialized unless told, so the zeros are explicit.
  std::array<Eigen::Vector2f, 4> quad{
      Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero(),
      Eigen::Vector2f::Zero()}; // image corners (pixels), in the wall tile's corner order
  float bearing = 0.f;          // of the tile centre in the robot frame (rad, left positive)
  float distance = 0.f;         // of the tile centre from the robot, on the ground plane (m)
  int depth = 0;                // BackgroundWall::depthScales[depth] is where its column stood
};
TESSERA_SERIALIZE(VisibleTile, index, row, column, quad, bearing, distance, depth)

struct BackgroundTiles
{
  bool isValid = false; // false when the pose or the camera matrix was unknown
  CameraId camera = CameraId::upper;
  Pose2f robotPose;               // the pose estimate the tiles were projected from
  std::vector<VisibleTile> tiles; // ordered by bearing, increasing (right to left in the image)
  // A probe frame: the depths probed, and every column not at one of them seen at it (ordered
  // by bearing); none on other frames.
  std::vector<int> probeDepths;
  std::vector<VisibleTile> probes;
};
TESSERA_REPRESENTATION(BackgroundTiles, isValid, camera, robotPose, tiles, probeDepths, probes)
} // namespace tessera
