#include "Libs/Math/Pose2f.h"

#include <gtest/gtest.h>

using namespace tessera;

TEST(Angle, NormalizeIntoHalfOpenInterval)
{
  EXPECT_FLOAT_EQ(normalizeAngle(pi), pi);
  EXPECT_FLOAT_EQ(normalizeAngle(-pi), pi);
  EXPECT_NEAR(normalizeAngle(3 * pi / 2), -pi / 2, 1e-6f);
  EXPECT_NEAR(normalizeAngle(-5 * pi / 2), -pi / 2, 1e-6f);
  EXPECT_NEAR(angleDistance(0.1f, 2 * pi - 0.1f), 0.2f, 1e-6f);
}

TEST(Pose2f, ComposeAndInvertByHand)
{
  // Robot at (1, 2) facing +y; a point 1 m ahead of it is at (1, 3).
  const Pose2f robot(pi / 2, 1.f, 2.f);
  const Eigen::Vector2f ahead = robot * Eigen::Vector2f(1.f, 0.f);
  EXPECT_NEAR(ahead.x(), 1.f, 1e-6f);
  EXPECT_NEAR(ahead.y(), 3.f, 1e-6f);
  const Eigen::Vector2f back = robot.inverse() * ahead;
  EXPECT_NEAR(back.x(), 1.f, 1e-6f);
  EXPECT_NEAR(back.y(), 0.f, 1e-6f);
  // Walking 1 m forward then turning left by 90 deg, from the robot's pose.
  const Pose2f moved = robot * Pose2f(pi / 2, 1.f, 0.f);
  EXPECT_NEAR(moved.translation.x(), 1.f, 1e-6f);
  EXPECT_NEAR(moved.translation.y(), 3.f, 1e-6f);
  EXPECT_NEAR(moved.rotation, pi, 1e-6f);
}

TEST(Pose2f, MirrorIsPointReflection)
{
  const Pose2f p(0.5f, 1.f, -2.f);
  const Pose2f m = p.mirrored();
  EXPECT_FLOAT_EQ(m.translation.x(), -1.f);
  EXPECT_FLOAT_EQ(m.translation.y(), 2.f);
  EXPECT_NEAR(m.rotation, 0.5f - pi, 1e-6f);
  // A field point seen from p is where its mirror is seen from the mirrored pose.
  const Eigen::Vector2f point(2.f, 1.f);
  const Eigen::Vector2f relative = p.inverse() * point;
  const Eigen::Vector2f mirroredRelative = m.inverse() * (-point);
  EXPECT_NEAR((relative - mirroredRelative).norm(), 0.f, 1e-5f);
}
