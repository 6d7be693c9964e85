// The walk's odometry: the robot's accumulated motion as the walk measured it, in an
// arbitrary frame of its own (only differences between frames mean something).
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"

namespace tessera
{
struct OdometryData
{
  Pose2f odometry;
  double timestamp = 0.0;
};
TESSERA_REPRESENTATION(OdometryData, odometry, timestamp)
} // namespace tessera
