#include "Tools/Calibration/CameraCalibrationFit.h"

#include "Framework/Validation.h"
#include "Libs/Math/Angle.h"
#include "Libs/Math/LevenbergMarquardt.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tessera
{
void CameraCalibrationSettings::validate() const
{
  checkAtLeast("minImagePoints", minImagePoints, 1);
  checkAtLeast("minPoints", minPoints, 1);
  checkAtLeast("minAngleImages", minAngleImages, 1);
  checkPositive("huberThreshold", huberThreshold);
  checkRange("searchRange", searchRange, 0.0, 0.5);
  checkPositive("searchStep", searchStep);
  if(searchRange > 0.f && searchStep > searchRange)
    throw ValueError("searchStep", "must be at most searchRange (" + std::to_string(searchRange) + "), got " +
                                       std::to_string(searchStep));
  checkPositive("maxMedianResidual", maxMedianResidual);
  checkPositive("maxStandardError", maxStandardError);
}

namespace
{
// A point whose ray misses the ground costs as much as a miss by this many pixels, whatever
// the parameters: constant, so it neither pulls nor lets a fit gain by pushing points off the ground.
constexpr float unprojectable = 50.f;

/** The camera the parameter vector x (tilt, roll[, opening angles]) describes. */
CalibratedCamera cameraOf(const CalibratedCamera& start, CameraId id, const Eigen::VectorXd& x)
{
  CalibratedCamera camera = start;
  CameraCorrection& correction =
      id == CameraId::upper ? camera.calibration.upperCamera : camera.calibration.lowerCamera;
  correction.tilt = static_cast<float>(x(0));
  correction.roll = static_cast<float>(x(1));
  if(x.size() == 4)
  {
    camera.openingAngleWidth = static_cast<float>(x(2));
    camera.openingAngleHeight = static_cast<float>(x(3));
  }
  return camera;
}

/** Every point's offset, each scaled so that its squared length is twice its Huber loss. */
Eigen::VectorXd robustResiduals(const std::vector<const CalibrationImage*>& images, const FieldModel& field,
                                const RobotDimensions& dimensions, const CalibratedCamera& camera, float threshold,
                                Eigen::Index count)
{
  Eigen::VectorXd r(count);
  Eigen::Index k = 0;
  for(const CalibrationImage* image : images)
    for(const std::optional<Eigen::Vector2f>& o : markingOffsets(*image, field, dimensions, camera))
    {
      const double length = o ? o->norm() : unprojectable;
      const double scale = length > 0.0 ? huberResidual(length, threshold) / length : 1.0;
      r(k++) = o ? o->x() * scale : unprojectable * scale;
      r(k++) = o ? o->y() * scale : 0.0;
    }
  return r;
}

float quantile(std::vector<float> values, float share)
{
  if(values.empty())
    return 0.f;
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(share * static_cast<float>(values.size() - 1) + 0.5f);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

std::string degrees(double radians)
{
  std::ostringstream text;
  text.precision(3);
  text << radToDeg(static_cast<float>(radians)) << " deg";
  return text.str();
}
} // namespace

ImageFit imageFit(const CalibrationImage& image, const FieldModel& field, const RobotDimensions& dimensions,
                  const CalibratedCamera& before, const CalibratedCamera& after, int minImagePoints)
{
  ImageFit f;
  f.frame = image.frame;
  f.points = static_cast<int>(image.points.size());
  f.used = f.points >= minImagePoints;
  f.medianBefore = quantile(markingResiduals(image, field, dimensions, before), 0.5f);
  f.medianAfter = quantile(markingResiduals(image, field, dimensions, after), 0.5f);
  return f;
}

CameraCalibrationResult calibrateCamera(const std::vector<CalibrationImage>& images, const FieldModel& field,
                                        const RobotDimensions& dimensions, const CalibratedCamera& start,
                                        const CameraCalibrationSettings& settings)
{
  settings.validate();
  if(images.empty())
    throw CalibrationError("camera calibration: no images");
  CameraCalibrationResult result;
  result.camera = images.front().cameraInfo.camera;
  result.start = start;
  const std::string cameraName = enumName(result.camera);
  std::vector<const CalibrationImage*> used;
  int seen = 0;
  for(const CalibrationImage& image : images)
  {
    if(image.cameraInfo.camera != result.camera)
      throw CalibrationError("camera calibration: frame " + std::to_string(image.frame) + " is of camera " +
                             enumName(image.cameraInfo.camera) + ", frame " + std::to_string(images.front().frame) +
                             " of camera " + cameraName + "; calibrate one camera at a time");
    seen += static_cast<int>(image.points.size());
    if(static_cast<int>(image.points.size()) >= settings.minImagePoints)
    {
      used.push_back(&image);
      result.points += static_cast<int>(image.points.size());
    }
  }
  result.imagesUsed = static_cast<int>(used.size());
  const std::string ofImages = " in " + std::to_string(images.size()) + " images of camera " + cameraName;
  if(seen == 0)
    throw CalibrationError("camera calibration: no field markings seen" + ofImages +
                           "; the images must show field lines at known poses");
  if(result.points < settings.minPoints)
    throw CalibrationError("camera calibration: " + std::to_string(result.points) + " field-line points in the " +
                           std::to_string(used.size()) + " images with at least minImagePoints (" +
                           std::to_string(settings.minImagePoints) + ") of them" + ofImages + "; minPoints is " +
                           std::to_string(settings.minPoints));
  if(settings.openingAngles && result.imagesUsed < settings.minAngleImages)
    throw CalibrationError("camera calibration: the opening angles need at least minAngleImages (" +
                           std::to_string(settings.minAngleImages) + ") images with field lines, got " +
                           std::to_string(result.imagesUsed) + ofImages);

  const CameraCorrection& correction = start.calibration.camera(result.camera == CameraId::upper);
  const CameraInfo startInfo = calibratedInfo(*used.front(), start);
  Eigen::VectorXd x(settings.openingAngles ? 4 : 2);
  x(0) = correction.tilt;
  x(1) = correction.roll;
  if(settings.openingAngles)
    x.tail<2>() << startInfo.openingAngleWidth, startInfo.openingAngleHeight;
  const Eigen::Index count = 2 * result.points;
  const ResidualFunction residuals = [&](const Eigen::VectorXd& p) {
    return robustResiduals(used, field, dimensions, cameraOf(start, result.camera, p), settings.huberThreshold, count);
  };

  // The basin: the best tilt and roll on a grid around the start.
  const int steps = static_cast<int>(std::floor(settings.searchRange / settings.searchStep + 1e-4f));
  Eigen::VectorXd best = x;
  double bestCost = residuals(x).squaredNorm();
  for(int i = -steps; i <= steps; ++i)
    for(int j = -steps; j <= steps; ++j)
    {
      Eigen::VectorXd trial = x;
      trial(0) += i * settings.searchStep;
      trial(1) += j * settings.searchStep;
      if(const double cost = residuals(trial).squaredNorm(); cost < bestCost)
        best = trial, bestCost = cost;
    }

  LeastSquaresOptions options;
  options.names = {"tilt", "roll", "openingAngleWidth", "openingAngleHeight"};
  options.names.resize(static_cast<std::size_t>(x.size()));
  // Central differences of 0.006 deg: well above the float projection's rounding, well below any curvature.
  options.steps.assign(static_cast<std::size_t>(x.size()), 1e-4);
  LeastSquaresResult fit;
  try
  {
    fit = levenbergMarquardt(residuals, best, options);
  }
  catch(const std::invalid_argument& e)
  {
    throw CalibrationError("camera calibration" + ofImages + ": " + e.what());
  }
  result.calibrated = cameraOf(start, result.camera, fit.parameters);
  result.iterations = fit.iterations;
  for(Eigen::Index k = 0; k < x.size(); ++k)
    result.values.push_back(
        {options.names[static_cast<std::size_t>(k)], x(k), fit.parameters(k), fit.standardErrors(k)});

  std::vector<float> before, after;
  for(const CalibrationImage& image : images)
  {
    result.images.push_back(imageFit(image, field, dimensions, start, result.calibrated, settings.minImagePoints));
    if(result.images.back().used)
    {
      const std::vector<float> b = markingResiduals(image, field, dimensions, start);
      const std::vector<float> a = markingResiduals(image, field, dimensions, result.calibrated);
      before.insert(before.end(), b.begin(), b.end());
      after.insert(after.end(), a.begin(), a.end());
    }
  }
  result.medianBefore = quantile(before, 0.5f);
  result.medianAfter = quantile(after, 0.5f);
  result.p90Before = quantile(before, 0.9f);
  result.p90After = quantile(after, 0.9f);

  if(!(result.medianAfter <= settings.maxMedianResidual))
    throw CalibrationError(
        "camera calibration" + ofImages + ": the field-line points do not fit the markings (median " +
        std::to_string(result.medianAfter) + " px after calibration, maxMedianResidual " +
        std::to_string(settings.maxMedianResidual) + " px): are the poses, the field and the camera model right?");
  for(const FittedValue& v : result.values)
    if(!(v.standardError <= settings.maxStandardError))
      throw CalibrationError("camera calibration" + ofImages + ": " + v.name + " is not determined by the points (" +
                             degrees(v.value) + " +- " + degrees(v.standardError) + ", maxStandardError " +
                             degrees(settings.maxStandardError) + ")");
  return result;
}
} // namespace tessera
