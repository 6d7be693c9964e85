// CameraMatrixProvider through a Cycle: camera heights and ground points worked out by
// hand for the head straight, pitched and yawed, upper against lower camera, an invalid
// torso, joint angles that are no numbers, the round trip point -> pixel -> ground point with
// the provided matrix, and the camera sizes cameraIntrinsics.json may give.
// Default RobotDimensions (NAO V4/V5): hipToNeck 0.2115, upper camera (0.05871, 0.06364,
// tilt 1.2 deg), lower camera (0.05071, 0.01774, tilt 39.7 deg); torso 0.3 m up.
#include "Modules/Perception/CameraMatrixProvider/CameraMatrixProvider.h"
#include "Framework/Cycle.h"
#include "Tools/Geometry/Projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

using namespace tessera;

namespace
{
class CameraMatrixProviderTest : public ::testing::Test
{
protected:
  CameraMatrixProviderTest()
      : cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config"),
              ModulesConfig{{"JointAngles", "TorsoMatrix", "RobotDimensions", "CameraCalibration", "CameraInfo"},
                            {{"CameraMatrix", "CameraMatrixProvider"}}})
  {
    cycle.blackboard().provide<TorsoMatrix>().pose = Eigen::Isometry3f(Eigen::Translation3f(0.f, 0.f, 0.3f));
  }

  const CameraMatrix& run(float yaw, float pitch, CameraId camera = CameraId::upper)
  {
    cycle.blackboard().provide<JointAngles>() = JointAngles{yaw, pitch, 0.0};
    cycle.blackboard().provide<CameraInfo>() =
        camera == CameraId::upper ? CameraIntrinsics{}.upper : CameraIntrinsics{}.lower;
    cycle.run();
    return cycle.blackboard().get<CameraMatrix>();
  }

  /** Where the optical axis (the ray through the image centre) meets the ground. */
  Eigen::Vector2f centreOnGround(const CameraMatrix& m, const CameraInfo& info)
  {
    const auto g = imageToGround(info.opticalCenter(), m, info);
    EXPECT_TRUE(g);
    return g ? *g : Eigen::Vector2f::Zero();
  }

  Cycle cycle;
};
} // namespace

TEST_F(CameraMatrixProviderTest, HeadStraight)
{
  const CameraMatrix& m = run(0.f, 0.f);
  EXPECT_TRUE(m.isValid);
  EXPECT_EQ(m.camera, CameraId::upper);
  // 0.3 + 0.2115 + 0.06364 = 0.57514 high; axis down 1.2 deg: 0.05871 + 0.57514 / tan(0.020944)
  // = 27.5155
  EXPECT_NEAR(m.pose.translation().x(), 0.05871f, 1e-5f);
  EXPECT_NEAR(m.pose.translation().z(), 0.57514f, 1e-5f);
  EXPECT_NEAR(centreOnGround(m, CameraIntrinsics{}.upper).x(), 27.5155f, 0.01f);
}

TEST_F(CameraMatrixProviderTest, HeadPitched)
{
  const CameraMatrix& m = run(0.f, 0.5f);
  // x = 0.05871 cos 0.5 + 0.06364 sin 0.5; z = 0.5115 - 0.05871 sin 0.5 + 0.06364 cos 0.5
  EXPECT_NEAR(m.pose.translation().x(), 0.082034f, 1e-5f);
  EXPECT_NEAR(m.pose.translation().z(), 0.539202f, 1e-5f);
  // 0.082034 + 0.539202 / tan(0.520944)
  EXPECT_NEAR(centreOnGround(m, CameraIntrinsics{}.upper).x(), 1.021712f, 1e-4f);
}

TEST_F(CameraMatrixProviderTest, HeadYawed)
{
  const CameraMatrix& m = run(0.6f, 0.3f);
  // reach 0.074895 + 0.554948 / tan(0.320944) = 1.744224 along 0.6 rad
  EXPECT_NEAR(m.pose.translation().y(), 0.042289f, 1e-5f);
  const Eigen::Vector2f g = centreOnGround(m, CameraIntrinsics{}.upper);
  EXPECT_NEAR(g.x(), 1.744224f * std::cos(0.6f), 2e-4f);
  EXPECT_NEAR(g.y(), 1.744224f * std::sin(0.6f), 2e-4f);
}

TEST_F(CameraMatrixProviderTest, LowerCamera)
{
  const CameraMatrix& m = run(0.f, 0.f, CameraId::lower);
  EXPECT_EQ(m.camera, CameraId::lower);
  // 0.5115 + 0.01774 = 0.52924 high; 0.05071 + 0.52924 / tan(0.692896) = 0.688182
  EXPECT_NEAR(m.pose.translation().z(), 0.52924f, 1e-5f);
  EXPECT_NEAR(centreOnGround(m, CameraIntrinsics{}.lower).x(), 0.688182f, 1e-4f);
}

TEST_F(CameraMatrixProviderTest, InvalidTorsoGivesInvalidMatrix)
{
  cycle.blackboard().provide<TorsoMatrix>().isValid = false;
  EXPECT_FALSE(run(0.f, 0.f).isValid);
}

TEST_F(CameraMatrixProviderTest, RoundTripPointPixelGround)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> yaw(-1.f, 1.f), pitch(0.f, 0.5f), x(0.5f, 5.f), y(-3.f, 3.f);
  for(int k = 0; k < 100; ++k)
  {
    const CameraId camera = k % 2 ? CameraId::upper : CameraId::lower;
    const CameraInfo info = camera == CameraId::upper ? CameraIntrinsics{}.upper : CameraIntrinsics{}.lower;
    const CameraMatrix m = run(yaw(rng), pitch(rng), camera);
    const Eigen::Vector3f point(x(rng), y(rng), 0.f);
    const auto pixel = robotToImage(point, m, info);
    if(!pixel)
      continue;
    const auto ground = imageToGround(*pixel, m, info);
    ASSERT_TRUE(ground);
    EXPECT_NEAR(ground->x(), point.x(), 1e-3f * point.norm());
    EXPECT_NEAR(ground->y(), point.y(), 1e-3f * point.norm());
  }
}

TEST(CameraConfiguration, ShippedRobotFiles)
{
  // Robots/Default: NAO V4/V5, 60.97 deg wide: f = 320 / tan(30.485 deg) = 543.58 px.
  // Robots/V6: 56.3 deg wide: f = 320 / tan(28.15 deg) = 598.05 px; 43.7 deg high:
  // 240 / tan(21.85 deg) = 598.53 px. The dimensions are the defaults in both.
  for(const auto& [robot, focal, focalHeight] :
      {std::tuple{"Default", 543.58f, 543.64f}, std::tuple{"V6", 598.05f, 598.53f}})
  {
    SCOPED_TRACE(robot);
    Cycle cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config", ConfigSelection{robot, "Default", "Default"}),
                ModulesConfig{{},
                              {{"RobotDimensions", "ConfigurationDataProvider"},
                               {"CameraCalibration", "ConfigurationDataProvider"},
                               {"CameraIntrinsics", "ConfigurationDataProvider"}}});
    const CameraIntrinsics& intrinsics = cycle.blackboard().get<CameraIntrinsics>();
    EXPECT_NEAR(intrinsics.upper.focalLength(), focal, 0.01f);
    EXPECT_NEAR(intrinsics.upper.focalLengthHeight(), focalHeight, 0.01f);
    EXPECT_EQ(intrinsics.lower.width, 320);
    EXPECT_NEAR(intrinsics.lower.focalLength(), 0.5f * focal, 0.01f);
    EXPECT_EQ(nlohmann::json(cycle.blackboard().get<RobotDimensions>()), nlohmann::json(RobotDimensions{}));
    EXPECT_EQ(nlohmann::json(cycle.blackboard().get<CameraCalibration>()), nlohmann::json(CameraCalibration{}));
  }
}

TEST_F(CameraMatrixProviderTest, JointAnglesThatAreNoNumbersGiveNoValidMatrix)
{
  // As a corrupt log or a broken sensor would deliver them: the matrix is NaN, and invalid.
  EXPECT_FALSE(run(std::nanf(""), 0.f).isValid);
  EXPECT_FALSE(run(0.f, std::numeric_limits<float>::infinity()).isValid);
  EXPECT_TRUE(run(0.f, 0.f).isValid);
}

TEST(CameraIntrinsicsFile, ASizeWithoutPixelsOrBeyondAnyCameraNamesFileAndKey)
{
  const auto message = [](const nlohmann::json& upper)
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    config.setOverride("cameraIntrinsics", {{"upper", upper}});
    CameraIntrinsics intrinsics;
    try
    {
      config.loadInto("cameraIntrinsics", intrinsics);
    }
    catch(const ConfigError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Width 0 reached OpenCV as an empty image (its assertion !_src.empty()).
  EXPECT_NE(message({{"width", 0}}).find("cameraIntrinsics.json: key 'upper.width': must be an integer in [2, 4096]"),
            std::string::npos)
      << message({{"width", 0}});
  EXPECT_NE(message({{"height", 100000}}).find("key 'upper.height'"), std::string::npos);
  EXPECT_EQ(message({{"width", 320}, {"height", 240}}), "no error");
}
