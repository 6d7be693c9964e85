// Measured joint angles, as the platform reports them (radians).
#pragma once

#include "Framework/Representation.h"

namespace tessera
{
struct JointAngles
{
  float headYaw = 0.f;    // positive turns the head to the left
  float headPitch = 0.f;  // positive tilts the head down (NAO convention)
  double timestamp = 0.0; // seconds
};
TESSERA_REPRESENTATION(JointAngles, headYaw, headPitch, timestamp)
} // namespace tessera
