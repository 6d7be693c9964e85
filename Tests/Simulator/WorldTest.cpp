// The ODE world: the ball rolls, slows and stops as far as its deceleration predicts;
// walking follows the requested speed and odometry agrees within its noise; posts block;
// a hard collision makes a robot fall and get up; a room's walls stop ball and robots; kicks
// push the ball; the ball's touches (contacts, kicks) name the robots; head limits; same
// scene and seed -> bit-identical state.
#include "Simulator/World.h"
#include "Simulator/Scene.h"

#include <gtest/gtest.h>

#include <cstdarg>
#include <cstring>
#include <ode/ode.h>

namespace tessera
{
namespace
{
Scene emptyLab()
{
  Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  scene.robots.clear();
  return scene;
}

Scene oneRobot(const Pose2f& pose)
{
  Scene scene = emptyLab();
  scene.robots.push_back({1, 1, pose, 0.f, 0.f});
  scene.ball = {-2.5f, -1.5f}; // out of the way
  return scene;
}

void run(World& world, double seconds)
{
  const auto steps = static_cast<int>(std::lround(seconds / World::stepSize));
  for(int i = 0; i < steps; ++i)
    world.step();
}
} // namespace

TEST(World, BallRollsSlowsAndStops)
{
  const Scene scene = emptyLab();
  World world(scene);
  const float v0 = 1.5f;
  world.setBall({-1.f, 0.f}, {v0, 0.f});
  run(world, 0.5);
  const float early = world.ball().velocity.head<2>().norm();
  EXPECT_LT(early, v0);
  EXPECT_GT(early, 0.5f * v0);
  run(world, 9.5);
  const BallState b = world.ball();
  EXPECT_LT(b.velocity.norm(), 0.01f);
  EXPECT_NEAR(b.position.z(), scene.field.ballRadius, 0.005f);
  // Constant deceleration a: it stops after v0^2 / (2 a) = 2.25 / 1.4 = 1.61 m.
  const float expected = v0 * v0 / (2.f * scene.ballDeceleration);
  EXPECT_NEAR(b.position.x() + 1.f, expected, 0.25f * expected);
  EXPECT_NEAR(b.position.y(), 0.f, 0.02f);
}

TEST(World, ABallRolledAtAnAngleKeepsItsDirection)
{
  // Rolling friction slows the ball along its path: rolled at 30 degrees it stops on that
  // line, as far as it does along an axis (ODE's friction acts per contact axis unless the
  // first is laid along the motion; then each component would stop on its own and the path
  // bend towards x).
  const Scene scene = emptyLab();
  const float v0 = 1.5f, angle = 30.f * pi / 180.f;
  const Eigen::Vector2f direction(std::cos(angle), std::sin(angle)), start(-1.5f, -0.8f);
  World world(scene);
  world.setBall(start, v0 * direction);
  run(world, 10.0);
  const Eigen::Vector2f travelled = world.ball().position.head<2>() - start;
  const float along = travelled.dot(direction), across = travelled.x() * direction.y() - travelled.y() * direction.x();
  const float expected = v0 * v0 / (2.f * scene.ballDeceleration); // 1.61 m, as along x
  EXPECT_NEAR(along, expected, 0.25f * expected);
  EXPECT_NEAR(across, 0.f, 0.01f * along) << "the path bent by " << across << " m";
}

namespace
{
int odeMessages = 0;
void countOdeMessage(int, const char*, va_list)
{
  ++odeMessages;
}
} // namespace

TEST(World, BallComingToRestKeepsOdesSolverQuiet)
{
  // Rolled in 40 directions and left to stop: without stopping it exactly, two of these
  // rolls decay into subnormal velocities where ODE's LCP solver fails ("s <= 0") for
  // hundreds of steps. ODE's message handler is process-wide: replaced for this test only.
  dMessageFunction* previous = dGetMessageHandler();
  dSetMessageHandler(&countOdeMessage);
  odeMessages = 0;
  const Scene scene = emptyLab();
  for(int k = 0; k < 40; ++k)
  {
    World world(scene);
    const float direction = 0.37f * k, speed = 0.2f + 0.05f * k;
    world.setBall({-1.f, 0.f}, speed * Eigen::Vector2f(std::cos(direction), std::sin(direction)));
    run(world, 15.0);
    EXPECT_EQ(world.ball().velocity.head<2>().norm(), 0.f) << "roll " << k;
  }
  dSetMessageHandler(previous);
  EXPECT_EQ(odeMessages, 0);
}

TEST(World, WalksRequestedSpeedAndOdometryAgrees)
{
  World world(oneRobot(Pose2f(0.f, -2.f, 0.f)));
  SimulatedNao& robot = world.robots()[0];
  robot.command.walkSpeed = Pose2f(0.f, 0.2f, 0.f);
  run(world, 5.0);
  // 0.2 m/s for 5 s less the start-up at 0.5 m/s^2: 1 - 0.2^2 / (2 * 0.5) = 0.96 m.
  const float ideal = 0.96f;
  const float walked = robot.pose.translation.x() + 2.f;
  EXPECT_NEAR(walked, ideal, 0.12f);                         // truth: speed error with std dev 5 %
  EXPECT_NEAR(robot.odometry.translation.x(), ideal, 0.02f); // odometry: white noise, 2 % per step
  EXPECT_NEAR(robot.odometry.translation.x(), walked, 0.12f);
  EXPECT_NEAR(robot.pose.translation.y(), 0.f, 1e-4f);
}

TEST(World, TurnsAndWalksWithinLimits)
{
  World world(oneRobot(Pose2f(0.f, 0.f, 0.f)));
  SimulatedNao& robot = world.robots()[0];
  robot.command.walkSpeed = Pose2f(5.f, 3.f, 0.f); // far beyond the limits
  run(world, 2.0);
  EXPECT_FLOAT_EQ(robot.walkedSpeed.rotation, world.scene().walk.maxTurn);
  EXPECT_FLOAT_EQ(robot.walkedSpeed.translation.x(), world.scene().walk.maxForward);
}

TEST(World, CannotWalkThroughAPost)
{
  Scene scene = oneRobot(Pose2f(0.f, 2.4f, 0.75f)); // in line with the left post of the +x goal
  scene.fall.fallProbability = 0.f;
  World world(scene);
  SimulatedNao& robot = world.robots()[0];
  robot.command.walkSpeed = Pose2f(0.f, 0.25f, 0.f);
  const float limit = goalPostX(scene.field) - scene.field.goalPostRadius - World::footprintRadius;
  for(int i = 0; i < 600; ++i)
  {
    world.step();
    ASSERT_LE(robot.pose.translation.x(), limit + 1e-4f) << "step " << i;
  }
  EXPECT_NEAR(robot.pose.translation.x(), limit, 1e-3f);
  EXPECT_EQ(robot.falls, 0);
}

TEST(World, HardCollisionMakesItFallAndGetUp)
{
  Scene scene = oneRobot(Pose2f(0.f, 2.4f, 0.75f));
  scene.fall.fallProbability = 1.f;
  World world(scene);
  SimulatedNao& robot = world.robots()[0];
  robot.command.walkSpeed = Pose2f(0.f, 0.25f, 0.f);
  run(world, 3.0); // reaches full speed, hits the post
  EXPECT_EQ(robot.falls, 1);
  EXPECT_NE(robot.posture, NaoPosture::upright);
  // Ran into something ahead: falls backwards, torso facing up, hip near the ground.
  robot.command.walkSpeed = Pose2f();
  run(world, 0.5);
  EXPECT_LT(robot.fallPitch, -1.5f);
  EXPECT_LT(world.torsoPose(0).translation().z(), 0.1f);
  const float heading = robot.pose.rotation;
  run(world, scene.fall.lyingTime + scene.fall.standUpTime);
  EXPECT_EQ(robot.posture, NaoPosture::upright);
  EXPECT_NEAR(world.torsoPose(0).translation().z(), scene.walk.standHipHeight, 1e-5f);
  EXPECT_NE(robot.pose.rotation, heading); // standing up disturbed the heading
}

TEST(World, RobotsDoNotOverlap)
{
  Scene scene = emptyLab();
  scene.fall.fallProbability = 0.f;
  scene.robots.push_back({1, 1, Pose2f(0.f, -1.f, 0.f), 0.f, 0.f});
  scene.robots.push_back({2, 1, Pose2f(pi, 1.f, 0.f), 0.f, 0.f});
  scene.ball = {0.f, 1.5f};
  World world(scene);
  for(SimulatedNao& r : world.robots())
    r.command.walkSpeed = Pose2f(0.f, 0.25f, 0.f);
  for(int i = 0; i < 800; ++i)
  {
    world.step();
    const float d = (world.robots()[0].pose.translation - world.robots()[1].pose.translation).norm();
    ASSERT_GE(d, 2.f * World::footprintRadius - 1e-4f) << "step " << i;
  }
}

TEST(World, BallRolledAtARoomWallBouncesBackFromIt)
{
  Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/LabRoom2012.json");
  scene.robots.clear();
  World world(scene);
  const float wall = 4.7f, r = scene.field.ballRadius; // the +x wall's inner face: half the room's 9.4 m
  world.setBall({3.5f, 0.3f}, {2.f, 0.f});
  float nearest = 0.f, fastestBack = 0.f;
  for(int i = 0; i < 1000; ++i)
  {
    world.step();
    const BallState b = world.ball();
    nearest = std::max(nearest, b.position.x());
    fastestBack = std::min(fastestBack, b.velocity.x());
    // Contacts are found once the ball overlaps the wall: at most one step's travel deep.
    ASSERT_LT(b.position.x(), wall - r + 0.016f) << "step " << i;
  }
  // It reached the wall (v^2 = 2^2 - 2 * 0.7 * 1.2: about 1.5 m/s on impact), came back and lies clear of it.
  EXPECT_GT(nearest, wall - r);
  EXPECT_LT(fastestBack, -0.3f);
  EXPECT_EQ(world.ball().velocity.head<2>().norm(), 0.f);
  EXPECT_LT(world.ball().position.x(), wall - r);
}

TEST(World, BallRolledAtAnOffCentreRoomWallStopsWhereThatWallStands)
{
  // WorkshopRoom2012: a room of 10.4 x 7.9 m centred on (0.5, -0.25), so its +x wall's inner face
  // stands at 0.5 + 5.2 = 5.7 m and its -y wall's at -0.25 - 3.95 = -4.2 m (centred: 5.2 and -3.95).
  Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/WorkshopRoom2012.json");
  scene.robots.clear();
  const float r = scene.field.ballRadius;
  struct Roll
  {
    Eigen::Vector2f from, velocity, outwards;
    float wall; // the inner face's coordinate along `outwards`
  };
  for(const Roll& roll :
      {Roll{{3.5f, 0.3f}, {2.5f, 0.f}, {1.f, 0.f}, 5.7f}, Roll{{1.f, -2.f}, {0.f, -2.5f}, {0.f, -1.f}, 4.2f}})
  {
    SCOPED_TRACE(roll.outwards.transpose());
    World world(scene);
    // About 2.2 m to the wall at 0.7 m/s^2: v^2 = 2.5^2 - 2 * 0.7 * 2.2, some 1.8 m/s on impact.
    world.setBall(roll.from, roll.velocity);
    float nearest = -1e9f, fastestBack = 0.f;
    for(int i = 0; i < 1200; ++i)
    {
      world.step();
      const BallState b = world.ball();
      nearest = std::max(nearest, b.position.head<2>().dot(roll.outwards));
      fastestBack = std::min(fastestBack, b.velocity.head<2>().dot(roll.outwards));
      // Contacts are found once the ball overlaps the wall: at most one step's travel deep.
      ASSERT_LT(b.position.head<2>().dot(roll.outwards), roll.wall - r + 0.02f) << "step " << i;
    }
    // It rolled on past where a centred room's wall would stand, reached the true one and came back.
    EXPECT_GT(nearest, roll.wall - r);
    EXPECT_LT(fastestBack, -0.3f);
    EXPECT_LT(world.ball().position.head<2>().dot(roll.outwards), roll.wall - r);
  }
}

TEST(World, CannotWalkThroughARoomWall)
{
  Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/LabRoom2012.json");
  scene.robots = {{1, 1, Pose2f(0.5f * pi, 3.f, 2.5f), 0.f, 0.f}}; // facing the +y wall, 1.2 m away
  scene.fall.fallProbability = 0.f;
  World world(scene);
  SimulatedNao& robot = world.robots()[0];
  robot.command.walkSpeed = Pose2f(0.f, 0.25f, 0.f);
  const float limit = 3.7f - World::footprintRadius; // half the room's 7.4 m
  for(int i = 0; i < 800; ++i)
  {
    world.step();
    ASSERT_LE(robot.pose.translation.y(), limit + 1e-4f) << "step " << i;
  }
  EXPECT_NEAR(robot.pose.translation.y(), limit, 1e-3f);
}

TEST(World, KickPushesTheBallForwardAndTouchesItOnce)
{
  Scene scene = oneRobot(Pose2f(0.f, 0.f, 0.f));
  scene.ball = {0.18f, 0.f};
  World world(scene);
  world.setBall({0.18f, 0.f});
  world.robots()[0].command.kick = true;
  // The legs' front faces are 0.10 m ahead of the hip, the ball's back 0.18 - 0.0325 m: no
  // contact, but the foot reaches 0.28 m; it hits the ball half-way through the 0.8 s kick.
  std::vector<double> touched;
  for(int i = 0; i < 60; ++i)
  {
    world.step();
    if(!world.ballTouches().empty())
    {
      touched.push_back(world.time());
      EXPECT_EQ(world.ballTouches(), std::vector<int>{0});
      EXPECT_EQ(world.ballToucher(), 0);
    }
    else
      EXPECT_EQ(world.ballToucher(), -1);
  }
  ASSERT_EQ(touched.size(), 1u);
  EXPECT_NEAR(touched[0], 0.4, World::stepSize + 1e-6);
  const BallState b = world.ball();
  EXPECT_GT(b.velocity.x(), 1.5f);
  EXPECT_LT(std::abs(b.velocity.y()), 0.3f * b.velocity.x());
}

TEST(World, BallRolledIntoAStandingRobotTouchesItNotTheOneItPasses)
{
  // Robot 0 at the origin facing +x; robot 1 at (0.3, 0.15): the ball rolls along y = 0
  // past it. Robot 1's legs reach from y = 0.15 - 0.0925 (hip offset 0.05 + half a leg's
  // 0.085 m) = 0.0575 m, the ball (radius 0.0325 m) to 0.0325 m: 25 mm apart.
  Scene scene = oneRobot(Pose2f(0.f, 0.f, 0.f));
  scene.robots.push_back({2, 2, Pose2f(0.f, 0.3f, 0.15f), 0.f, 0.f});
  World world(scene);
  world.setBall({0.6f, 0.f}, {-1.f, 0.f});
  // Robot 0's legs' front faces at x = 0.10 m: contact once the centre is at 0.1325 m, after
  // 0.4675 m at 1 m/s slowing by 0.7 m/s^2: t = (1 - sqrt(1 - 2 * 0.7 * 0.4675)) / 0.7 = 0.589 s.
  double first = -1.0;
  for(int i = 0; i < 150; ++i)
  {
    world.step();
    for(const int r : world.ballTouches())
    {
      EXPECT_EQ(r, 0) << "at " << world.time() << " s";
      EXPECT_EQ(world.ballToucher(), 0);
      if(first < 0.0)
        first = world.time();
    }
  }
  EXPECT_NEAR(first, 0.589, 0.03);
  EXPECT_GT(world.ball().position.x(), 0.1325f); // it bounced off the legs
}

TEST(World, BallRollingPastARobotAt15CentimetresTouchesNothing)
{
  Scene scene = oneRobot(Pose2f(0.f, 0.f, 0.f));
  World world(scene);
  // Along y = -0.15 m: the ball's edge passes 0.1175 m from the robot's centre line, its legs
  // reach 0.0925 m. 1.5 m/s at 0.7 m/s^2 rolls 1.6 m: from x = 0.6 m to about -1.0 m.
  world.setBall({0.6f, -0.15f}, {-1.5f, 0.f});
  for(int i = 0; i < 200; ++i)
  {
    world.step();
    EXPECT_TRUE(world.ballTouches().empty()) << "at " << world.time() << " s";
    EXPECT_EQ(world.ballToucher(), -1);
  }
  EXPECT_LT(world.ball().position.x(), -0.5f);
  EXPECT_NEAR(world.ball().position.y(), -0.15f, 1e-3f);
}

TEST(World, WalkingRobotPushesTheBall)
{
  Scene scene = oneRobot(Pose2f(0.f, 0.f, 0.f));
  World world(scene);
  world.setBall({0.3f, 0.02f});
  world.robots()[0].command.walkSpeed = Pose2f(0.f, 0.25f, 0.f);
  run(world, 2.0);
  EXPECT_GT(world.ball().position.x(), 0.45f);
}

TEST(World, HeadFollowsTargetsWithinNaoLimitsAndSpeed)
{
  World world(oneRobot(Pose2f()));
  SimulatedNao& robot = world.robots()[0];
  robot.command.headYaw = 3.f;
  robot.command.headPitch = 1.f;
  robot.command.headSpeed = 2.f;
  world.step();
  EXPECT_NEAR(robot.headYaw, 2.f * World::stepSize, 1e-6f);
  run(world, 2.0);
  EXPECT_FLOAT_EQ(robot.headYaw, NaoHeadLimits::maxYaw);
  EXPECT_FLOAT_EQ(robot.headPitch, NaoHeadLimits::maxPitch);
}

TEST(World, SameSeedGivesBitIdenticalState)
{
  for(const char* name : {"Lab2012", "LabRoom2012"})
  {
    auto simulate = [name](std::uint32_t seed)
    {
      Scene scene = loadScene(std::filesystem::path(TESSERA_SOURCE_DIR) / "Scenes" / (std::string(name) + ".json"));
      scene.seed = seed;
      auto world = std::make_unique<World>(scene);
      world->setBall({0.f, 0.f}, {0.8f, 0.3f});
      for(int i = 0; i < 500; ++i)
      {
        for(std::size_t r = 0; r < world->robots().size(); ++r)
          world->robots()[r].command.walkSpeed = Pose2f(0.3f * std::sin(0.01f * i + r), 0.25f, 0.05f);
        world->step();
      }
      return world;
    };
    const auto a = simulate(7), b = simulate(7), c = simulate(8);
    for(std::size_t r = 0; r < a->robots().size(); ++r)
    {
      EXPECT_EQ(std::memcmp(&a->robots()[r].pose, &b->robots()[r].pose, sizeof(Pose2f)), 0) << name;
      EXPECT_EQ(std::memcmp(&a->robots()[r].odometry, &b->robots()[r].odometry, sizeof(Pose2f)), 0) << name;
    }
    const BallState ba = a->ball(), bb = b->ball();
    EXPECT_EQ(std::memcmp(ba.position.data(), bb.position.data(), sizeof(float) * 3), 0) << name;
    EXPECT_NE(a->robots()[0].odometry.translation.x(), c->robots()[0].odometry.translation.x()) << name;
  }
}
} // namespace tessera
