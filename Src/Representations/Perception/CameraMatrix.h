// The pose of the camera that took the current image, over the ground in the robot frame
// (origin on the ground below the hip centre, x forward, y left, z up). The camera frame
// follows the NAO convention: x along the optical axis, y to the left, z up.
#pragma once

#include "Framework/Representation.h"
#include "Representations/Infrastructure/CameraInfo.h"

#include <Eigen/Geometry>

namespace tessera
{
struct CameraMatrix
{
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity(); // camera frame -> robot frame
  CameraId camera = CameraId::upper;
  bool isValid = false; // false while the torso pose is unknown (e.g. fallen)
};
TESSERA_REPRESENTATION(CameraMatrix, pose, camera, isValid)
} // namespace tessera
