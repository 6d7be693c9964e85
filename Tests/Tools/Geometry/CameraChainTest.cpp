// The NAO camera chain against positions and ground points worked out by hand:
//   neck = torso + (0, 0, hipToNeck); camera = neck + Rz(yaw) Ry(pitch) (x, 0, z);
//   the optical axis is pitched down by pitch + mount tilt and meets the ground at
//   camera.x + camera.z / tan(pitch + tilt) along the yaw direction.
// Default RobotDimensions (NAO V4/V5): hipToNeck 0.2115, upper camera (0.05871, 0.06364,
// 1.2 deg), lower camera (0.05071, 0.01774, 39.7 deg); torso 0.3 m over the ground.
#include "Tools/Geometry/CameraChain.h"
#include "Tools/Geometry/Projection.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
const Eigen::Isometry3f standing(Eigen::Translation3f(0.f, 0.f, 0.3f));

/** Where the optical axis meets the ground (robot frame). */
Eigen::Vector2f axisOnGround(const Eigen::Isometry3f& camera)
{
  const auto point = rayToPlane({camera.translation(), camera.linear() * Eigen::Vector3f::UnitX()});
  EXPECT_TRUE(point);
  return point ? Eigen::Vector2f(point->head<2>()) : Eigen::Vector2f::Zero();
}

void expectNear(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float tolerance)
{
  EXPECT_NEAR(a.x(), b.x(), tolerance);
  EXPECT_NEAR(a.y(), b.y(), tolerance);
  EXPECT_NEAR(a.z(), b.z(), tolerance);
}
} // namespace

TEST(CameraChain, HeadStraightUpperCamera)
{
  const Eigen::Isometry3f c = cameraPoseInRobot(standing, 0.f, 0.f, {}, {}, CameraId::upper);
  // 0.3 + 0.2115 + 0.06364 = 0.57514
  expectNear(c.translation(), {0.05871f, 0.f, 0.57514f}, 1e-5f);
  // 0.05871 + 0.57514 / tan(0.020944) = 27.5155
  EXPECT_NEAR(axisOnGround(c).x(), 27.5155f, 0.01f);
  EXPECT_NEAR(axisOnGround(c).y(), 0.f, 1e-4f);
}

TEST(CameraChain, HeadPitchedUpperCamera)
{
  const Eigen::Isometry3f c = cameraPoseInRobot(standing, 0.f, 0.5f, {}, {}, CameraId::upper);
  // x = 0.05871 cos 0.5 + 0.06364 sin 0.5 = 0.082034; z = 0.5115 - 0.05871 sin 0.5 + 0.06364 cos
  // 0.5 = 0.539202
  expectNear(c.translation(), {0.082034f, 0.f, 0.539202f}, 1e-5f);
  // 0.082034 + 0.539202 / tan(0.520944) = 1.021712
  EXPECT_NEAR(axisOnGround(c).x(), 1.021712f, 1e-4f);
}

TEST(CameraChain, HeadYawedAndPitchedUpperCamera)
{
  const Eigen::Isometry3f c = cameraPoseInRobot(standing, 0.6f, 0.3f, {}, {}, CameraId::upper);
  // horizontal offset r = 0.05871 cos 0.3 + 0.06364 sin 0.3 = 0.074895, turned by 0.6 rad
  expectNear(c.translation(), {0.061813f, 0.042289f, 0.554948f}, 1e-5f);
  // reach r + 0.554948 / tan(0.320944) = 1.744224 along 0.6 rad
  const Eigen::Vector2f g = axisOnGround(c);
  EXPECT_NEAR(g.x(), 1.439571f, 2e-4f);
  EXPECT_NEAR(g.y(), 0.984863f, 2e-4f);
}

TEST(CameraChain, LowerCameraSitsLowerAndLooksSteeper)
{
  const Eigen::Isometry3f c = cameraPoseInRobot(standing, 0.f, 0.f, {}, {}, CameraId::lower);
  // 0.5115 + 0.01774 = 0.52924; ground at 0.05071 + 0.52924 / tan(0.692896) = 0.688182
  expectNear(c.translation(), {0.05071f, 0.f, 0.52924f}, 1e-5f);
  EXPECT_NEAR(axisOnGround(c).x(), 0.688182f, 1e-4f);
  const Eigen::Isometry3f upper = cameraPoseInRobot(standing, 0.f, 0.f, {}, {}, CameraId::upper);
  // The two camera centres are 0.0459 m apart vertically and 0.008 m horizontally.
  EXPECT_NEAR(upper.translation().z() - c.translation().z(), 0.0459f, 1e-5f);
  EXPECT_NEAR(upper.translation().x() - c.translation().x(), 0.008f, 1e-5f);
}

TEST(CameraChain, TiltedTorso)
{
  const Eigen::Isometry3f torso = standing * Eigen::AngleAxisf(0.1f, Eigen::Vector3f::UnitY());
  const Eigen::Isometry3f c = cameraPoseInRobot(torso, 0.f, 0.f, {}, {}, CameraId::upper);
  // neck = (0.2115 sin 0.1, 0, 0.3 + 0.2115 cos 0.1); camera offset turned by 0.1 rad
  expectNear(c.translation(), {0.085885f, 0.f, 0.567904f}, 1e-5f);
  EXPECT_NEAR(axisOnGround(c).x(), 4.758564f, 2e-3f);
}

TEST(CameraChain, CalibrationCorrections)
{
  RobotDimensions dims;
  CameraCalibration calibration;
  calibration.upperCamera.pan = 0.1f;
  // Pitch the head up by the mount tilt so that the upper camera looks level; the pan
  // correction then turns the optical axis 0.1 rad to the left.
  const Eigen::Isometry3f c =
      cameraPoseInRobot(standing, 0.f, -dims.upperCamera.tilt, dims, calibration, CameraId::upper);
  expectNear(c.linear() * Eigen::Vector3f::UnitX(), {std::cos(0.1f), std::sin(0.1f), 0.f}, 1e-5f);
  // A tilt correction adds to the head pitch.
  calibration = {};
  calibration.upperCamera.tilt = 0.2f;
  const Eigen::Isometry3f tilted = cameraPoseInRobot(standing, 0.3f, 0.3f, dims, calibration, CameraId::upper);
  const Eigen::Isometry3f pitched = cameraPoseInRobot(standing, 0.3f, 0.3f, dims, {}, CameraId::upper);
  const Eigen::Vector3f axis = tilted.linear() * Eigen::Vector3f::UnitX();
  const Eigen::Vector3f reference = pitched.linear() * Eigen::Vector3f::UnitX();
  EXPECT_NEAR(std::asin(-axis.z()) - std::asin(-reference.z()), 0.2f, 1e-4f);
  // The lower camera's correction does not move the upper camera.
  calibration = {};
  calibration.lowerCamera.tilt = 0.2f;
  EXPECT_TRUE(cameraPoseInRobot(standing, 0.1f, 0.2f, dims, calibration, CameraId::upper)
                  .isApprox(cameraPoseInRobot(standing, 0.1f, 0.2f, dims, {}, CameraId::upper)));
}
