// Projection helpers against hand-worked pinhole numbers. The camera used has 90 x 73.74
// deg opening angles at 640 x 480, so that both focal lengths are exactly 320 pixels.
#include "Tools/Geometry/Projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tessera;

namespace
{
CameraInfo simpleCamera()
{
  CameraInfo info;
  info.width = 640;
  info.height = 480;
  info.openingAngleWidth = 2.f * std::atan(1.f);    // tan(half) = 320 / 320
  info.openingAngleHeight = 2.f * std::atan(0.75f); // tan(half) = 240 / 320
  return info;
}

CameraMatrix cameraAt(float height, float pitch = 0.f, float roll = 0.f)
{
  CameraMatrix m;
  m.pose = Eigen::Translation3f(0.f, 0.f, height) * Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) *
           Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX());
  m.isValid = true;
  return m;
}
} // namespace

TEST(Projection, FocalLengthsOfTheTestCamera)
{
  EXPECT_NEAR(simpleCamera().focalLength(), 320.f, 1e-3f);
  EXPECT_NEAR(simpleCamera().focalLengthHeight(), 320.f, 1e-3f);
}

TEST(Projection, LevelCameraProjectsByHand)
{
  const CameraInfo info = simpleCamera();
  const CameraMatrix m = cameraAt(0.5f);
  // Straight ahead at camera height: the optical centre.
  auto p = robotToImage({2.f, 0.f, 0.5f}, m, info);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 320.f, 1e-3f);
  EXPECT_NEAR(p->y(), 240.f, 1e-3f);
  // 0.5 m to the left at 2 m: 320 - 320 * 0.5 / 2 = 240.
  p = robotToImage({2.f, 0.5f, 0.5f}, m, info);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 240.f, 1e-3f);
  EXPECT_NEAR(p->y(), 240.f, 1e-3f);
  // On the ground at 2 m: 0.5 m below the axis, 240 + 320 * 0.5 / 2 = 320.
  p = robotToImage({2.f, 0.f, 0.f}, m, info);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->y(), 320.f, 1e-3f);
  // Behind the camera: nothing.
  EXPECT_FALSE(robotToImage({-1.f, 0.f, 0.5f}, m, info));
  EXPECT_FALSE(robotToImage({0.f, 1.f, 0.5f}, m, info));
}

TEST(Projection, PixelToGroundByHand)
{
  const CameraInfo info = simpleCamera();
  // Level at 0.5 m: row 320 is 80 px below the centre, ray slope 80 / 320 = 1/4: ground at 2 m.
  auto g = imageToGround({320.f, 320.f}, cameraAt(0.5f), info);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->x(), 2.f, 1e-4f);
  EXPECT_NEAR(g->y(), 0.f, 1e-5f);
  // Column 160 is 160 px left of the centre: y = 2 * 160 / 320 = 1.
  g = imageToGround({160.f, 320.f}, cameraAt(0.5f), info);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->x(), 2.f, 1e-4f);
  EXPECT_NEAR(g->y(), 1.f, 1e-4f);
  // Pitched 45 deg down at 1 m: the optical axis meets the ground at 1 m.
  g = imageToGround({320.f, 240.f}, cameraAt(1.f, std::atan(1.f)), info);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->x(), 1.f, 1e-4f);
  // At and above the horizon of a level camera there is no ground point.
  EXPECT_FALSE(imageToGround({320.f, 240.f}, cameraAt(0.5f), info));
  EXPECT_FALSE(imageToGround({320.f, 100.f}, cameraAt(0.5f), info));
  // A ray to a raised plane: level camera at 0.5 m, row 160 rises by 1/4: z = 1 at 2 m.
  const auto raised = rayToPlane(imageToRay({320.f, 160.f}, cameraAt(0.5f), info), 1.f);
  ASSERT_TRUE(raised);
  EXPECT_NEAR(raised->x(), 2.f, 1e-4f);
}

TEST(Projection, FieldToRobot)
{
  // Robot at (1, 2) facing field +y: a point 1 m further along field +y is 1 m ahead,
  // field (0, 2) is 1 m to its left.
  const Pose2f pose(pi / 2.f, 1.f, 2.f);
  Eigen::Vector3f r = fieldToRobot({1.f, 3.f, 0.2f}, pose);
  EXPECT_NEAR(r.x(), 1.f, 1e-6f);
  EXPECT_NEAR(r.y(), 0.f, 1e-6f);
  EXPECT_NEAR(r.z(), 0.2f, 1e-6f);
  r = fieldToRobot({0.f, 2.f, 0.f}, pose);
  EXPECT_NEAR(r.x(), 0.f, 1e-6f);
  EXPECT_NEAR(r.y(), 1.f, 1e-6f);
}

TEST(Projection, HorizonOfLevelPitchedAndRolledCameras)
{
  const CameraInfo info = simpleCamera();
  Horizon h = horizon(cameraAt(0.5f), info);
  ASSERT_TRUE(h.exists);
  EXPECT_NEAR(*h.yAt(0.f), 240.f, 1e-3f);
  EXPECT_NEAR(*h.yAt(640.f), 240.f, 1e-3f);
  EXPECT_TRUE(h.isAbove({100.f, 100.f}));
  EXPECT_FALSE(h.isAbove({100.f, 300.f}));
  // Pitched down by 45 deg: the horizon is 320 * tan(45 deg) = 320 px above the centre.
  h = horizon(cameraAt(0.5f, std::atan(1.f)), info);
  ASSERT_TRUE(h.exists);
  EXPECT_NEAR(*h.yAt(123.f), -80.f, 1e-3f);
  // Rolled by 45 deg about the optical axis (left side up): the horizon runs through
  // the centre with v - 240 = 320 - u, so through (420, 140) and (220, 340).
  h = horizon(cameraAt(0.5f, 0.f, std::atan(1.f)), info);
  ASSERT_TRUE(h.exists);
  EXPECT_NEAR(*h.yAt(420.f), 140.f, 1e-3f);
  EXPECT_NEAR(*h.yAt(220.f), 340.f, 1e-3f);
  // Looking straight down: no horizon, every ray descends.
  h = horizon(cameraAt(0.5f, pi / 2.f), info);
  EXPECT_FALSE(h.exists);
  EXPECT_FALSE(h.isAbove({320.f, 0.f}));
}

TEST(Projection, HorizonIsWhereFarGroundPointsProject)
{
  const CameraInfo info;
  const CameraMatrix m = cameraAt(0.45f, 0.3f, 0.1f);
  const Horizon h = horizon(m, info);
  ASSERT_TRUE(h.exists);
  for(float y : {-2000.f, 0.f, 3000.f})
  {
    const auto far = robotToImage({1e5f, y, 0.f}, m, info);
    ASSERT_TRUE(far);
    EXPECT_NEAR(h.side(*far), 0.f, 0.05f);
    const auto near = robotToImage({3.f, y * 1e-3f, 0.f}, m, info);
    ASSERT_TRUE(near);
    EXPECT_LT(h.side(*near), 0.f);
    const auto high = robotToImage({3.f, y * 1e-3f, 2.f}, m, info);
    ASSERT_TRUE(high);
    EXPECT_GT(h.side(*high), 0.f);
  }
}

TEST(Projection, RoundTripPixelGroundPixel)
{
  const CameraInfo info; // NAO V4/V5 upper camera
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 640.f), v(0.f, 480.f), angle(-0.5f, 0.5f);
  for(int k = 0; k < 200; ++k)
  {
    CameraMatrix m = cameraAt(0.5f, 0.35f + 0.5f * angle(rng), 0.2f * angle(rng));
    m.pose.prerotate(Eigen::AngleAxisf(angle(rng), Eigen::Vector3f::UnitZ()));
    const Eigen::Vector2f pixel(u(rng), v(rng));
    const auto ground = imageToGround(pixel, m, info);
    if(!ground)
    {
      EXPECT_TRUE(horizon(m, info).isAbove(pixel) || std::abs(horizon(m, info).side(pixel)) < 1e-3f);
      continue;
    }
    const auto back = robotToImage({ground->x(), ground->y(), 0.f}, m, info);
    ASSERT_TRUE(back);
    EXPECT_NEAR(back->x(), pixel.x(), 2e-2f);
    EXPECT_NEAR(back->y(), pixel.y(), 2e-2f);
  }
}
