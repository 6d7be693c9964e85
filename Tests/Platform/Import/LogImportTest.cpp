// logimport's importer on hand-made images and tables: the log holds what the table says,
// the pixels converted as worked out by hand, the camera model of the NAO version (against
// the manufacturer's published opening angles); missing or broken images are errors naming
// the file and the table's line, and leave no log behind; replay reads what it writes.
#include "Platform/Import/LogImport.h"

#include "Libs/Math/Angle.h"
#include "Platform/Import/ImageFile.h"
#include "Platform/Log/LogReplay.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/TorsoMatrix.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <random>

namespace tessera
{
namespace
{
const std::string header = "image,time,x,y,heading,head_yaw,head_pitch,torso_roll,torso_pitch,camera,nao,hip_height\n";

class LogImport : public ::testing::Test
{
protected:
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tessera-import-" + std::to_string(std::random_device{}()));

  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }

  /** A 640 x 480 PNG: the left half pure red, the right half grey 100 (BGR as OpenCV writes). */
  void writeImage(const std::string& name, int width = 640, int height = 480)
  {
    cv::Mat bgr(height, width, CV_8UC3, cv::Scalar(100, 100, 100));
    bgr(cv::Rect(0, 0, width / 2, height)).setTo(cv::Scalar(0, 0, 255));
    ASSERT_TRUE(cv::imwrite((dir / name).string(), bgr));
  }

  void writeTable(const std::string& rows) { std::ofstream(dir / "images.csv") << header << rows; }

  LogImportSetup setup() const
  {
    LogImportSetup s;
    s.table = dir / "images.csv";
    s.out = dir / "out.log";
    s.configRoot = std::filesystem::path(TESSERA_SOURCE_DIR) / "Config";
    return s;
  }

  std::string errorOf(const LogImportSetup& s)
  {
    try
    {
      importImageLog(s);
    }
    catch(const std::exception& e)
    {
      return e.what();
    }
    return "";
  }
};
} // namespace

TEST_F(LogImport, TheLogHoldsWhatTheTableSaysAndThePixelsAsTheCameraWouldDeliverThem)
{
  writeImage("a.png");
  writeImage("b.png");
  writeTable("a.png,0.5,1.5,-1,0.25,0.4,0.1,0,0.1,upper,V5,0.24\n"
             "b.png,1.0,-2,0.5,-3,0,0,0,0,upper,V5,\n");
  const LogImportResult result = importImageLog(setup());
  EXPECT_EQ(result.frames, 2u);
  EXPECT_EQ(result.robot, "Default");

  const LogReader reader(dir / "out.log");
  ASSERT_EQ(reader.frameCount(), 2u);
  EXPECT_EQ(reader.header().settings.at("robot"), "Default");
  EXPECT_EQ(reader.header().settings.at("scenario"), "Replay");
  const LogFrame a = reader.frame(0);
  const Image image = a.representations.at("Image").get<Image>();
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 480);
  // Red: Y 0.299 * 255 = 76.2 -> 76, U 128 - 43.03 -> 85, V 128 + 127.5 -> 255 (clamped); grey 100: 100, 128, 128.
  EXPECT_EQ(image.y(10, 10), 76);
  EXPECT_EQ(image.u(10, 10), 85);
  EXPECT_EQ(image.v(10, 10), 255);
  EXPECT_EQ(image.y(600, 470), 100);
  EXPECT_EQ(image.u(600, 470), 128);
  EXPECT_EQ(image.v(600, 470), 128);
  EXPECT_DOUBLE_EQ(image.timestamp, 0.5);

  const auto joints = a.representations.at("JointAngles").get<JointAngles>();
  EXPECT_FLOAT_EQ(joints.headYaw, 0.4f);
  EXPECT_FLOAT_EQ(joints.headPitch, 0.1f);
  const auto pose = a.representations.at("GroundTruthRobotPose").get<GroundTruthRobotPose>().pose;
  EXPECT_FLOAT_EQ(pose.translation.x(), 1.5f);
  EXPECT_FLOAT_EQ(pose.translation.y(), -1.f);
  EXPECT_FLOAT_EQ(pose.rotation, 0.25f);
  const auto robotPose = a.representations.at("RobotPose").get<RobotPose>();
  EXPECT_TRUE(robotPose.isValid);
  EXPECT_FLOAT_EQ(robotPose.pose.rotation, 0.25f);
  // Pitched 0.1 rad forward: the torso's x axis dips, z = (sin 0.1, 0, cos 0.1); the hip as the table says.
  const auto torso = a.representations.at("TorsoMatrix").get<TorsoMatrix>();
  EXPECT_NEAR(torso.pose.linear()(0, 2), std::sin(0.1f), 1e-6f);
  EXPECT_NEAR(torso.pose.linear()(2, 2), std::cos(0.1f), 1e-6f);
  EXPECT_FLOAT_EQ(torso.pose.translation().z(), 0.24f);
  // Without hip_height: the straight legs of robotDimensions.json, 0.04519 + 0.100 + 0.1029.
  const auto upright = reader.frame(1).representations.at("TorsoMatrix").get<TorsoMatrix>();
  EXPECT_NEAR(upright.pose.translation().z(), 0.24809f, 1e-5f);
  EXPECT_EQ(reader.frame(1).representations.at("FrameInfo").get<FrameInfo>().frame, 1);
}

TEST_F(LogImport, TheNaoVersionChoosesTheCameraModelWithThePublishedOpeningAngles)
{
  // Aldebaran's documentation: V4/V5 (MT9M114) 60.9 x 47.6 deg; V6 (OV5640) 56.3 x 43.7 deg.
  writeImage("a.png");
  for(const auto& [nao, robot, width, height] :
      {std::tuple{"V5", "Default", 60.9f, 47.6f}, std::tuple{"V4", "Default", 60.9f, 47.6f},
       std::tuple{"V6", "V6", 56.3f, 43.7f}})
  {
    writeTable(std::string("a.png,0,0,0,0,0,0,0,0,upper,") + nao + ",\n");
    EXPECT_EQ(importImageLog(setup()).robot, robot) << nao;
    const LogReader reader(dir / "out.log");
    EXPECT_EQ(reader.header().settings.at("robot"), robot);
    const auto info = reader.frame(0).representations.at("CameraInfo").get<CameraInfo>();
    EXPECT_NEAR(radToDeg(info.openingAngleWidth), width, 0.1f) << nao;
    EXPECT_NEAR(radToDeg(info.openingAngleHeight), height, 0.1f) << nao;
  }
}

TEST_F(LogImport, APictureAtAnotherResolutionKeepsTheModelsAnglesAndAMisshapenOneIsAnError)
{
  writeImage("big.png", 1280, 960);
  writeTable("big.png,0,0,0,0,0,0,0,0,upper,V6,\n");
  importImageLog(setup());
  const auto info = LogReader(dir / "out.log").frame(0).representations.at("CameraInfo").get<CameraInfo>();
  EXPECT_EQ(info.width, 1280);
  EXPECT_NEAR(radToDeg(info.openingAngleWidth), 56.3f, 0.1f);

  writeImage("wide.png", 640, 360);
  writeTable("wide.png,0,0,0,0,0,0,0,0,upper,V5,\n");
  EXPECT_EQ(errorOf(setup()), (dir / "images.csv").string() + ":2: " + (dir / "wide.png").string() +
                                  ": 640 x 360 pixels, not the aspect ratio of the upper camera's 640 x 480 (a "
                                  "cropped image has other opening angles)");
  writeImage("odd.png", 641, 481);
  writeTable("odd.png,0,0,0,0,0,0,0,0,upper,V5,\n");
  EXPECT_NE(errorOf(setup()).find("odd.png: 641 x 481 pixels; YUV422 pairs pixels, so the width must be even"),
            std::string::npos);
}

TEST_F(LogImport, RawYuyvIsTakenAsItIsAtTheModelsResolution)
{
  std::vector<char> bytes(320 * 240 * 2);
  for(std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<char>(i % 251);
  std::ofstream(dir / "raw.yuv", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::ofstream(dir / "short.yuv", std::ios::binary).write(bytes.data(), 1000);
  writeTable("raw.yuv,0,0,0,0,0,0,0,0,lower,V5,\n");
  importImageLog(setup());
  const Image image = LogReader(dir / "out.log").frame(0).representations.at("Image").get<Image>();
  EXPECT_EQ(image.camera, CameraId::lower);
  ASSERT_EQ(image.yuyv.size(), bytes.size());
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), image.yuyv.begin(),
                         [](char a, std::uint8_t b) { return static_cast<std::uint8_t>(a) == b; }));
  writeTable("short.yuv,0,0,0,0,0,0,0,0,lower,V5,\n");
  EXPECT_NE(errorOf(setup()).find("short.yuv: 1000 bytes, but raw YUYV of the lower camera's 320 x 240 pixels holds "
                                  "153600"),
            std::string::npos);
}

TEST_F(LogImport, AMissingOrBrokenImageIsAnErrorNamingItAndLeavesNoLog)
{
  writeImage("a.png");
  std::ofstream(dir / "broken.jpg") << "not a JPEG at all";
  const std::string table = (dir / "images.csv").string();
  writeTable("a.png,0,0,0,0,0,0,0,0,upper,V5,\nmissing.png,0,0,0,0,0,0,0,0,upper,V5,\n");
  EXPECT_EQ(errorOf(setup()), table + ":3: " + (dir / "missing.png").string() + ": no such image file");
  EXPECT_FALSE(std::filesystem::exists(dir / "out.log"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.log.part"));
  writeTable("a.png,0,0,0,0,0,0,0,0,upper,V5,\nbroken.jpg,0,0,0,0,0,0,0,0,upper,V5,\n");
  EXPECT_EQ(errorOf(setup()), table + ":3: " + (dir / "broken.jpg").string() +
                                  ": cannot be decoded as an image (JPEG, PNG, or raw YUYV named .yuv)");
  EXPECT_FALSE(std::filesystem::exists(dir / "out.log"));
}

TEST_F(LogImport, OneLogHoldsOneNaoVersion)
{
  writeImage("a.png");
  writeTable("a.png,0,0,0,0,0,0,0,0,upper,V5,\na.png,0,0,0,0,0,0,0,0,upper,V6,\n");
  EXPECT_EQ(errorOf(setup()), (dir / "images.csv").string() +
                                  ":3: column 'nao': V6, but line 2 says V5; one log holds one robot, import them "
                                  "separately");
}

TEST_F(LogImport, ReplayRunsTheCompassChainOnTheImportedLog)
{
  writeImage("a.png");
  writeTable("a.png,0,0,0,0,0.3,0.2,0,0,upper,V5,0.235\n");
  importImageLog(setup());
  const LogReader reader(dir / "out.log");
  std::vector<std::string> options = {"--config", (std::filesystem::path(TESSERA_SOURCE_DIR) / "Config").string()};
  LogReplay replay(dir / "out.log", replayConfig(reader.header(), options));
  ASSERT_TRUE(replay.step());
  const CameraMatrix& camera = replay.cycle().blackboard().get<CameraMatrix>();
  EXPECT_TRUE(camera.isValid);
  // The hip 0.235 m up, the neck 0.2115 m above it, the camera's mount (0.05871 forward, 0.06364
  // up) turned down by the head's pitch of 0.2 rad.
  EXPECT_NEAR(camera.pose.translation().z(), 0.235f + 0.2115f + 0.06364f * std::cos(0.2f) - 0.05871f * std::sin(0.2f),
              1e-5f);
}
} // namespace tessera
