// How far the field-line points of one image lie from the field's markings, in pixels, for
// a camera as a calibration would have it: each point's ray (through the camera chain of its
// joint angles and torso matrix) meets the ground; the marking point nearest to that ground
// point, seen from the image's known pose, projects back into the image; the residual is the
// pixel from there to the point. What the camera calibration minimises and compasseval
// reports before and after it.
#pragma once

#include "Libs/Math/Pose2f.h"
#include "Representations/Configuration/CameraCalibration.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Perception/TorsoMatrix.h"
#include "Tools/Field/FieldModel.h"

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace tessera
{
/** One image taken at a known pose, and the pixels it shows on the centres of field lines. */
struct CalibrationImage
{
  std::int64_t frame = 0; // of the log it came from
  CameraInfo cameraInfo;  // as the image was taken: camera, resolution, nominal opening angles
  JointAngles jointAngles;
  TorsoMatrix torsoMatrix;
  Pose2f pose;                         // where the robot stood, field frame
  std::vector<Eigen::Vector2f> points; // pixels (x right, y down) on field line centres
};

/** The camera a calibration describes: its chain's corrections and its opening angles. */
struct CalibratedCamera
{
  CameraCalibration calibration;
  float openingAngleWidth = 0.f, openingAngleHeight = 0.f; // rad; 0: the image's own (as logged)
};
TESSERA_SERIALIZE(CalibratedCamera, calibration, openingAngleWidth, openingAngleHeight)

/** The image's CameraInfo with the camera's opening angles. */
CameraInfo calibratedInfo(const CalibrationImage& image, const CalibratedCamera& camera);

/**
 * For each point of the image, its pixel offset from the image of the marking nearest to its
 * ground point; nothing when its ray does not meet the ground ahead (at or above the
 * horizon) or that marking point is behind the camera.
 */
std::vector<std::optional<Eigen::Vector2f>> markingOffsets(const CalibrationImage& image, const FieldModel& field,
                                                           const RobotDimensions& dimensions,
                                                           const CalibratedCamera& camera);

/** The lengths of markingOffsets: each point's distance (px), leaving out those that have none. */
std::vector<float> markingResiduals(const CalibrationImage& image, const FieldModel& field,
                                    const RobotDimensions& dimensions, const CalibratedCamera& camera);
} // namespace tessera
