// What the body should do: walk at a speed (robot frame) or kick the ball ahead.
// Written by behaviour; applied by the platform's walk (the Sim platform: the simulated walk).
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"

namespace tessera
{
struct MotionRequest
{
  Pose2f walkSpeed;  // rotation: rad/s; translation: m/s, x forward, y left (clipped to the walk's limits)
  bool kick = false; // kick the ball in front of the feet; walking stops while the kick runs
};
TESSERA_REPRESENTATION(MotionRequest, walkSpeed, kick)
} // namespace tessera
