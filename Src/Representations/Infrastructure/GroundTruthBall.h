// The simulator's true ball in this robot's team field frame, and relative to the robot.
// For oracle providers and evaluation only.
#pragma once

#include "Framework/Representation.h"

#include <Eigen/Core>

namespace tessera
{
struct GroundTruthBall
{
  Eigen::Vector2f position = Eigen::Vector2f::Zero(); // own team's field frame
  Eigen::Vector2f velocity = Eigen::Vector2f::Zero(); // m/s, same frame
  Eigen::Vector2f relative = Eigen::Vector2f::Zero(); // robot frame (x forward, y left)
  double timestamp = 0.0;
};
TESSERA_REPRESENTATION(GroundTruthBall, position, velocity, relative, timestamp)
} // namespace tessera
