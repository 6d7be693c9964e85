// The simulator's true pose of this robot in its own team's field frame. For oracle
// providers and evaluation only: robot code that plays must not read it.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"

namespace tessera
{
struct GroundTruthRobotPose
{
  Pose2f pose;         // own team's field frame (x towards the opponent goal)
  bool upright = true; // false while fallen or getting up
  double timestamp = 0.0;
};
TESSERA_REPRESENTATION(GroundTruthRobotPose, pose, upright, timestamp)
} // namespace tessera
