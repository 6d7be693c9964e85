// The NAO's camera chain: from the torso's pose and the head joints to a camera's pose,
// with the dimensions of RobotDimensions (hip centre -> neck -> head yaw, pitch -> camera
// offset and tilt). Camera frame as on the NAO: x along the optical axis, y left, z up.
#pragma once

#include "Representations/Configuration/RobotDimensions.h"

#include <Eigen/Geometry>

namespace tessera
{
/** Head frame -> torso frame: the neck above the hip centre, turned by yaw, then pitched (positive: down). */
inline Eigen::Isometry3f headToTorso(const RobotDimensions& d, float headYaw, float headPitch)
{
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translate(Eigen::Vector3f(0.f, 0.f, d.hipToNeckLength));
  t.rotate(Eigen::AngleAxisf(headYaw, Eigen::Vector3f::UnitZ()));
  t.rotate(Eigen::AngleAxisf(headPitch, Eigen::Vector3f::UnitY()));
  return t;
}

/** Camera frame -> torso frame. */
inline Eigen::Isometry3f cameraToTorso(const RobotDimensions& d, bool upper, float headYaw, float headPitch)
{
  const CameraMount& mount = d.camera(upper);
  Eigen::Isometry3f t = headToTorso(d, headYaw, headPitch);
  t.translate(Eigen::Vector3f(mount.xOffset, 0.f, mount.zOffset));
  t.rotate(Eigen::AngleAxisf(mount.tilt, Eigen::Vector3f::UnitY()));
  return t;
}
} // namespace tessera
