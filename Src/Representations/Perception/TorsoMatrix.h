// The torso's pose over the ground in the robot frame: the hip centre's height and the
// body's tilt and roll, from inertial data and leg kinematics (the Sim platform may give
// it directly). The robot frame's origin is the ground point below the hip centre.
#pragma once

#include "Framework/Representation.h"

#include <Eigen/Geometry>

namespace tessera
{
struct TorsoMatrix
{
  // torso frame -> robot frame; a standing NAO: no rotation, translation (0, 0, ~0.3)
  Eigen::Isometry3f pose = Eigen::Isometry3f(Eigen::Translation3f(0.f, 0.f, 0.3f));
  bool isValid = true;
};
TESSERA_REPRESENTATION(TorsoMatrix, pose, isValid)
} // namespace tessera
