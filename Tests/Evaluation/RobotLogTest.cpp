// A log as the robot binary records it (tessera --record), made on this computer: the NAO
// platform's sensing (NaoSensing, what tessera runs after each V4L2 frame) with a fake LoLA
// reporting the head's angles as the head sweeps, images rendered by the simulator from
// where the robot stands with its head so turned (this computer has no camera device: the
// renderer takes the driver's place), the Default scenario's cycle started at the pose the
// robot was placed at (tessera --pose), and the Logger with logger.json's selection and the
// header tessera writes. compasseval --log takes it as it takes an imported log: with the
// robot's own RobotPose as the truth, and with a table of true poses joined by time.
#include "Evaluation/LogCompassEvaluation.h"

#include "../Platform/Nao/FakeLola.h"
#include "Framework/Cycle.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"
#include "Modules/Modeling/SelfLocator/SelfLocator.h"
#include "Platform/Log/LogFile.h"
#include "Platform/Log/Logger.h"
#include "Platform/Nao/NaoRobot.h"
#include "Platform/Nao/NaoSensing.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/Image.h"
#include "Simulator/Renderer.h"
#include "Simulator/RobotPlacement.h"
#include "Simulator/Scene.h"
#include "Simulator/World.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

namespace tessera
{
namespace
{
using namespace tessera::testing;

constexpr int frames = 36;
const Pose2f placed(0.4f, -1.2f, 0.5f); // where the robot stands, its team's (the global) field frame

/** A fake LoLA that keeps sending the head angles it is told, counting the answers it gets. */
struct SweepingLola
{
  std::atomic<float> yaw{0.f};
  std::atomic<int> answered{0};
  std::atomic<bool> stop{false};
  FakeLola lola{[this](int fd)
                {
                  while(!stop)
                  {
                    const std::vector<std::uint8_t> message = sensorMessage(yaw.load(), 0.f, 0.f, 0.f);
                    writeAll(fd, message.data(), message.size());
                    if(!readAnswer(fd, 1000))
                      return;
                    ++answered;
                    std::this_thread::sleep_for(std::chrono::milliseconds(12)); // LoLA's 83 Hz
                  }
                }};

  /** Turns the head and waits until the body has read two messages saying so. */
  void turnHead(float to)
  {
    yaw = to;
    const int after = answered.load() + 2;
    while(answered.load() < after)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
};

class RobotLog : public ::testing::Test
{
protected:
  static std::filesystem::path dir;
  static std::vector<double> times; // each frame's FrameInfo time
  static double epochAtStart;

  static void SetUpTestSuite()
  {
    dir = std::filesystem::temp_directory_path() / ("tessera-robotlog-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir);
    Scene scene = loadScene("Scenes/Lab2012.json", {}, "Config");
    scene.noise.enabled = false;
    Config config = Config::fromRoot("Config", {"Default", "Lab2012", "Default"});
    // As tessera --pose: the SelfLocator starts where the robot was placed; the model is not saved here.
    SelfLocatorParameters locator;
    config.loadInto("selfLocator", locator);
    locator.filter.initialPlacement = InitialPlacement::startPose;
    locator.filter.startPose = placed;
    config.setOverride("selfLocator", nlohmann::json(locator));
    config.setOverride("backgroundMatcher", {{"loadModel", false}, {"saveModel", false}});

    Cycle cycle(config);
    Blackboard& blackboard = cycle.blackboard();
    const CameraIntrinsics intrinsics = blackboard.get<CameraIntrinsics>();
    const RobotDimensions dimensions = blackboard.get<RobotDimensions>();
    World world(scene, dimensions);
    Renderer renderer(scene, dimensions);
    const int index = findSceneRobot(world, 1, 1);
    world.placeRobot(index, placed);

    SweepingLola body;
    NaoPlatformParameters parameters;
    parameters.lolaSocket = body.lola.path;
    NaoSensing sensing(parameters, intrinsics, dimensions, true, steadySeconds());
    epochAtStart = sensing.epochAtStart();
    Logger logger(config, dir / "robot.log", {{"app", "tessera"}, {"epochAtStart", epochAtStart}});
    for(int k = 0; k < frames; ++k)
    {
      // The head sweeps from right to left and back, as HeadControl's search would.
      const float yaw = 1.1f * std::sin(2.f * pi * static_cast<float>(k) / static_cast<float>(frames));
      body.turnHead(yaw);
      world.robots()[static_cast<std::size_t>(index)].headYaw = yaw;
      world.robots()[static_cast<std::size_t>(index)].headPitch = 0.f;
      Image& image = blackboard.provide<Image>();
      renderer.renderCamera(world.cameraPose(index, true), intrinsics.upper, world.renderState(), index, image);
      image.timestamp = steadySeconds(); // as V4L2 stamps a frame
      sensing.write(blackboard, CameraId::upper);
      cycle.run();
      logger.record(blackboard, blackboard.get<FrameInfo>().frame);
      sensing.applyRequests(blackboard);
      times.push_back(blackboard.get<FrameInfo>().time);
    }
    body.stop = true;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir); }

  /** A table of the true pose, in seconds since 1970, for the frames from `first` on. */
  static std::filesystem::path table(const std::string& name, int first)
  {
    const std::filesystem::path file = dir / name;
    std::ofstream out(file);
    out.precision(17);
    out << "time,x,y,heading,marker\n";
    for(int k = first; k < frames; ++k)
      out << times[static_cast<std::size_t>(k)] + epochAtStart << "," << placed.translation.x() << ","
          << placed.translation.y() << "," << placed.rotation << ",robot\n";
    return file;
  }

  static LogCompassEvaluation evaluate(const PoseTableSource& truth = {})
  {
    LogCompassSetup setup;
    setup.log = dir / "robot.log";
    setup.folds = 3;
    setup.truth = truth;
    return evaluateCompassOnLog(setup);
  }
};
std::filesystem::path RobotLog::dir;
std::vector<double> RobotLog::times;
double RobotLog::epochAtStart = 0.0;
} // namespace

TEST_F(RobotLog, HoldsWhatCompassevalNeedsAsTheRobotSensedIt)
{
  const LogReader reader(dir / "robot.log");
  EXPECT_EQ(reader.header().recordedWith.at("app"), "tessera");
  EXPECT_EQ(reader.header().settings.at("location"), "Lab2012");
  ASSERT_EQ(reader.frameCount(), static_cast<std::size_t>(frames));
  for(std::size_t k = 0; k < reader.frameCount(); k += 9)
  {
    const nlohmann::json& r = reader.frame(k).representations;
    for(const char* name : {"Image", "CameraInfo", "JointAngles", "TorsoMatrix", "FrameInfo", "RobotPose"})
      EXPECT_TRUE(r.contains(name)) << name << " in frame " << k;
    // The head angle is LoLA's, the times the platform's clock.
    EXPECT_FLOAT_EQ(r.at("JointAngles").at("headYaw").get<float>(),
                    1.1f * std::sin(2.f * pi * static_cast<float>(k) / static_cast<float>(frames)));
    EXPECT_DOUBLE_EQ(r.at("FrameInfo").at("time").get<double>(), times[k]);
  }
}

TEST_F(RobotLog, CompassevalJudgesItOnTheRobotsOwnEstimate)
{
  const LogCompassEvaluation e = evaluate();
  EXPECT_EQ(e.truth, "RobotPose");
  EXPECT_EQ(e.robot, "Default");
  EXPECT_EQ(e.location, "Lab2012");
  ASSERT_EQ(e.images.size(), static_cast<std::size_t>(frames));
  EXPECT_EQ(e.skippedFrames, 0);
  // The robot stood still and knew where: the ring learned from two thirds of the sweep places
  // most of the rest within 20 deg.
  EXPECT_GE(e.all.judged, frames / 2) << logCompassEvaluationText(e);
  EXPECT_GE(e.all.withinTwenty, 0.5) << logCompassEvaluationText(e);
  // Its field lines lie near the markings: the simulated camera is the nominal one, but the pose is
  // the robot's estimate (a few cm off) and the platform's torso matrix takes the legs straight.
  int measured = 0;
  for(const ImageJudgement& j : e.images)
    if(j.linePoints >= 8)
    {
      ++measured;
      EXPECT_LT(j.markingsBefore, 6.0) << "frame " << j.frame;
    }
  EXPECT_GE(measured, frames / 3);
}

TEST_F(RobotLog, ATableOfTruePosesJoinsTheFramesByTime)
{
  PoseTableSource truth;
  truth.table = table("truth.csv", 0);
  truth.epoch = true;
  LogCompassEvaluation e = evaluate(truth);
  EXPECT_EQ(e.truth, "table " + truth.table.string());
  EXPECT_EQ(e.images.size(), static_cast<std::size_t>(frames));
  EXPECT_EQ(e.unposedFrames, 0);

  // A table that starts later leaves the frames before it without a true pose.
  truth.table = table("late.csv", 12);
  e = evaluate(truth);
  EXPECT_EQ(e.unposedFrames, 12);
  EXPECT_EQ(e.images.size(), static_cast<std::size_t>(frames - 12));

  // Without the epoch the table's 1.8e9 s meet no frame: too few to cross-validate, said so.
  truth.epoch = false;
  try
  {
    evaluate(truth);
    FAIL() << "no error";
  }
  catch(const std::exception& error)
  {
    EXPECT_NE(std::string(error.what()).find("0 frames with an image, camera data and table"), std::string::npos)
        << error.what();
  }
}
} // namespace tessera
