// Camera calibration from the field's markings, as B-Human's CameraCalibrator does it: from
// images taken at known poses, the camera's tilt and roll corrections (and, given several
// images, its two opening angles) that bring the field-line points of the images onto the
// modelled markings. The cost is MarkingResidual's pixel distance under Huber's loss (a
// point on a robot's white or a misread line pulls linearly, not quadratically); a grid over
// tilt and roll finds the basin (a few degrees of pitch move a line at 3 m by tens of
// pixels, past the nearest-marking association's reach), then Levenberg-Marquardt the minimum.
// A fit that the points do not support (too few, markings never seen, a residual or a
// standard error too large afterwards) is an error, never a calibration.
#pragma once

#include "Tools/Calibration/MarkingResidual.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace tessera
{
class CalibrationError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct CameraCalibrationSettings
{
  bool openingAngles = false;        // fit both opening angles too (needs minAngleImages images)
  int minImagePoints = 8;            // an image with fewer points is left out
  int minPoints = 40;                // over all images used
  int minAngleImages = 3;            // images used, for the opening angles
  float huberThreshold = 2.f;        // px: beyond it a point's pull stays constant
  float searchRange = 0.0873f;       // rad (5 deg): the start grid covers tilt and roll within this of the start
  float searchStep = 0.00873f;       // rad (0.5 deg): its spacing
  float maxMedianResidual = 3.f;     // px: a fit leaving the points' median residual above this is refused
  float maxStandardError = 0.00873f; // rad (0.5 deg): a fitted value less certain than this is refused

  /** Counts >= 1, lengths and angles > 0, the step at most the range; the key named in the error. */
  void validate() const;
};

/** A fitted quantity (rad), where the fit started and how certain it is. */
struct FittedValue
{
  std::string name; // "tilt", "roll", "openingAngleWidth", "openingAngleHeight"
  double start = 0.0, value = 0.0, standardError = 0.0;
};
TESSERA_SERIALIZE(FittedValue, name, start, value, standardError)

/** One image's residual (px) under the start camera and the calibrated one. */
struct ImageFit
{
  std::int64_t frame = 0;
  int points = 0;
  bool used = false;        // false: fewer than minImagePoints points
  float medianBefore = 0.f; // over its points that project (0 if none)
  float medianAfter = 0.f;
};
TESSERA_SERIALIZE(ImageFit, frame, points, used, medianBefore, medianAfter)

struct CameraCalibrationResult
{
  CameraId camera = CameraId::upper;
  CalibratedCamera start, calibrated;
  std::vector<FittedValue> values;
  std::vector<ImageFit> images;
  int imagesUsed = 0, points = 0, iterations = 0;
  float medianBefore = 0.f, medianAfter = 0.f; // px, over all points of the images used
  float p90Before = 0.f, p90After = 0.f;
};
TESSERA_SERIALIZE(CameraCalibrationResult, camera, start, calibrated, values, images, imagesUsed, points, iterations,
                  medianBefore, medianAfter, p90Before, p90After)

/** One image's points and their median residuals under the camera `before` and the camera `after`. */
ImageFit imageFit(const CalibrationImage& image, const FieldModel& field, const RobotDimensions& dimensions,
                  const CalibratedCamera& before, const CalibratedCamera& after, int minImagePoints);

/**
 * Calibrates the camera that took `images` (all of one camera; an error otherwise), starting
 * from `start` (its calibration and, if set, opening angles), on the field `field`.
 */
CameraCalibrationResult calibrateCamera(const std::vector<CalibrationImage>& images, const FieldModel& field,
                                        const RobotDimensions& dimensions, const CalibratedCamera& start,
                                        const CameraCalibrationSettings& settings);
} // namespace tessera
