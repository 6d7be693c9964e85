// The simulated NAO's imperfections (NoiseModel.h): the torso sways with the configured
// amplitudes and step rhythm while walking and not at all while standing; the inertial
// unit's readings trail the torso by the lag and err by a bias within its bound plus noise
// of the configured deviation; head joint readings too; each robot's camera mount error is
// within its bounds, its own, and the same for the same seed; image noise has the
// configured deviation, uncorrelated between neighbours. Switched off, all of it is gone.
#include "Libs/Math/Angle.h"
#include "Representations/Infrastructure/Image.h"
#include "Simulator/ImageNoise.h"
#include "Simulator/Scene.h"
#include "Simulator/World.h"
#include "Tools/Geometry/CameraChain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tessera
{
namespace
{
Scene lab(std::uint32_t seed = 1)
{
  Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  scene.seed = seed;
  scene.ball = {-2.5f, -1.5f}; // out of the way
  return scene;
}

Scene oneRobot()
{
  Scene scene = lab();
  scene.robots = {{1, 1, Pose2f(0.f, -2.f, 0.f), 0.f, 0.f}};
  return scene;
}

struct Statistics
{
  double sum = 0.0, squares = 0.0;
  int n = 0;
  void add(double x) { sum += x, squares += x * x, ++n; }
  double mean() const { return sum / n; }
  double deviation() const { return std::sqrt(squares / n - mean() * mean()); }
};

/** Roll and pitch against gravity of the torso rotation r in the robot frame (inverse of Ry(pitch)
 * * Rx(roll)). */
Eigen::Vector2f tilt(const Eigen::Matrix3f& r)
{
  return {std::atan2(-r(1, 2), std::hypot(r(0, 2), r(2, 2))), std::atan2(r(0, 2), r(2, 2))};
}

/** Sign changes of a sampled signal. */
int signChanges(const std::vector<float>& x)
{
  int changes = 0;
  for(std::size_t i = 1; i < x.size(); ++i)
    changes += (x[i - 1] < 0.f) != (x[i] < 0.f);
  return changes;
}
} // namespace

TEST(Noise, SwayHasItsAmplitudeAndRhythmWhileWalkingAndNoneStanding)
{
  Scene scene = oneRobot();
  scene.noise.sway = {0.25f, 0.04f, 0.02f, 0.f}; // no variation between steps: exact amplitudes
  World world(scene);
  SimulatedNao& robot = world.robots()[0];
  for(int i = 0; i < 200; ++i) // standing: not a flicker
  {
    world.step();
    ASSERT_EQ(robot.swayRoll, 0.f);
    ASSERT_EQ(robot.swayPitch, 0.f);
  }
  robot.command.walkSpeed = Pose2f(0.f, 0.2f, 0.f);
  for(int i = 0; i < 100; ++i) // the walk starts, the sway fades in within a step
    world.step();
  std::vector<float> roll, pitch;
  for(int i = 0; i < 400; ++i) // 4 s: 16 steps
  {
    world.step();
    roll.push_back(robot.swayRoll);
    pitch.push_back(robot.swayPitch);
    // The torso really is rotated that way.
    const Eigen::Vector2f t = tilt(world.torsoInRobot(0).rotation());
    ASSERT_NEAR(t.x(), robot.swayRoll, 1e-5f);
    ASSERT_NEAR(t.y(), robot.swayPitch, 1e-5f);
  }
  auto peak = [](const std::vector<float>& x)
  {
    float most = 0.f;
    for(const float v : x)
      most = std::max(most, std::abs(v));
    return most;
  };
  // Sampled every 0.04 steps, a peak is missed by at most 1 - cos(pi * 0.02) (roll), 1 - cos(2 pi * 0.02) (pitch).
  EXPECT_NEAR(peak(roll), 0.04f, 0.04f * 0.01f);
  EXPECT_NEAR(peak(pitch), 0.02f, 0.02f * 0.01f);
  // Roll swings over each support foot: one sign change a step, 4 steps/s; pitch dips once a step: two.
  EXPECT_NEAR(signChanges(roll), 16, 1);
  EXPECT_NEAR(signChanges(pitch), 32, 1);

  robot.command.walkSpeed = Pose2f();
  for(int i = 0; i < 200; ++i) // it decelerates (0.5 m/s^2: 0.4 s), then the sway fades out within a step
    world.step();
  EXPECT_EQ(robot.walkedSpeed.translation.norm(), 0.f);
  EXPECT_EQ(robot.swayRoll, 0.f);
  EXPECT_EQ(robot.swayPitch, 0.f);
  EXPECT_TRUE(world.torsoInRobot(0).linear().isIdentity(0.f));
}

TEST(Noise, SwayFollowsTheStepDurationAndVariesWithinItsBounds)
{
  Scene scene = oneRobot();
  scene.noise.sway = {0.5f, 0.04f, 0.02f, 0.25f};
  World world(scene);
  SimulatedNao& robot = world.robots()[0];
  robot.command.walkSpeed = Pose2f(0.3f, 0.1f, 0.f);
  for(int i = 0; i < 100; ++i)
    world.step();
  std::vector<float> roll;
  float most = 0.f, least = 1.f;
  for(int step = 0; step < 16; ++step) // 8 s of 0.5 s steps
  {
    float peak = 0.f;
    for(int i = 0; i < 50; ++i)
    {
      world.step();
      roll.push_back(robot.swayRoll);
      peak = std::max(peak, std::abs(robot.swayRoll));
      ASSERT_LE(std::abs(robot.swayPitch), 0.02f * 1.25f + 1e-6f);
    }
    most = std::max(most, peak), least = std::min(least, peak);
  }
  EXPECT_NEAR(signChanges(roll), 16, 1); // one a step at 2 steps/s
  EXPECT_LE(most, 0.04f * 1.25f + 1e-6f);
  EXPECT_GE(least, 0.04f * 0.75f * 0.99f);
  EXPECT_GT(most - least, 0.04f * 0.1f); // the steps do differ
}

TEST(Noise, InertialReadingsTrailTheTorsoByTheLagAndErrWithinTheirBounds)
{
  Scene scene = lab();
  scene.robots.resize(2);
  scene.noise.inertial = {0.01f, 0.003f, 0.03f};
  scene.noise.headJoints = 0.002f;
  World world(scene);
  for(SimulatedNao& robot : world.robots()) // in circles of 0.4 m, clear of each other and the goals
    robot.command.walkSpeed = Pose2f(0.5f, 0.2f, 0.f);
  const int lag = 3; // steps of 10 ms
  std::vector<std::vector<Eigen::Vector2f>> truth(2);
  Statistics error[2][2], unaligned[2], yaw[2], pitch[2];
  for(int i = 0; i < 3000; ++i)
  {
    world.step();
    for(int r = 0; r < 2; ++r)
    {
      const SimulatedNao& robot = world.robots()[static_cast<std::size_t>(r)];
      truth[r].push_back(tilt(world.torsoInRobot(r).rotation()));
      yaw[r].add(robot.headYawNoise);
      pitch[r].add(robot.headPitchNoise);
      if(i < 100 + lag) // walking has started, the lag's history is full
        continue;
      const Eigen::Vector2f lagged = truth[r][truth[r].size() - 1 - lag];
      error[r][0].add(robot.inertialRoll - lagged.x());
      error[r][1].add(robot.inertialPitch - lagged.y());
      unaligned[r].add(robot.inertialRoll - truth[r].back().x());
    }
  }
  for(int r = 0; r < 2; ++r)
  {
    for(int axis = 0; axis < 2; ++axis)
    {
      // A constant bias within +-0.01 (the mean of 2900 readings is off by a few times 0.003 / sqrt(2900)
      // at most) and white noise of deviation 0.003 on top.
      EXPECT_LE(std::abs(error[r][axis].mean()), 0.01 + 0.0003) << "robot " << r << " axis " << axis;
      EXPECT_NEAR(error[r][axis].deviation(), 0.003, 0.003 * 0.05) << "robot " << r << " axis " << axis;
    }
    // Against the torso of the same moment, the sway's motion during the lag adds to the error.
    EXPECT_GT(unaligned[r].deviation(), 1.5 * error[r][0].deviation());
    EXPECT_NEAR(yaw[r].mean(), 0.0, 0.0002);
    EXPECT_NEAR(yaw[r].deviation(), 0.002, 0.002 * 0.05);
    EXPECT_NEAR(pitch[r].deviation(), 0.002, 0.002 * 0.05);
  }
  // Each robot has a bias of its own.
  EXPECT_GT(std::abs(error[0][0].mean() - error[1][0].mean()) + std::abs(error[0][1].mean() - error[1][1].mean()),
            1e-3);
}

TEST(Noise, CameraMountErrorsAreEachRobotsOwnAndRepeatForASeed)
{
  const Scene scene = lab(1);
  const CameraMountError& most = scene.noise.cameraMount;
  World one(scene), again(scene), other(lab(2));
  Scene fewer = scene;
  fewer.robots.erase(fewer.robots.begin()); // the others keep theirs whoever plays
  World subset(fewer);
  std::vector<float> tilts;
  for(std::size_t i = 0; i < one.robots().size(); ++i)
  {
    const SimulatedNao& robot = one.robots()[i];
    for(const bool upper : {true, false})
    {
      const CameraCorrection& c = robot.mount.camera(upper);
      EXPECT_LE(std::abs(c.tilt), most.tilt);
      EXPECT_LE(std::abs(c.roll), most.roll);
      EXPECT_LE(std::abs(c.pan), most.pan);
      EXPECT_NE(c.tilt, 0.f);
      tilts.push_back(c.tilt);
      const CameraCorrection& same = again.robots()[i].mount.camera(upper);
      EXPECT_EQ(c.tilt, same.tilt);
      EXPECT_EQ(c.roll, same.roll);
      EXPECT_EQ(c.pan, same.pan);
      EXPECT_NE(c.tilt, other.robots()[i].mount.camera(upper).tilt);
      if(i > 0)
      {
        EXPECT_EQ(c.pan, subset.robots()[i - 1].mount.camera(upper).pan);
      }
    }
    // The camera really sits that way: the chain with the mount error as its calibration.
    const Eigen::Isometry3f expected =
        cameraPoseInRobot(one.torsoPose(static_cast<int>(i)), robot.headYaw, robot.headPitch, one.dimensions(),
                          robot.mount, CameraId::upper);
    EXPECT_TRUE(one.cameraPose(static_cast<int>(i), true).isApprox(expected, 1e-6f));
  }
  std::sort(tilts.begin(), tilts.end());
  EXPECT_EQ(std::adjacent_find(tilts.begin(), tilts.end()), tilts.end()); // no two cameras alike
}

TEST(Noise, SwitchedOffTheRobotIsTheNominalOne)
{
  Scene scene = lab();
  scene.noise.enabled = false;
  World world(scene);
  world.robots()[0].command.walkSpeed = Pose2f(0.5f, 0.2f, 0.05f);
  world.robots()[0].command.headYaw = 0.3f;
  for(int i = 0; i < 300; ++i)
    world.step();
  for(std::size_t i = 0; i < world.robots().size(); ++i)
  {
    const SimulatedNao& robot = world.robots()[i];
    EXPECT_EQ(robot.swayRoll, 0.f);
    EXPECT_EQ(robot.swayPitch, 0.f);
    EXPECT_EQ(robot.headYawNoise, 0.f);
    EXPECT_EQ(robot.headPitchNoise, 0.f);
    EXPECT_NEAR(robot.inertialRoll, 0.f, 1e-6f);
    EXPECT_NEAR(robot.inertialPitch, 0.f, 1e-6f);
    EXPECT_EQ(robot.mount.upperCamera.tilt, 0.f);
    EXPECT_EQ(robot.mount.lowerCamera.pan, 0.f);
    const Eigen::Isometry3f nominal =
        cameraPoseInRobot(robot.torso(scene.walk.standHipHeight), robot.headYaw, robot.headPitch, world.dimensions(),
                          CameraCalibration{}, CameraId::upper);
    EXPECT_TRUE(world.cameraPose(static_cast<int>(i), true).matrix() == nominal.matrix());
  }
  EXPECT_GT(world.robots()[0].walkedSpeed.translation.norm(), 0.1f);
}

TEST(Noise, ImageNoiseHasItsDeviationAndNoPattern)
{
  Image flat;
  flat.resize(640, 480);
  for(std::size_t i = 0; i < flat.yuyv.size(); i += 4)
    flat.yuyv[i] = 120, flat.yuyv[i + 1] = 100, flat.yuyv[i + 2] = 130, flat.yuyv[i + 3] = 150;
  const ImageNoiseLevels levels{3.f, 2.f};
  ImageNoise noise(levels, std::mt19937(5));
  Image image = flat;
  noise.apply(image);
  Statistics y, u, v, neighbours, rows;
  for(int row = 0; row < image.height; ++row)
    for(int x = 0; x < image.width; ++x)
    {
      const double dy = image.y(x, row) - flat.y(x, row);
      y.add(dy);
      if(x % 2 == 0)
      {
        u.add(image.u(x, row) - flat.u(x, row));
        v.add(image.v(x, row) - flat.v(x, row));
      }
      if(x > 0)
        neighbours.add(dy * (image.y(x - 1, row) - flat.y(x - 1, row)));
      if(row > 0)
        rows.add(dy * (image.y(x, row - 1) - flat.y(x, row - 1)));
    }
  // Rounded to whole levels, the deviation is sqrt(sigma^2 + 1/12).
  EXPECT_NEAR(y.deviation(), std::sqrt(9.0 + 1.0 / 12.0), 0.05);
  EXPECT_NEAR(u.deviation(), std::sqrt(4.0 + 1.0 / 12.0), 0.05);
  EXPECT_NEAR(v.deviation(), std::sqrt(4.0 + 1.0 / 12.0), 0.05);
  EXPECT_NEAR(y.mean(), 0.0, 0.03);
  EXPECT_NEAR(u.mean(), 0.0, 0.03);
  // Correlation of neighbouring samples, across and down.
  EXPECT_LT(std::abs(neighbours.mean()) / 9.0, 0.02);
  EXPECT_LT(std::abs(rows.mean()) / 9.0, 0.02);

  // The next frame's noise is another; the same generator gives the same frames; no levels, no change.
  Image second = flat;
  noise.apply(second);
  EXPECT_NE(second.yuyv, image.yuyv);
  ImageNoise same(levels, std::mt19937(5));
  Image repeated = flat;
  same.apply(repeated);
  EXPECT_EQ(repeated.yuyv, image.yuyv);
  ImageNoise none(ImageNoiseLevels{0.f, 0.f}, std::mt19937(5));
  Image untouched = flat;
  none.apply(untouched);
  EXPECT_EQ(untouched.yuyv, flat.yuyv);
}
} // namespace tessera
