#include "Tools/Geometry/CameraChain.h"

namespace tessera
{
Eigen::Isometry3f cameraPoseInRobot(const Eigen::Isometry3f& torsoInRobot, float headYaw, float headPitch,
                                    const RobotDimensions& robotDimensions, const CameraCalibration& cameraCalibration,
                                    CameraId camera)
{
  const bool upper = camera == CameraId::upper;
  const CameraMount& mount = robotDimensions.camera(upper);
  const CameraCorrection& correction = cameraCalibration.camera(upper);
  using Eigen::AngleAxisf;
  using Eigen::Vector3f;
  // A rotation about +y by a positive angle turns x towards -z: positive pitch and tilt look down.
  Eigen::Isometry3f pose = torsoInRobot;
  pose.rotate(AngleAxisf(cameraCalibration.bodyRollCorrection, Vector3f::UnitX()));
  pose.rotate(AngleAxisf(cameraCalibration.bodyTiltCorrection, Vector3f::UnitY()));
  pose.translate(Vector3f(0.f, 0.f, robotDimensions.hipToNeckLength));
  pose.rotate(AngleAxisf(headYaw, Vector3f::UnitZ()));
  pose.rotate(AngleAxisf(headPitch, Vector3f::UnitY()));
  pose.translate(Vector3f(mount.xOffset, 0.f, mount.zOffset));
  pose.rotate(AngleAxisf(mount.tilt, Vector3f::UnitY()));
  pose.rotate(AngleAxisf(correction.roll, Vector3f::UnitX()));
  pose.rotate(AngleAxisf(correction.tilt, Vector3f::UnitY()));
  pose.rotate(AngleAxisf(correction.pan, Vector3f::UnitZ()));
  return pose;
}
} // namespace tessera
