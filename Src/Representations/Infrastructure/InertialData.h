// The torso's orientation from the inertial unit: roll and pitch against gravity, and
// whether the robot is down (fallen or getting up).
#pragma once

#include "Framework/Representation.h"

namespace tessera
{
struct InertialData
{
  float roll = 0.f;    // rad about the torso's x axis
  float pitch = 0.f;   // rad about its y axis, positive: leaning forward
  bool fallen = false; // lying or standing up
  double timestamp = 0.0;
};
TESSERA_REPRESENTATION(InertialData, roll, pitch, fallen, timestamp)
} // namespace tessera
