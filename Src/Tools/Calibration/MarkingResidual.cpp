#include "Tools/Calibration/MarkingResidual.h"

#include "Tools/Geometry/CameraChain.h"
#include "Tools/Geometry/Projection.h"

namespace tessera
{
CameraInfo calibratedInfo(const CalibrationImage& image, const CalibratedCamera& camera)
{
  CameraInfo info = image.cameraInfo;
  if(camera.openingAngleWidth > 0.f)
    info.openingAngleWidth = camera.openingAngleWidth;
  if(camera.openingAngleHeight > 0.f)
    info.openingAngleHeight = camera.openingAngleHeight;
  return info;
}

namespace
{
CameraMatrix cameraMatrixOf(const CalibrationImage& image, const RobotDimensions& dimensions,
                            const CalibratedCamera& camera)
{
  CameraMatrix matrix;
  matrix.camera = image.cameraInfo.camera;
  matrix.pose = cameraPoseInRobot(image.torsoMatrix.pose, image.jointAngles.headYaw, image.jointAngles.headPitch,
                                  dimensions, camera.calibration, image.cameraInfo.camera);
  matrix.isValid = true;
  return matrix;
}

std::optional<Eigen::Vector2f> offset(const Eigen::Vector2f& point, const CalibrationImage& image,
                                      const FieldModel& field, const CameraMatrix& matrix, const CameraInfo& info)
{
  const std::optional<Eigen::Vector2f> ground = imageToGround(point, matrix, info);
  if(!ground)
    return std::nullopt;
  const Eigen::Vector2f marking = field.nearestMarkingPoint(image.pose * *ground);
  const std::optional<Eigen::Vector2f> seen =
      fieldToImage(Eigen::Vector3f(marking.x(), marking.y(), 0.f), image.pose, matrix, info);
  if(!seen)
    return std::nullopt;
  return Eigen::Vector2f(point - *seen);
}
} // namespace

std::vector<std::optional<Eigen::Vector2f>> markingOffsets(const CalibrationImage& image, const FieldModel& field,
                                                           const RobotDimensions& dimensions,
                                                           const CalibratedCamera& camera)
{
  const CameraMatrix matrix = cameraMatrixOf(image, dimensions, camera);
  const CameraInfo info = calibratedInfo(image, camera);
  std::vector<std::optional<Eigen::Vector2f>> offsets;
  offsets.reserve(image.points.size());
  for(const Eigen::Vector2f& point : image.points)
    offsets.push_back(offset(point, image, field, matrix, info));
  return offsets;
}

std::vector<float> markingResiduals(const CalibrationImage& image, const FieldModel& field,
                                    const RobotDimensions& dimensions, const CalibratedCamera& camera)
{
  std::vector<float> residuals;
  for(const std::optional<Eigen::Vector2f>& o : markingOffsets(image, field, dimensions, camera))
    if(o)
      residuals.push_back(o->norm());
  return residuals;
}
} // namespace tessera
