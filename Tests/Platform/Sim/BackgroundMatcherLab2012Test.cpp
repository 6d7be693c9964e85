// The background compass on rendered frames of Scenes/Lab2012.json (issue 5): the whole
// chain (CameraMatrixProvider, BackgroundWallProvider, TileProjector, HistogramProvider,
// BackgroundMatcher) learns the ring at known poses, then at 200 random poses with random
// head yaw its density is checked against the simulator's ground truth.
#include "Framework/Cycle.h"
#include "Platform/Sim/SimulatedRobot.h"
#include "Representations/Modeling/BackgroundModel.h"
#include "Representations/Modeling/OrientationPDF.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Simulator/Scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>

namespace tessera
{
namespace
{
ModulesConfig compassModules()
{
  return ModulesConfig{{"Image", "CameraInfo", "JointAngles", "FrameInfo", "TorsoMatrix", "InertialData",
                        "OdometryData", "GroundTruthRobotPose", "GroundTruthBall", "RobotPose", "SideConfidence"},
                       {{"FieldDimensions", "ConfigurationDataProvider"},
                        {"RobotDimensions", "ConfigurationDataProvider"},
                        {"CameraCalibration", "ConfigurationDataProvider"},
                        {"CameraIntrinsics", "ConfigurationDataProvider"},
                        {"BackgroundWall", "BackgroundWallProvider"},
                        {"CameraMatrix", "CameraMatrixProvider"},
                        {"BackgroundTiles", "TileProjector"},
                        {"TileHistograms", "HistogramProvider"},
                        {"OrientationPDF", "BackgroundMatcher"},
                        {"BackgroundModel", "BackgroundMatcher"}}};
}

struct Compass
{
  explicit Compass(const nlohmann::json& wall)
      : scene(loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json")), world(scene), renderer(scene),
        index(world.findRobot(1, 1)), robot(world, renderer, index, CameraIntrinsics{}),
        cycle(makeConfig(wall), compassModules())
  {
  }

  static Config makeConfig(const nlohmann::json& wall)
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    config.setOverride("backgroundMatcher", {{"loadModel", false}, {"saveModel", false}});
    if(!wall.is_null())
      config.setOverride("backgroundWallProvider", wall);
    return config;
  }

  /**
   * One upper-camera frame with the robot at `truth` (its team frame is the global frame:
   * team 1) and the head at `yaw`, while the localization believes `estimate`.
   */
  const OrientationPDF& frame(const Pose2f& truth, float yaw, const Pose2f& estimate, float sideConfidence)
  {
    world.placeRobot(index, truth);
    world.robots()[static_cast<std::size_t>(index)].headYaw = yaw;
    world.robots()[static_cast<std::size_t>(index)].headPitch = 0.f;
    robot.writeFrame(cycle.blackboard(), CameraId::upper);
    cycle.blackboard().provide<RobotPose>() = RobotPose{estimate, Eigen::Matrix3f::Identity(), true, 0.9f, 0.0};
    cycle.blackboard().provide<SideConfidence>().confidence = sideConfidence;
    cycle.run();
    return cycle.blackboard().get<OrientationPDF>();
  }

  int tilesSeen() const { return static_cast<int>(cycle.blackboard().get<BackgroundTiles>().tiles.size()); }

  Scene scene;
  World world;
  Renderer renderer;
  int index;
  SimulatedRobot robot;
  Cycle cycle;
};

float degreesBetween(float a, float b)
{
  return radToDeg(angleDistance(a, b));
}

struct Result
{
  int frames = 0;             // that see at least 4 tiles
  double tiles = 0.0;         // seen on average
  double withinTen = 0;       // % with the belief right: peak within 10 deg of the truth
  double rejected = 0;        // %: mirrored probability below 0.5
  double turnedWithinTen = 0; // % with the belief turned by up to 45 deg
  double mirrorRejected = 0;  // % with the belief mirrored: mirrored probability above 0.5
  double mirrorPeak = 0;      // %: peak within 10 deg of the truth
};

Result evaluate(const nlohmann::json& wall, const char* name)
{
  Compass compass(wall);
  // Learning at known poses: a few places on the field, the body turning in 20 degree
  // steps, the head looking ahead and to both sides.
  for(const Eigen::Vector2f& place :
      {Eigen::Vector2f(0.f, 0.f), Eigen::Vector2f(-1.5f, 0.8f), Eigen::Vector2f(1.5f, -0.8f),
       Eigen::Vector2f(-1.5f, -0.8f), Eigen::Vector2f(1.5f, 0.8f)})
    for(int step = 0; step < 18; ++step)
      for(const float yaw : {-0.5f, 0.f, 0.5f})
      {
        const Pose2f pose(normalizeAngle(degToRad(20.f * static_cast<float>(step))), place);
        compass.frame(pose, yaw, pose, 1.f);
      }
  const BackgroundModel& model = compass.cycle.blackboard().get<BackgroundModel>();
  EXPECT_EQ(model.learnedCount(), model.size()) << name;

  // 200 random poses on the field, random head yaw; nothing learned from here on. Three
  // beliefs each: the truth, the truth turned by up to 45 degrees, and its mirror image.
  std::mt19937 random(2012);
  std::uniform_real_distribution<float> x(-3.f, 3.f), y(-2.f, 2.f), angle(-pi, pi), yaw(-1.5f, 1.5f),
      error(-0.785f, 0.785f);
  int frames = 0, withinTen = 0, turnedWithinTen = 0, rejected = 0, mirrorRejected = 0, mirrorPeak = 0;
  double tilesSum = 0.0;
  for(int k = 0; k < 200; ++k)
  {
    const Pose2f truth(angle(random), x(random), y(random));
    const float headYaw = yaw(random);
    const Pose2f turned(normalizeAngle(truth.rotation + error(random)), truth.translation);

    const OrientationPDF right = compass.frame(truth, headYaw, truth, 0.5f);
    if(!right.isValid || compass.tilesSeen() < 4)
      continue;
    ++frames;
    tilesSum += compass.tilesSeen();
    withinTen += degreesBetween(right.peak, truth.rotation) <= 10.f ? 1 : 0;
    rejected += right.mirroredProbability < 0.5f ? 1 : 0;

    const OrientationPDF wrong = compass.frame(truth, headYaw, turned, 0.5f);
    turnedWithinTen += wrong.isValid && degreesBetween(wrong.peak, truth.rotation) <= 10.f ? 1 : 0;

    const OrientationPDF mirrored = compass.frame(truth, headYaw, truth.mirrored(), 0.5f);
    mirrorRejected += mirrored.isValid && mirrored.mirroredProbability > 0.5f ? 1 : 0;
    mirrorPeak += mirrored.isValid && degreesBetween(mirrored.peak, truth.rotation) <= 10.f ? 1 : 0;
  }
  const auto percent = [&](int count) { return 100.0 * count / std::max(frames, 1); };
  Result result{frames,
                tilesSum / std::max(frames, 1),
                percent(withinTen),
                percent(rejected),
                percent(turnedWithinTen),
                percent(mirrorRejected),
                percent(mirrorPeak)};
  std::printf("Lab2012, %s: %d of 200 frames see >= 4 tiles (%.1f on average)\n"
              "  belief = truth:          peak within 10 deg %.1f%%, mirror rejected %.1f%%\n"
              "  belief turned <= 45 deg: peak within 10 deg of the truth %.1f%%\n"
              "  belief = mirror image:   recognized as mirrored %.1f%%, peak within 10 deg of the truth %.1f%%\n",
              name, result.frames, result.tiles, result.withinTen, result.rejected, result.turnedWithinTen,
              result.mirrorRejected, result.mirrorPeak);
  return result;
}
} // namespace

TEST(BackgroundMatcherLab2012, FindsTheOrientationAndRejectsTheMirrorImage)
{
  // The virtual wall where the background is: Lab2012's panorama hangs on a sphere of 8 m
  // around the field centre, so the wall is a circle of 8 m. Then a tile shows the same
  // part of the background from wherever on the field it is seen.
  const Result result =
      evaluate(nlohmann::json::parse(
                   R"({"shape": "circle", "radius": 8.0, "tileWidth": 0.5, "rows": [{"bottom": 0.2, "top": 1.2}]})"),
               "wall on the backdrop (circle, 8 m)");
  EXPECT_GE(result.frames, 100);
  EXPECT_GE(result.withinTen, 90.0);
  EXPECT_GE(result.rejected, 99.0);
  EXPECT_GE(result.mirrorRejected, 99.0);
}

TEST(BackgroundMatcherLab2012, WallInFrontOfTheBackdropSuffersFromParallax)
{
  // The location's default wall, a rectangle 0.5 m beyond the carpet, stands 4 to 6 m in
  // front of the panorama: what a tile shows depends on where it is seen from, and a
  // model learned at a few places fits the others less well. Recorded, not a target:
  // the compass still beats chance by far.
  const Result result = evaluate(nullptr, "default wall (rectangle 0.5 m beyond the carpet)");
  EXPECT_GE(result.withinTen, 30.0);
  EXPECT_GE(result.rejected, 75.0);
}
} // namespace tessera
