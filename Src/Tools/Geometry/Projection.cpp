#include "Tools/Geometry/Projection.h"

#include <cmath>

namespace tessera
{
std::optional<Eigen::Vector2f> cameraToImage(const Eigen::Vector3f& p, const CameraInfo& cameraInfo, float minDepth)
{
  if(!(p.x() >= minDepth))
    return std::nullopt;
  const Eigen::Vector2f centre = cameraInfo.opticalCenter();
  // Camera y (left) is image -x, camera z (up) is image -y.
  return Eigen::Vector2f(centre.x() - cameraInfo.focalLength() * p.y() / p.x(),
                         centre.y() - cameraInfo.focalLengthHeight() * p.z() / p.x());
}

std::optional<Eigen::Vector2f> robotToImage(const Eigen::Vector3f& pointInRobot, const CameraMatrix& cameraMatrix,
                                            const CameraInfo& cameraInfo, float minDepth)
{
  const Eigen::Matrix3f& rotation = cameraMatrix.pose.linear();
  const Eigen::Vector3f inCamera = rotation.transpose() * (pointInRobot - cameraMatrix.pose.translation());
  return cameraToImage(inCamera, cameraInfo, minDepth);
}

Eigen::Vector3f fieldToRobot(const Eigen::Vector3f& pointInField, const Pose2f& robotPose)
{
  const Eigen::Vector2f onGround = robotPose.inverse() * Eigen::Vector2f(pointInField.head<2>());
  return {onGround.x(), onGround.y(), pointInField.z()};
}

std::optional<Eigen::Vector2f> fieldToImage(const Eigen::Vector3f& pointInField, const Pose2f& robotPose,
                                            const CameraMatrix& cameraMatrix, const CameraInfo& cameraInfo,
                                            float minDepth)
{
  return robotToImage(fieldToRobot(pointInField, robotPose), cameraMatrix, cameraInfo, minDepth);
}

Eigen::Vector3f imageToCameraDirection(const Eigen::Vector2f& pixel, const CameraInfo& cameraInfo)
{
  const Eigen::Vector2f centre = cameraInfo.opticalCenter();
  return {1.f, (centre.x() - pixel.x()) / cameraInfo.focalLength(),
          (centre.y() - pixel.y()) / cameraInfo.focalLengthHeight()};
}

Ray imageToRay(const Eigen::Vector2f& pixel, const CameraMatrix& cameraMatrix, const CameraInfo& cameraInfo)
{
  return {cameraMatrix.pose.translation(),
          (cameraMatrix.pose.linear() * imageToCameraDirection(pixel, cameraInfo)).normalized()};
}

std::optional<Eigen::Vector3f> rayToPlane(const Ray& ray, float height)
{
  const float rise = height - ray.origin.z();
  // Parallel rays never cross; a crossing behind the origin is not seen.
  if(ray.direction.z() == 0.f || rise / ray.direction.z() <= 0.f)
    return std::nullopt;
  Eigen::Vector3f point = ray.origin + ray.direction * (rise / ray.direction.z());
  point.z() = height;
  return point;
}

std::optional<Eigen::Vector2f> imageToGround(const Eigen::Vector2f& pixel, const CameraMatrix& cameraMatrix,
                                             const CameraInfo& cameraInfo, float height)
{
  const std::optional<Eigen::Vector3f> point = rayToPlane(imageToRay(pixel, cameraMatrix, cameraInfo), height);
  if(!point)
    return std::nullopt;
  return Eigen::Vector2f(point->head<2>());
}

float Horizon::side(const Eigen::Vector2f& pixel) const
{
  if(!exists)
    return looksUp ? 1.f : -1.f;
  return line.x() * pixel.x() + line.y() * pixel.y() + line.z();
}

std::optional<float> Horizon::yAt(float x) const
{
  if(!exists || std::abs(line.y()) < 1e-6f)
    return std::nullopt;
  return -(line.x() * x + line.z()) / line.y();
}

Horizon horizon(const CameraMatrix& cameraMatrix, const CameraInfo& cameraInfo)
{
  // The ray through (x, y) rises iff the z of R * (1, (cx - x) / fx, (cy - y) / fy) is
  // positive; that z is linear in (x, y), and its zero set is the horizon.
  const Eigen::Matrix3f& r = cameraMatrix.pose.linear();
  const float fx = cameraInfo.focalLength();
  const float fy = cameraInfo.focalLengthHeight();
  const Eigen::Vector2f centre = cameraInfo.opticalCenter();
  const float a = -r(2, 1) / fx;
  const float b = -r(2, 2) / fy;
  const float c = r(2, 0) + r(2, 1) * centre.x() / fx + r(2, 2) * centre.y() / fy;
  Horizon result;
  const float norm = std::hypot(a, b);
  if(norm < 1e-9f)
  {
    result.looksUp = c > 0.f;
    return result;
  }
  result.exists = true;
  result.line = Eigen::Vector3f(a, b, c) / norm;
  return result;
}
} // namespace tessera
