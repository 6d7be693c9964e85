// Where the ball is and where it goes, in the robot frame, filtered over frames.
#pragma once

#include "Framework/Representation.h"

#include <Eigen/Core>

namespace tessera
{
struct BallModel
{
  Eigen::Vector2f position = Eigen::Vector2f::Zero(); // robot frame (m)
  Eigen::Vector2f velocity = Eigen::Vector2f::Zero(); // robot frame (m/s)
  double lastSeen = -1.0;                             // FrameInfo time of the last percept; negative: never seen
  bool isValid = false;                               // seen recently enough to act on
};
TESSERA_REPRESENTATION(BallModel, position, velocity, lastSeen, isValid)
} // namespace tessera
