// The referee's ambiguity events on hand-checkable cases: one robot standing still in PLAYING
// and a rate so high that the event comes in the first step (6000 a minute: probability 1 in a
// 10 ms step), none after it (minInterval). A mirror kidnap puts it exactly at the mirror pose,
// a turned get-up turns it by exactly the configured angle, a restart puts it on the field;
// odometry knows of none of them. Off, no event comes whatever the rates.
#include "Simulator/Referee.h"

#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

namespace tessera
{
namespace
{
const Pose2f start(0.7f, -0.4f, 1.2f); // global frame, team 1's half

/** Lab2012 with one standing robot at `start`, no collisions' falls, and `ambiguity`. */
Scene scene(const AmbiguityRules& ambiguity)
{
  Scene s = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  s.robots = {{1, 1, start}};
  s.match = MatchRules{};
  s.match.startPositions = StartPositions::scene;
  s.match.ambiguity = ambiguity;
  s.fall.fallProbability = 0.f;
  s.fall.headingNoise = 0.f;
  return s;
}

AmbiguityRules only(float AmbiguityRules::*rate)
{
  AmbiguityRules a;
  a.enabled = true;
  a.kidnapRate = a.restartRate = a.turnedGetUpRate = 0.f;
  a.*rate = 6000.f;
  a.minInterval = 1000.f;
  return a;
}

void step(World& world, Referee& referee)
{
  referee.prepareStep();
  world.step();
  referee.update();
}

/** Steps until PLAYING begins; returns the number of events then. */
std::size_t startPlaying(World& world, Referee& referee)
{
  while(referee.phase() != GamePhase::playing)
    step(world, referee);
  return referee.events().size();
}
} // namespace

TEST(AmbiguityEvents, AMirrorKidnapPutsTheRobotAtTheMirrorPoseAndLeavesOdometryAlone)
{
  World world(scene(only(&AmbiguityRules::kidnapRate)));
  Referee referee(world, 1);
  const std::size_t before = startPlaying(world, referee);
  ASSERT_EQ(referee.events().size(), before);
  const Pose2f pose = world.robots()[0].pose, odometry = world.robots()[0].odometry;
  EXPECT_NEAR(pose.translation.x(), start.translation.x(), 1e-6); // it stood still
  step(world, referee);
  ASSERT_EQ(referee.events().size(), before + 1);
  const RefereeEvent& e = referee.events().back();
  EXPECT_EQ(e.type, RefereeEventType::mirrorKidnap);
  EXPECT_EQ(e.robot, 0);
  EXPECT_DOUBLE_EQ(e.time, world.time());
  const SimulatedNao& robot = world.robots()[0];
  // (x, y, theta) -> (-x, -y, theta + pi): (-0.4, 1.2, 0.7 - pi).
  EXPECT_FLOAT_EQ(robot.pose.translation.x(), -pose.translation.x());
  EXPECT_FLOAT_EQ(robot.pose.translation.y(), -pose.translation.y());
  EXPECT_NEAR(robot.pose.translation.x(), 0.4f, 1e-6);
  EXPECT_NEAR(robot.pose.translation.y(), -1.2f, 1e-6);
  EXPECT_NEAR(robot.pose.rotation, 0.7f - pi, 1e-6);
  EXPECT_EQ(robot.odometry.translation, odometry.translation);
  EXPECT_EQ(robot.odometry.rotation, odometry.rotation);
  EXPECT_EQ(robot.posture, NaoPosture::upright);
  // No second one within minInterval.
  for(int i = 0; i < 500; ++i)
    step(world, referee);
  EXPECT_EQ(referee.events().size(), before + 1);
}

TEST(AmbiguityEvents, ATurnedGetUpTurnsTheTruePoseOnlyWhenTheRobotIsUp)
{
  AmbiguityRules a = only(&AmbiguityRules::turnedGetUpRate);
  a.minTurn = a.maxTurn = 0.5f * pi;
  const Scene s = scene(a);
  World world(s);
  Referee referee(world, 1);
  const std::size_t before = startPlaying(world, referee);
  const Pose2f pose = world.robots()[0].pose, odometry = world.robots()[0].odometry;
  step(world, referee);
  ASSERT_EQ(referee.events().size(), before + 1);
  const RefereeEvent fall = referee.events().back();
  EXPECT_EQ(fall.type, RefereeEventType::fall);
  EXPECT_EQ(fall.what, RefereeDetail::pushed);
  while(referee.events().size() < before + 2 && world.time() < fall.time + 20.0)
    step(world, referee);
  ASSERT_EQ(referee.events().size(), before + 2);
  const RefereeEvent& turned = referee.events().back();
  EXPECT_EQ(turned.type, RefereeEventType::turnedGetUp);
  EXPECT_DOUBLE_EQ(turned.time, referee.events()[before].end); // as the fall ends
  EXPECT_NEAR(turned.time - fall.time, s.fall.lyingTime + s.fall.standUpTime, 2 * World::stepSize + 1e-6);
  const SimulatedNao& robot = world.robots()[0];
  EXPECT_EQ(robot.posture, NaoPosture::upright);
  const float turn = normalizeAngle(robot.pose.rotation - pose.rotation);
  EXPECT_NEAR(std::abs(turn), 0.5f * pi, 1e-5);
  EXPECT_EQ(turned.what, RefereeDetail::turned);
  EXPECT_EQ(turned.turnDegrees, turn > 0.f ? 90 : -90);
  EXPECT_EQ(detailText(turned), turn > 0.f ? "turned by 90 degrees" : "turned by -90 degrees");
  // In JSON as the report shows it, and read back.
  const nlohmann::json j = turned;
  EXPECT_EQ(j.at("what"), detailText(turned));
  const RefereeEvent back = j.get<RefereeEvent>();
  EXPECT_EQ(back.what, RefereeDetail::turned);
  EXPECT_EQ(back.turnDegrees, turned.turnDegrees);
  EXPECT_EQ(nlohmann::json(back), j);
  EXPECT_NEAR((robot.pose.translation - pose.translation).norm(), 0.f, 1e-6);
  // The odometry saw nothing: neither the fall nor the turn.
  EXPECT_EQ(robot.odometry.translation, odometry.translation);
  EXPECT_EQ(robot.odometry.rotation, odometry.rotation);
}

TEST(AmbiguityEvents, ARestartPutsTheRobotOnTheFieldAndTheSameSeedDoesItAgain)
{
  const Scene s = scene(only(&AmbiguityRules::restartRate));
  World world(s);
  Referee referee(world, 1);
  const std::size_t before = startPlaying(world, referee);
  const Pose2f odometry = world.robots()[0].odometry;
  step(world, referee);
  ASSERT_EQ(referee.events().size(), before + 1);
  EXPECT_EQ(referee.events().back().type, RefereeEventType::restart);
  const SimulatedNao& robot = world.robots()[0];
  EXPECT_LE(std::abs(robot.pose.translation.x()), s.field.halfLength());
  EXPECT_LE(std::abs(robot.pose.translation.y()), s.field.halfWidth());
  EXPECT_GT((robot.pose.translation - start.translation).norm(), 1e-3f);
  EXPECT_EQ(robot.odometry.translation, odometry.translation);
  World again(s);
  Referee same(again, 1);
  startPlaying(again, same);
  step(again, same);
  EXPECT_EQ(again.robots()[0].pose.translation, robot.pose.translation);
  EXPECT_EQ(again.robots()[0].pose.rotation, robot.pose.rotation);
}

TEST(AmbiguityEvents, OffNoneComesWhateverTheRates)
{
  AmbiguityRules a = only(&AmbiguityRules::kidnapRate);
  a.restartRate = a.turnedGetUpRate = 6000.f;
  a.enabled = false;
  World world(scene(a));
  Referee referee(world, 1);
  const std::size_t before = startPlaying(world, referee);
  for(int i = 0; i < 300; ++i)
    step(world, referee);
  EXPECT_EQ(referee.events().size(), before);
}
} // namespace tessera
