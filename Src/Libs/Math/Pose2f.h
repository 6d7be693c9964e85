// A rigid motion in the plane: rotation by `rotation` (radians), then translation.
// Used for robot poses on the field and for odometry offsets.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Angle.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tessera
{
struct Pose2f
{
  float rotation = 0.f;
  Eigen::Vector2f translation = Eigen::Vector2f::Zero();

  Pose2f() = default;
  Pose2f(float rotation, const Eigen::Vector2f& translation) : rotation(rotation), translation(translation) {}
  Pose2f(float rotation, float x, float y) : rotation(rotation), translation(x, y) {}

  Eigen::Matrix2f rotationMatrix() const { return Eigen::Rotation2Df(rotation).toRotationMatrix(); }

  /** Maps a point from this pose's frame into the frame the pose is given in. */
  Eigen::Vector2f operator*(const Eigen::Vector2f& p) const { return rotationMatrix() * p + translation; }

  /** Composition: (this * other) maps other's frame into this pose's parent frame. */
  Pose2f operator*(const Pose2f& other) const
  {
    return Pose2f(normalizeAngle(rotation + other.rotation), *this * other.translation);
  }

  Pose2f inverse() const
  {
    const Eigen::Matrix2f back = Eigen::Rotation2Df(-rotation).toRotationMatrix();
    return Pose2f(normalizeAngle(-rotation), -(back * translation));
  }

  /** The pose reflected through the field centre: what the symmetric field cannot tell apart. */
  Pose2f mirrored() const { return Pose2f(normalizeAngle(rotation + pi), -translation); }
};
TESSERA_SERIALIZE(Pose2f, rotation, translation)
} // namespace tessera
