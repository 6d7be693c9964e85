// Intrinsics of one NAO camera: resolution, opening angles, and the pinhole parameters
// derived from them (focal length in pixels, optical centre).
#pragma once

#include "Framework/Representation.h"
#include "Framework/Validation.h"

#include <Eigen/Core>
#include <cmath>
#include <string>

namespace tessera
{
enum class CameraId
{
  upper,
  lower
};
TESSERA_ENUM(CameraId, {CameraId::upper, "upper"}, {CameraId::lower, "lower"})

struct CameraInfo
{
  CameraId camera = CameraId::upper;
  int width = 640;
  int height = 480;
  float openingAngleWidth = 1.06412f;  // 60.97 deg, NAO V4/V5
  float openingAngleHeight = 0.83147f; // 47.64 deg

  /** Focal length in pixels, from the horizontal opening angle. */
  float focalLength() const { return 0.5f * static_cast<float>(width) / std::tan(0.5f * openingAngleWidth); }
  /** Focal length in pixels along the image's y axis, from the vertical opening angle. */
  float focalLengthHeight() const { return 0.5f * static_cast<float>(height) / std::tan(0.5f * openingAngleHeight); }
  /** The principal point: the image centre, in pixel coordinates (x right, y down). */
  Eigen::Vector2f opticalCenter() const
  {
    return {0.5f * static_cast<float>(width), 0.5f * static_cast<float>(height)};
  }

  /**
   * A size of at least a pixel pair by a row (YUV422 pairs pixels) and at most maxSide
   * pixels a side (an image is allocated and rendered at it), opening angles in (0, pi).
   */
  void validate() const
  {
    checkCount("width", width, 2, maxSide);
    if(width % 2 != 0)
      throw ValueError("width", "must be even (YUV422 pairs pixels), got " + std::to_string(width));
    checkCount("height", height, 1, maxSide);
    checkPositive("openingAngleWidth", openingAngleWidth);
    checkRange("openingAngleWidth", openingAngleWidth, 0.f, 3.14159f);
    checkPositive("openingAngleHeight", openingAngleHeight);
    checkRange("openingAngleHeight", openingAngleHeight, 0.f, 3.14159f);
  }

  static constexpr int maxSide = 4096; // the NAO V6's cameras give at most 1280 x 960
};
TESSERA_REPRESENTATION(CameraInfo, camera, width, height, openingAngleWidth, openingAngleHeight)

/** Both cameras' intrinsics, as configured for the robot (`cameraIntrinsics.json`). */
struct CameraIntrinsics
{
  CameraInfo upper{CameraId::upper, 640, 480, 1.06412f, 0.83147f};
  CameraInfo lower{CameraId::lower, 320, 240, 1.06412f, 0.83147f};

  const CameraInfo& operator[](CameraId id) const { return id == CameraId::upper ? upper : lower; }

  void validate() const
  {
    checkPart("upper", upper);
    checkPart("lower", lower);
  }
};
TESSERA_REPRESENTATION(CameraIntrinsics, upper, lower)
} // namespace tessera
