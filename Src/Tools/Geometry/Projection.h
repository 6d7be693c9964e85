// The one place the camera projection is written: robot/field point -> pixel, pixel ->
// ray, ray -> ground point, and the horizon in the image, for a CameraMatrix (camera pose
// over the ground, NAO convention: x optical axis, y left, z up) and a CameraInfo (image
// x right, y down). Pixel (i, j) covers [i, i+1) x [j, j+1); the optical centre is the
// image centre, so a ray along the optical axis hits (width / 2, height / 2).
#pragma once

#include "Libs/Math/Pose2f.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/CameraMatrix.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace tessera
{
/** Points closer than this in front of the camera (m, along the optical axis) do not project. */
constexpr float minProjectionDepth = 1e-3f;

/** A half-line: origin and unit direction. */
struct Ray
{
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();
};

/** A point in the camera frame -> pixel; nothing if it is not in front of the camera. */
std::optional<Eigen::Vector2f> cameraToImage(const Eigen::Vector3f& pointInCamera, const CameraInfo& cameraInfo,
                                             float minDepth = minProjectionDepth);

/** A point in the robot frame -> pixel; nothing if it is not in front of the camera. */
std::optional<Eigen::Vector2f> robotToImage(const Eigen::Vector3f& pointInRobot, const CameraMatrix& cameraMatrix,
                                            const CameraInfo& cameraInfo, float minDepth = minProjectionDepth);

/** A field point (z up from the ground) -> the robot frame of a robot standing at robotPose. */
Eigen::Vector3f fieldToRobot(const Eigen::Vector3f& pointInField, const Pose2f& robotPose);

/** A field point -> pixel, for a robot at robotPose; nothing if it is not in front of the camera.
 */
std::optional<Eigen::Vector2f> fieldToImage(const Eigen::Vector3f& pointInField, const Pose2f& robotPose,
                                            const CameraMatrix& cameraMatrix, const CameraInfo& cameraInfo,
                                            float minDepth = minProjectionDepth);

/** The direction through a pixel in the camera frame, scaled so that its x (depth) is 1. */
Eigen::Vector3f imageToCameraDirection(const Eigen::Vector2f& pixel, const CameraInfo& cameraInfo);

/** The ray through a pixel, in the robot frame. */
Ray imageToRay(const Eigen::Vector2f& pixel, const CameraMatrix& cameraMatrix, const CameraInfo& cameraInfo);

/** Where the ray crosses the plane z = height (robot frame); nothing if it never does going
 * forward. */
std::optional<Eigen::Vector3f> rayToPlane(const Ray& ray, float height = 0.f);

/** The ground point (robot frame, z = height) seen at a pixel; nothing if the pixel is at or above
 * the horizon. */
std::optional<Eigen::Vector2f> imageToGround(const Eigen::Vector2f& pixel, const CameraMatrix& cameraMatrix,
                                             const CameraInfo& cameraInfo, float height = 0.f);

/** The horizon: the image line of the rays parallel to the ground, a * x + b * y + c = 0. */
struct Horizon
{
  bool exists = false;                            // false if the camera looks straight up or down
  Eigen::Vector3f line = Eigen::Vector3f::Zero(); // (a, b, c), (a, b) of unit length
  bool looksUp = false; // without a horizon: true if every ray rises, false if every ray descends

  /** > 0 where the ray through the pixel rises (sky side), < 0 where it descends (ground side). */
  float side(const Eigen::Vector2f& pixel) const;
  bool isAbove(const Eigen::Vector2f& pixel) const { return side(pixel) > 0.f; }
  /** The horizon's y at image column x; nothing if it is vertical in the image (or absent). */
  std::optional<float> yAt(float x) const;
};

Horizon horizon(const CameraMatrix& cameraMatrix, const CameraInfo& cameraInfo);
} // namespace tessera
