// The Sim platform: what it writes each frame, in the robot's own team frame, agrees with
// the simulated world; without noise the CameraMatrixProvider, fed by it through a Cycle,
// reproduces the simulator's camera pose and the images are the nominal robot's, bit for
// bit; with noise the CameraMatrix is off by no more than the noise allows and the image
// carries its noise; motion and head requests reach the body.
#include "Platform/Sim/SimulatedRobot.h"
#include "Framework/Cycle.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GroundTruthBall.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Infrastructure/InertialData.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Representations/MotionControl/OdometryData.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/TorsoMatrix.h"
#include "Simulator/Scene.h"
#include "Tools/Geometry/CameraChain.h"

#include <gtest/gtest.h>

namespace tessera
{
namespace
{
Scene lab()
{
  return loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
}

/** The nominal robot: its platform's data are exact. */
Scene exactLab()
{
  Scene scene = lab();
  scene.noise.enabled = false;
  return scene;
}

/** The angle (rad) of the rotation between two poses' orientations. */
float rotationBetween(const Eigen::Isometry3f& a, const Eigen::Isometry3f& b)
{
  return Eigen::AngleAxisf(a.rotation().transpose() * b.rotation()).angle();
}

ModulesConfig simModules()
{
  return ModulesConfig{{"Image", "CameraInfo", "JointAngles", "FrameInfo", "TorsoMatrix", "InertialData",
                        "OdometryData", "GroundTruthRobotPose", "GroundTruthBall"},
                       {{"CameraMatrix", "CameraMatrixProvider"},
                        {"RobotDimensions", "ConfigurationDataProvider"},
                        {"CameraCalibration", "ConfigurationDataProvider"}}};
}
} // namespace

TEST(SimulatedRobot, CameraMatrixProviderReproducesTheSimulatedCameraPose)
{
  const Scene scene = exactLab();
  World world(scene);
  Renderer renderer(scene);
  const int index = world.findRobot(1, 2);
  world.robots()[static_cast<std::size_t>(index)].headYaw = 0.4f;
  world.robots()[static_cast<std::size_t>(index)].headPitch = 0.2f;
  SimulatedRobot robot(world, renderer, index, CameraIntrinsics{});
  Cycle cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config"), simModules());
  for(const CameraId camera : {CameraId::upper, CameraId::lower})
  {
    robot.writeFrame(cycle.blackboard(), camera);
    cycle.run();
    const CameraMatrix& matrix = cycle.blackboard().get<CameraMatrix>();
    const Pose2f pose = world.robots()[static_cast<std::size_t>(index)].pose;
    const Eigen::Isometry3f ground = Eigen::Translation3f(pose.translation.x(), pose.translation.y(), 0.f) *
                                     Eigen::AngleAxisf(pose.rotation, Eigen::Vector3f::UnitZ());
    const Eigen::Isometry3f expected = ground.inverse() * world.cameraPose(index, camera == CameraId::upper);
    EXPECT_TRUE(matrix.pose.isApprox(expected, 1e-5f)) << matrix.pose.matrix() << "\n" << expected.matrix();
    EXPECT_TRUE(matrix.isValid);
    const Image& image = cycle.blackboard().get<Image>();
    EXPECT_EQ(image.width, camera == CameraId::upper ? 640 : 320);
    EXPECT_EQ(image.camera, camera);
  }
  EXPECT_EQ(cycle.blackboard().get<FrameInfo>().frame, 1);
  EXPECT_FLOAT_EQ(cycle.blackboard().get<JointAngles>().headYaw, 0.4f);
  // A standing NAO: the torso upright above the ground point, at the walk's hip height.
  const TorsoMatrix& torso = cycle.blackboard().get<TorsoMatrix>();
  EXPECT_TRUE(torso.pose.isApprox(Eigen::Isometry3f(Eigen::Translation3f(0.f, 0.f, scene.walk.standHipHeight)), 1e-5f));
}

TEST(SimulatedRobot, WithoutNoiseTheImagesAreTheNominalRobotsBitForBit)
{
  const Scene scene = exactLab();
  World world(scene);
  Renderer renderer(scene);
  const int index = world.findRobot(1, 2);
  SimulatedNao& nao = world.robots()[static_cast<std::size_t>(index)];
  nao.command.walkSpeed = Pose2f(0.3f, 0.2f, 0.05f); // walking: the sway would rock the camera
  nao.command.headYaw = 0.3f;
  for(int i = 0; i < 100; ++i)
    world.step();
  SimulatedRobot robot(world, renderer, index, CameraIntrinsics{});
  Blackboard blackboard;
  robot.writeFrame(blackboard, CameraId::upper);
  // The nominal camera: the chain without corrections on the upright, unswayed torso.
  Eigen::Isometry3f torso = Eigen::Isometry3f::Identity();
  torso.translate(Eigen::Vector3f(nao.pose.translation.x(), nao.pose.translation.y(), scene.walk.standHipHeight));
  torso.rotate(Eigen::AngleAxisf(nao.pose.rotation, Eigen::Vector3f::UnitZ()));
  const Eigen::Isometry3f camera =
      cameraPoseInRobot(torso, nao.headYaw, nao.headPitch, world.dimensions(), CameraCalibration{}, CameraId::upper);
  Image nominal;
  renderer.renderCamera(camera, CameraInfo{}, world.renderState(), index, nominal);
  EXPECT_EQ(blackboard.get<Image>().yuyv, nominal.yuyv);
  EXPECT_EQ(blackboard.get<JointAngles>().headYaw, nao.headYaw);
  EXPECT_EQ(blackboard.get<JointAngles>().headPitch, nao.headPitch);
  EXPECT_TRUE(blackboard.get<TorsoMatrix>().pose.isApprox(
      Eigen::Isometry3f(Eigen::Translation3f(0.f, 0.f, scene.walk.standHipHeight)), 1e-6f));
}

TEST(SimulatedRobot, WithNoiseTheCameraMatrixIsOffByNoMoreThanTheNoiseAllows)
{
  const Scene scene = lab();
  const NoiseModel& noise = scene.noise;
  World world(scene);
  Renderer renderer(scene);
  Cycle cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config"), simModules());
  for(SimulatedNao& nao : world.robots())
    nao.command.headYaw = 0.4f, nao.command.headPitch = 0.2f;
  for(int i = 0; i < 20; ++i) // the heads get there
    world.step();
  float largest = 0.f;
  for(int index = 0; index < static_cast<int>(world.robots().size()); ++index)
  {
    SimulatedRobot robot(world, renderer, index, CameraIntrinsics{});
    robot.writeFrame(cycle.blackboard(), CameraId::upper);
    cycle.run();
    const Eigen::Isometry3f truth =
        world.torsoInRobot(index) * world.torsoPose(index).inverse() * world.cameraPose(index, true);
    const CameraMatrix& matrix = cycle.blackboard().get<CameraMatrix>();
    // Standing, so no sway: the mount error, the inertial bias and a reading's noise (4 sigma) of torso and head.
    const float bound = noise.cameraMount.tilt + noise.cameraMount.roll + noise.cameraMount.pan +
                        2.f * noise.inertial.bias + 4.f * std::sqrt(2.f) * (noise.inertial.noise + noise.headJoints);
    const float error = rotationBetween(matrix.pose, truth);
    EXPECT_LT(error, bound) << "robot " << index;
    largest = std::max(largest, error);
    // The torso's tilt error turns the camera about the hip, the head joints' about the neck.
    const float hipToCamera = (truth.translation() - world.torsoInRobot(index).translation()).norm();
    const CameraMount& mount = world.dimensions().upperCamera;
    const float neckToCamera = Eigen::Vector2f(mount.xOffset, mount.zOffset).norm();
    const float shift = (2.f * noise.inertial.bias + 4.f * std::sqrt(2.f) * noise.inertial.noise) * hipToCamera +
                        4.f * std::sqrt(2.f) * noise.headJoints * neckToCamera;
    EXPECT_LT((matrix.pose.translation() - truth.translation()).norm(), shift) << "robot " << index;
    // The image carries the noise: not the noiseless rendering.
    Image clean;
    renderer.renderCamera(world.cameraPose(index, true), CameraInfo{}, world.renderState(), index, clean);
    EXPECT_NE(cycle.blackboard().get<Image>().yuyv, clean.yuyv);
  }
  EXPECT_GT(largest, 0.002f); // the camera matrix is not the true one
}

TEST(SimulatedRobot, GroundTruthIsInTheRobotsTeamFrame)
{
  const Scene scene = lab();
  World world(scene);
  Renderer renderer(scene);
  world.setBall({1.f, 0.5f});
  Blackboard one, two;
  SimulatedRobot blue(world, renderer, world.findRobot(1, 1), CameraIntrinsics{});
  SimulatedRobot red(world, renderer, world.findRobot(2, 1), CameraIntrinsics{});
  blue.writeFrame(one, CameraId::upper);
  red.writeFrame(two, CameraId::upper);
  // Blue 1 stands at global (-2.8, 0) facing +x; red 1 at global (2.8, 0) facing -x,
  // which is (-2.8, 0) facing +x in red's own frame: both defend their goal at -x.
  const Pose2f b = one.get<GroundTruthRobotPose>().pose, r = two.get<GroundTruthRobotPose>().pose;
  EXPECT_NEAR(b.translation.x(), -2.8f, 1e-5f);
  EXPECT_NEAR(r.translation.x(), -2.8f, 1e-5f);
  EXPECT_NEAR(r.translation.y(), 0.f, 1e-5f);
  EXPECT_NEAR(r.rotation, 0.f, 1e-4f);
  // The ball at global (1, 0.5) is at (-1, -0.5) for red; relative to red 1 it is 1.8 m ahead, 0.5 m right.
  EXPECT_TRUE(one.get<GroundTruthBall>().position.isApprox(Eigen::Vector2f(1.f, 0.5f), 1e-5f));
  EXPECT_TRUE(two.get<GroundTruthBall>().position.isApprox(Eigen::Vector2f(-1.f, -0.5f), 1e-5f));
  EXPECT_NEAR(two.get<GroundTruthBall>().relative.x(), 1.8f, 1e-4f);
  EXPECT_NEAR(two.get<GroundTruthBall>().relative.y(), -0.5f, 1e-4f);
  EXPECT_FALSE(two.get<InertialData>().fallen);
  EXPECT_FALSE(two.contains("RobotPose")); // never the platform's: a module provides it
  EXPECT_FALSE(two.contains("SideConfidence"));
}

namespace
{
/** One frame of red 2 (global (1.2, -0.8) facing -x) through the graph of `scenario`. */
Pose2f poseInScenario(const std::string& scenario, float* sideConfidence = nullptr)
{
  const Scene scene = lab();
  World world(scene);
  Renderer renderer(scene);
  const Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config", {"Default", "Default", scenario});
  Cycle cycle(config);
  SimulatedRobot red(world, renderer, world.findRobot(2, 2), CameraIntrinsics{});
  red.writeFrame(cycle.blackboard(), CameraId::upper);
  cycle.run();
  if(sideConfidence)
    *sideConfidence = cycle.blackboard().get<SideConfidence>().confidence;
  EXPECT_TRUE(cycle.blackboard().get<RobotPose>().isValid) << scenario;
  return cycle.blackboard().get<RobotPose>().pose;
}
} // namespace

TEST(SimulatedRobot, TheOracleScenarioKnowsThePoseInTheTeamFrame)
{
  // Red 2 at global (1.2, -0.8) facing -x is at (-1.2, 0.8) facing +x in red's frame.
  float side = 0.f;
  const Pose2f pose = poseInScenario("Oracle", &side);
  EXPECT_NEAR(pose.translation.x(), -1.2f, 1e-5f);
  EXPECT_NEAR(pose.translation.y(), 0.8f, 1e-5f);
  EXPECT_NEAR(std::abs(pose.rotation), 0.f, 1e-4f);
  EXPECT_EQ(side, 1.f);
}

TEST(SimulatedRobot, TheDefaultGraphRunsOnASimulatedFrame)
{
  // The pose is the SelfLocator's first estimate, not the truth at (-1.2, 0.8): its start on a
  // side line of the own half (the 6 x 4 m field's at y = +-2), facing into the field.
  const Pose2f pose = poseInScenario("Default");
  EXPECT_LT(pose.translation.x(), 0.f);
  EXPECT_NEAR(std::abs(pose.translation.y()), 2.f, 0.3f);
  EXPECT_LT(pose.translation.y() * std::sin(pose.rotation), 0.f);
}

TEST(SimulatedRobot, AppliesMotionAndHeadRequests)
{
  Scene scene = lab();
  scene.robots.resize(1);
  World world(scene);
  Renderer renderer(scene);
  SimulatedRobot robot(world, renderer, 0, CameraIntrinsics{});
  Blackboard blackboard;
  blackboard.provide<MotionRequest>().walkSpeed = Pose2f(0.f, 0.2f, 0.f);
  blackboard.provide<HeadMotionRequest>() = HeadMotionRequest{0.5f, 0.1f, 1.f};
  robot.applyRequests(blackboard);
  for(int i = 0; i < 200; ++i)
    world.step();
  const SimulatedNao& nao = world.robots()[0];
  EXPECT_GT(nao.pose.translation.x(), scene.robots[0].pose.translation.x() + 0.3f);
  EXPECT_FLOAT_EQ(nao.headYaw, 0.5f);
  EXPECT_FLOAT_EQ(nao.headPitch, 0.1f);
  robot.writeFrame(blackboard, CameraId::upper);
  EXPECT_GT(blackboard.get<OdometryData>().odometry.translation.x(), 0.3f);
}
} // namespace tessera
