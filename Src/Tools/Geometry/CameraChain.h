// The NAO's kinematic chain from the torso to a camera: torso -> neck (yaw, then pitch)
// -> camera mount offset -> mount tilt and calibration corrections. Used by the
// CameraMatrixProvider and by whatever else needs a camera pose from joint angles.
#pragma once

#include "Representations/Configuration/CameraCalibration.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"

#include <Eigen/Geometry>

namespace tessera
{
/** The camera's pose (camera frame -> robot frame) for a torso pose (torso frame -> robot frame).
 */
Eigen::Isometry3f cameraPoseInRobot(const Eigen::Isometry3f& torsoInRobot, float headYaw, float headPitch,
                                    const RobotDimensions& robotDimensions, const CameraCalibration& cameraCalibration,
                                    CameraId camera);
} // namespace tessera
