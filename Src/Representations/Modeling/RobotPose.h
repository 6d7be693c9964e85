// The robot's estimated pose on the field (its own team's field frame), from the SelfLocator.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"

#include <Eigen/Core>

namespace tessera
{
struct RobotPose
{
  Pose2f pose;
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Identity(); // of (x, y, rotation)
  bool isValid = false;                                     // false until the localization has an estimate at all
  float validity = 0.f;                                     // 0..1: how well the estimate explains the recent percepts
  double timestamp = 0.0;
};
TESSERA_REPRESENTATION(RobotPose, pose, covariance, isValid, validity, timestamp)
} // namespace tessera
