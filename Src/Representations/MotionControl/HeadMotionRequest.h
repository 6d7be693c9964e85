// Where the head should look: joint angle targets and the speed to move there.
// Written by behaviour; the platform clips them to the NAO's limits.
#pragma once

#include "Framework/Representation.h"

namespace tessera
{
struct HeadMotionRequest
{
  float yaw = 0.f;   // rad, positive: left
  float pitch = 0.f; // rad, positive: down (NAO convention)
  float speed = 4.f; // rad/s
};
TESSERA_REPRESENTATION(HeadMotionRequest, yaw, pitch, speed)
} // namespace tessera
