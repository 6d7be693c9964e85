// Referee: phases and their timing, goals and own goals (a deflection; a ball rolling past a
// robot is no touch), an out ball, penalties and the return at the side line, placement at SET,
// falls counted, random calls at their rate.
#include "Simulator/Referee.h"

#include "RefereeSteps.h"

#include "Framework/ConfigError.h"
#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace tessera
{
namespace
{
using refereeSteps::runUntil;
using refereeSteps::scene;

std::vector<RefereeEvent> eventsOf(const Referee& referee, RefereeEventType type)
{
  std::vector<RefereeEvent> result;
  for(const RefereeEvent& e : referee.events())
    if(e.type == type)
      result.push_back(e);
  return result;
}

/** Until the referee is in PLAYING (from the start, robots standing still at legal positions). */
void startPlaying(World& world, Referee& referee)
{
  while(referee.phase() != GamePhase::playing)
  {
    referee.prepareStep();
    world.step();
    referee.update();
    ASSERT_LT(world.time(), 120.0);
  }
}

/** Robot `index` touches the ball in one step: the ball is put 0.125 m ahead of its ground
    point, 7.5 mm into its legs' front faces (0.10 m ahead; ball radius 0.0325 m). */
void touchBall(World& world, Referee& referee, int index)
{
  const Pose2f& pose = world.robots()[static_cast<std::size_t>(index)].pose;
  world.setBall(pose * Eigen::Vector2f(0.125f, 0.f));
  referee.prepareStep();
  world.step();
  referee.update();
}

const SceneRobot keeper1{1, 1, Pose2f(0.f, -2.5f, 0.f)}, keeper2{2, 1, Pose2f(pi, 2.5f, 0.f)};
} // namespace

TEST(Referee, PhasesFollowTheRulesTimes)
{
  Scene s = scene({keeper1, keeper2});
  s.match.duration = 20.f;
  s.match.initialTime = 2.f;
  s.match.settledTime = 1.f;
  s.match.setTime = 3.f;
  World world(s);
  Referee referee(world, 1);
  EXPECT_EQ(referee.phase(), GamePhase::initial);
  runUntil(world, referee, 20.0);
  // Standing robots at legal positions: READY ends once they stood settledTime, then SET, PLAYING, FINISHED.
  const std::vector<RefereeEvent> phases = eventsOf(referee, RefereeEventType::phase);
  ASSERT_EQ(phases.size(), 5u);
  const std::vector<std::pair<RefereeDetail, double>> expected = {{RefereeDetail::initial, 0.0},
                                                                  {RefereeDetail::ready, 2.0},
                                                                  {RefereeDetail::set, 3.0},
                                                                  {RefereeDetail::playing, 6.0},
                                                                  {RefereeDetail::finished, 20.0}};
  for(std::size_t i = 0; i < phases.size(); ++i)
  {
    EXPECT_EQ(phases[i].what, expected[i].first);
    // A transition happens at the first step at or after its time.
    EXPECT_NEAR(phases[i].time, expected[i].second, World::stepSize + 1e-6) << enumName(phases[i].what);
  }
  EXPECT_TRUE(referee.finished());
  const GameState g = referee.gameState(1);
  EXPECT_EQ(g.team, 2);
  EXPECT_EQ(g.number, 1);
  EXPECT_FALSE(g.ownKickOff); // team 1 kicks off by default
  EXPECT_TRUE(referee.gameState(0).ownKickOff);
  EXPECT_NEAR(g.secondsRemaining, 0.0, 1e-9);
}

TEST(Referee, ReadyLastsReadyTimeWhileSomeoneWalks)
{
  Scene s = scene({keeper1, keeper2});
  s.match.initialTime = 0.f;
  s.match.readyTime = 4.f;
  World world(s);
  Referee referee(world, 1);
  runUntil(world, referee, 0.5);
  ASSERT_EQ(referee.phase(), GamePhase::ready);
  while(world.time() < 6.0)
  {
    world.robots()[0].command.walkSpeed = Pose2f(0.5f, 0.f, 0.f); // keeps turning on the spot
    referee.prepareStep();
    world.step();
    referee.update();
  }
  const std::vector<RefereeEvent> phases = eventsOf(referee, RefereeEventType::phase);
  ASSERT_GE(phases.size(), 3u);
  EXPECT_EQ(phases[2].what, RefereeDetail::set);
  EXPECT_NEAR(phases[2].time, 4.0, World::stepSize + 1e-6);
  // In SET nobody may walk: the referee holds the turning robot.
  const float heading = world.robots()[0].pose.rotation;
  for(int i = 0; i < 50; ++i)
  {
    world.robots()[0].command.walkSpeed = Pose2f(0.5f, 0.f, 0.f);
    referee.prepareStep();
    world.step();
    referee.update();
  }
  EXPECT_EQ(referee.phase(), GamePhase::set);
  EXPECT_NEAR(world.robots()[0].pose.rotation, heading, 0.02f); // only the deceleration's last bit
}

TEST(Referee, GoalCountsForTheAttackersAndRestartsWithKickOffForTheConceders)
{
  Scene s = scene({keeper1, keeper2});
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  // Nobody touched it: a plain goal into the +x goal, which team 2 defends.
  world.setBall({2.7f, 0.1f}, {1.5f, 0.f});
  runUntil(world, referee, world.time() + 1.0);
  EXPECT_EQ(referee.score(1), 1);
  EXPECT_EQ(referee.score(2), 0);
  EXPECT_EQ(referee.ownGoals(1) + referee.ownGoals(2), 0);
  const std::vector<RefereeEvent> goals = eventsOf(referee, RefereeEventType::goal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].credited, 1);
  EXPECT_EQ(goals[0].what, RefereeDetail::goal);
  EXPECT_EQ(goals[0].robot, -1); // nobody touched it: no robot, team or number
  EXPECT_EQ(goals[0].team, 0);
  // Ball x at the goal: beyond the goal line's outer edge by its radius (3.0 + 0.0325 m), at 1.5 m/s
  // from 2.7 m (rolling friction slows it a little): about 0.22 s after the kick.
  EXPECT_EQ(referee.phase(), GamePhase::ready);
  EXPECT_EQ(referee.kickOffTeam(), 2);
  EXPECT_TRUE(referee.gameState(1).ownKickOff);
  EXPECT_EQ(referee.gameState(0).ownScore, 1);
  EXPECT_EQ(referee.gameState(1).opponentScore, 1);
  EXPECT_LT(world.ball().position.head<2>().norm(), 0.05f); // back on the centre spot
}

TEST(Referee, OwnGoalWhenTheLastToucherDefendsThatGoal)
{
  const SceneRobot defender2{2, 2, Pose2f(0.f, 2.0f, 1.0f)};
  Scene s = scene({keeper1, keeper2, defender2});
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  const int defender = world.findRobot(2, 2);
  // Team 2's defender touches the ball, steps away; the ball rolls into team 2's own goal.
  touchBall(world, referee, defender);
  ASSERT_EQ(referee.lastTouch(), defender);
  world.placeRobot(defender, Pose2f(0.f, 1.0f, -1.0f));
  world.setBall({2.8f, -0.2f}, {1.5f, 0.f});
  runUntil(world, referee, world.time() + 1.0);
  EXPECT_EQ(referee.score(1), 1);
  EXPECT_EQ(referee.ownGoals(2), 1);
  EXPECT_EQ(referee.ownGoals(1), 0);
  const std::vector<RefereeEvent> goals = eventsOf(referee, RefereeEventType::goal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].what, RefereeDetail::ownGoal);
  EXPECT_EQ(goals[0].robot, defender);
  // It counts for team 1; the event names the toucher by its own team and number, team 2 #2.
  EXPECT_EQ(goals[0].credited, 1);
  EXPECT_EQ(goals[0].team, 2);
  EXPECT_EQ(goals[0].number, 2);
}

TEST(Referee, OwnGoalByAKeeperDeflectingAShotThatWouldHaveMissed)
{
  // A ball from (2.0, -0.1) at 2.5 m/s along (1, -0.8) passes x = 3.0 m, the posts' line, near
  // y = -0.9 m, 0.15 m beside the post (centre y = -0.75 m, radius 0.05 m; ball radius 0.0325 m):
  // out over the goal line. Team 2's keeper at (2.62, -0.7) facing +y has its legs' front faces
  // at y = -0.6 m, from x = 2.5275 to 2.6125 and 2.6275 to 2.7125 m (hip offset 0.05 m, legs
  // 0.085 m wide): the ball meets the first squarely (not at a leg's edge, where the outcome
  // hangs on millimetres) with its centre at y = -0.5675 m, near x = 2.0 + 0.4675 / 0.8 = 2.58 m, at
  // about (1.85, -1.45) m/s. The bounce keeps 0.3 of the speed into the face (0.44 m/s); the
  // friction (mu 0.3 over the impulse, 1.3 * 1.45 m/s) takes up to 0.57 m/s of the 1.85 along it.
  // It leaves along about (1.3, 0.44) and crosses the goal line (x = 3.0325 m, where it counts)
  // near y = -0.5675 + 0.45 * 0.44 / 1.3 = -0.41 m, in the goal, some 0.35 s later.
  struct Run
  {
    Eigen::Vector2f contact = Eigen::Vector2f::Constant(NAN), crossing = Eigen::Vector2f::Constant(NAN);
    std::vector<RefereeEvent> goals, outs;
    int keeper = -1, ownGoals = 0;
  };
  auto shoot = [](const Pose2f& keeperPose)
  {
    Scene s = scene({keeper1, {2, 1, keeperPose}});
    World world(s);
    Referee referee(world, 1);
    startPlaying(world, referee);
    Run run;
    run.keeper = world.findRobot(2, 1);
    world.setBall({2.0f, -0.1f}, 2.5f * Eigen::Vector2f(1.f, -0.8f).normalized());
    const double start = world.time();
    while(world.time() < start + 2.0 && referee.phase() == GamePhase::playing)
    {
      referee.prepareStep();
      world.step();
      if(world.ballToucher() == run.keeper && std::isnan(run.contact.x()))
        run.contact = world.ball().position.head<2>();
      if(world.ball().position.x() > 3.0325f && std::isnan(run.crossing.x()))
        run.crossing = world.ball().position.head<2>();
      referee.update();
      if(!eventsOf(referee, RefereeEventType::ballOut).empty())
        break;
    }
    run.goals = eventsOf(referee, RefereeEventType::goal);
    run.outs = eventsOf(referee, RefereeEventType::ballOut);
    run.ownGoals = referee.ownGoals(2);
    return run;
  };

  const Run deflected = shoot(Pose2f(0.5f * pi, 2.62f, -0.7f));
  // Where it was after the contact's step: within a step's travel (2.5 cm) of the face.
  EXPECT_GT(deflected.contact.x(), 2.5275f);
  EXPECT_LT(deflected.contact.x(), 2.6125f);
  EXPECT_NEAR(deflected.contact.y(), -0.5675f, 0.025f);
  EXPECT_NEAR(deflected.crossing.y(), -0.41f, 0.15f);
  ASSERT_EQ(deflected.goals.size(), 1u);
  EXPECT_EQ(deflected.goals[0].what, RefereeDetail::ownGoal);
  EXPECT_EQ(deflected.goals[0].robot, deflected.keeper);
  EXPECT_EQ(deflected.goals[0].team, 2);
  EXPECT_EQ(deflected.goals[0].credited, 1);
  EXPECT_FALSE(deflected.goals[0].kicked);    // by contact
  EXPECT_FALSE(deflected.goals[0].deflected); // the shot was going out: the keeper put it in
  EXPECT_NEAR(deflected.goals[0].time - deflected.goals[0].touched, 0.35, 0.1);
  EXPECT_EQ(deflected.ownGoals, 1);

  // The keeper 0.8 m further along the goal line, out of the ball's way: no touch, out beside the post.
  const Run missed = shoot(Pose2f(0.5f * pi, 2.6f, -1.5f));
  EXPECT_TRUE(std::isnan(missed.contact.x()));
  EXPECT_TRUE(missed.goals.empty());
  ASSERT_EQ(missed.outs.size(), 1u);
  EXPECT_EQ(missed.outs[0].what, RefereeDetail::goalLine);
  EXPECT_LT(missed.crossing.y(), -0.8f);
}

TEST(Referee, ABallIsOnItsWayIntoAGoalIfRollingOnItCrossesTheLineBetweenThePosts)
{
  // 2012 field: the ball counts in beyond x = +-(3.0 + 0.0325) m, between y = +-0.7 m. Rolling
  // on, it stops after v^2 / (2 a); a = 0.7 m/s^2 here.
  const FieldDimensions f;
  const float a = 0.7f;
  auto ball = [](float x, float y, float vx, float vy)
  {
    BallState b;
    b.position = {x, y, 0.0325f};
    b.velocity = {vx, vy, 0.f};
    return b;
  };
  // 1.0325 m to go; 1.5 m/s stops after 1.61 m, 1.0 m/s after 0.71 m.
  EXPECT_TRUE(headingIntoGoal(ball(2.f, 0.f, 1.5f, 0.f), 2, f, a));
  EXPECT_FALSE(headingIntoGoal(ball(2.f, 0.f, 1.f, 0.f), 2, f, a));
  EXPECT_TRUE(headingIntoGoal(ball(2.f, 0.f, 1.f, 0.f), 2, f, 0.f)); // a scene without rolling friction
  // Along (1, 0.8) at 1.92 m/s: it crosses the line at y = 0.8 * 1.0325 = 0.83 m, beside the post
  // (after 1.32 m of the 2.63 m it rolls); along (1, 0.5) at 1.68 m/s at 0.52 m, in (1.15 of 2.01 m).
  EXPECT_FALSE(headingIntoGoal(ball(2.f, 0.f, 1.5f, 1.2f), 2, f, a));
  EXPECT_TRUE(headingIntoGoal(ball(2.f, 0.f, 1.5f, 0.75f), 2, f, a));
  // Team 1's goal is at -x: away from it, or towards the other goal, is not on its way in.
  EXPECT_TRUE(headingIntoGoal(ball(-2.f, 0.f, -1.5f, 0.f), 1, f, a));
  EXPECT_FALSE(headingIntoGoal(ball(-2.f, 0.f, 1.5f, 0.f), 1, f, a));
  EXPECT_FALSE(headingIntoGoal(ball(2.f, 0.f, 1.5f, 0.f), 1, f, a));
}

TEST(Referee, ABallRollingPastADefenderIntoItsGoalIsNoOwnGoal)
{
  // Team 2's keeper at (2.5, 0.15), the ball rolling along y = 0 into its goal: the ball's edge
  // passes 25 mm from its legs (0.15 - 0.0925 - 0.0325 m). No contact, no touch: a plain goal
  // for team 1 (the keeper's ground point, 0.15 m from the ball, is no touch).
  Scene s = scene({keeper1, {2, 1, Pose2f(pi, 2.5f, 0.15f)}});
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  world.setBall({1.8f, 0.f}, {1.5f, 0.f});
  runUntil(world, referee, world.time() + 2.0);
  const std::vector<RefereeEvent> goals = eventsOf(referee, RefereeEventType::goal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].what, RefereeDetail::goal);
  EXPECT_EQ(goals[0].robot, -1);
  EXPECT_EQ(goals[0].credited, 1);
  EXPECT_EQ(referee.ownGoals(2), 0);
}

TEST(Referee, AKickIsATouchThoughTheKickingFootReachesBeyondTheLegs)
{
  const SceneRobot striker1{1, 2, Pose2f(0.f, -1.f, 0.f)}, defender2{2, 2, Pose2f(0.f, 2.0f, 1.0f)};
  Scene s = scene({keeper1, striker1, defender2});
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  const int striker = world.findRobot(1, 2), defender = world.findRobot(2, 2);
  // Team 2's defender touches the ball and steps away ...
  touchBall(world, referee, defender);
  ASSERT_EQ(referee.lastTouch(), defender);
  world.placeRobot(defender, Pose2f(0.f, 1.0f, -1.5f));
  // ... then team 1's striker kicks it at team 2's goal from 0.22 m behind it: its legs reach
  // 0.10 m, the ball's back is 0.22 - 0.0325 m away (no contact), the foot reaches 0.28 m.
  world.placeRobot(striker, Pose2f(0.f, 1.0f, 0.f));
  world.setBall({1.22f, 0.f});
  world.robots()[static_cast<std::size_t>(striker)].command.kick = true;
  referee.prepareStep();
  world.step();
  referee.update();
  world.robots()[static_cast<std::size_t>(striker)].command.kick = false;
  runUntil(world, referee, world.time() + 0.45); // the foot hits the ball 0.4 s into the kick
  EXPECT_GT(world.ball().velocity.x(), 1.5f);
  EXPECT_EQ(referee.lastTouch(), striker);
  // 1.8 m to the goal at about 2.5 m/s: a goal for team 1, scored by its striker, not an own goal of team 2.
  runUntil(world, referee, world.time() + 2.0);
  const std::vector<RefereeEvent> goals = eventsOf(referee, RefereeEventType::goal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].what, RefereeDetail::goal);
  EXPECT_EQ(goals[0].credited, 1);
  EXPECT_EQ(goals[0].robot, striker);
  EXPECT_TRUE(goals[0].kicked);
  EXPECT_EQ(referee.ownGoals(2), 0);
}

TEST(Referee, NoGoalOverTheCrossbarOrBesideThePosts)
{
  Scene s = scene({keeper1, keeper2});
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  // Beside the post (|y| > 0.7 m): out over the goal line, put back on the field.
  world.setBall({2.9f, 1.0f}, {1.0f, 0.f});
  runUntil(world, referee, world.time() + 0.5);
  EXPECT_EQ(referee.score(1), 0);
  const std::vector<RefereeEvent> outs = eventsOf(referee, RefereeEventType::ballOut);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].what, RefereeDetail::goalLine);
  // No one touched it: no shift along the line; x clamped to ballOutInset inside the goal line.
  const Eigen::Vector3f ball = world.ball().position;
  EXPECT_NEAR(ball.x(), 3.0f - 0.2f, 0.05f);
  EXPECT_NEAR(ball.y(), 2.0f - 0.2f, 0.05f);
}

TEST(Referee, OutOverTheSideLineGoesBackTowardsTheTouchersGoal)
{
  const SceneRobot striker1{1, 2, Pose2f(0.f, -0.5f, 1.5f)};
  Scene s = scene({keeper1, keeper2, striker1});
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  const int striker = world.findRobot(1, 2);
  touchBall(world, referee, striker);
  ASSERT_EQ(referee.lastTouch(), striker);
  world.placeRobot(striker, Pose2f(0.f, -1.f, 0.f));
  world.setBall({1.0f, 1.9f}, {0.f, 1.0f});
  runUntil(world, referee, world.time() + 0.5);
  const std::vector<RefereeEvent> outs = eventsOf(referee, RefereeEventType::ballOut);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].what, RefereeDetail::sideLine);
  EXPECT_EQ(outs[0].team, 1);
  // Left at x = 1.0 m (+ the little it rolled while crossing); team 1 attacks +x: 1 m back to about 0.
  EXPECT_NEAR(world.ball().position.x(), 0.0f, 0.05f);
  EXPECT_NEAR(world.ball().position.y(), 1.8f, 0.01f);
}

TEST(Referee, LeavingTheFieldIsARemovalPenaltyEndingAtTheSideLine)
{
  const SceneRobot striker1{1, 2, Pose2f(0.f, -1.0f, 0.5f)};
  Scene s = scene({keeper1, keeper2, striker1});
  s.match.penalties.removalTime = 5.f;
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  const int striker = world.findRobot(1, 2);
  world.setBall({0.5f, 1.0f}); // on the left: the robot comes back on the right
  world.placeRobot(striker, Pose2f(0.f, -1.0f, 2.0f + 0.16f));
  referee.prepareStep();
  world.step();
  referee.update();
  ASSERT_TRUE(referee.penalized(striker));
  EXPECT_TRUE(referee.gameState(striker).penalized);
  const double calledAt = world.time();
  // Taken off: beside the carpet (2.7 m from the centre line in y).
  EXPECT_GT(std::abs(world.robots()[static_cast<std::size_t>(striker)].pose.translation.y()), 2.7f);
  // It may not walk while penalized.
  const Eigen::Vector2f bench = world.robots()[static_cast<std::size_t>(striker)].pose.translation;
  for(int i = 0; i < 100; ++i)
  {
    world.robots()[static_cast<std::size_t>(striker)].command.walkSpeed = Pose2f(0.f, 0.2f, 0.f);
    referee.prepareStep();
    world.step();
    referee.update();
  }
  EXPECT_LT((world.robots()[static_cast<std::size_t>(striker)].pose.translation - bench).norm(), 1e-4f);
  runUntil(world, referee, calledAt + 5.0 + 0.02);
  EXPECT_FALSE(referee.penalized(striker));
  const std::vector<RefereeEvent> penalties = eventsOf(referee, RefereeEventType::penalty);
  ASSERT_EQ(penalties.size(), 1u);
  EXPECT_EQ(penalties[0].what, RefereeDetail::leavingTheField);
  EXPECT_NEAR(penalties[0].end - penalties[0].time, 5.0, World::stepSize + 1e-6);
  // Back at the side line at the height of the own penalty mark (-3 + 1.8 m), away from the ball, facing in.
  const Pose2f& back = world.robots()[static_cast<std::size_t>(striker)].pose;
  EXPECT_NEAR(back.translation.x(), -1.2f, 1e-3f);
  EXPECT_NEAR(back.translation.y(), -2.0f, 1e-3f);
  EXPECT_NEAR(angleDistance(back.rotation, 0.5f * pi), 0.f, 1e-4f);
}

TEST(Referee, TeamTwoReturnsOnItsOwnHalf)
{
  const SceneRobot striker2{2, 2, Pose2f(pi, 1.0f, 0.5f)};
  Scene s = scene({keeper1, keeper2, striker2});
  s.match.penalties.removalTime = 1.f;
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  const int striker = world.findRobot(2, 2);
  world.setBall({0.f, -1.0f}); // global y < 0: in team 2's frame on the left, so it returns on its right (global +y)
  referee.penalize(striker, RefereeDetail::illegalRandom);
  runUntil(world, referee, world.time() + 1.02);
  const Pose2f& back = world.robots()[static_cast<std::size_t>(striker)].pose;
  EXPECT_NEAR(back.translation.x(), 1.2f, 1e-3f);
  EXPECT_NEAR(back.translation.y(), 2.0f, 1e-3f);
  EXPECT_NEAR(angleDistance(back.rotation, -0.5f * pi), 0.f, 1e-4f);
}

TEST(Referee, IllegalDefenderIsCalledOnFieldPlayersOnly)
{
  const SceneRobot striker1{1, 2, Pose2f(0.f, -1.0f, 0.5f)};
  Scene s = scene({keeper1, keeper2, striker1});
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  const int keeper = world.findRobot(1, 1), striker = world.findRobot(1, 2);
  world.placeRobot(keeper, Pose2f(0.f, -2.8f, 0.3f));   // the keeper may stand in its penalty area
  world.placeRobot(striker, Pose2f(0.f, -2.7f, -0.5f)); // a field player may not
  referee.prepareStep();
  world.step();
  referee.update();
  EXPECT_FALSE(referee.penalized(keeper));
  EXPECT_TRUE(referee.penalized(striker));
  EXPECT_EQ(eventsOf(referee, RefereeEventType::penalty).at(0).what, RefereeDetail::illegalDefender);
}

TEST(Referee, RobotsAtIllegalPositionsArePlacedAtSet)
{
  // Team 1 kicks off. Team 2's striker stands in the centre circle, team 1's on the opponent half.
  const SceneRobot striker1{1, 2, Pose2f(0.f, 0.8f, 0.3f)}, striker2{2, 2, Pose2f(pi, 0.3f, 0.f)},
      defender1{1, 3, Pose2f(0.f, -0.3f, 0.4f)};
  Scene s = scene({keeper1, keeper2, striker1, striker2, defender1});
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  const std::vector<RefereeEvent> placed = eventsOf(referee, RefereeEventType::placement);
  ASSERT_EQ(placed.size(), 2u);
  const FieldDimensions& f = s.field;
  const Pose2f& p1 = world.robots()[static_cast<std::size_t>(world.findRobot(1, 2))].pose;
  EXPECT_NEAR(p1.translation.x(), s.match.kickOffPlacement[1][0] * f.halfLength(), 1e-3f);
  const Pose2f& p2 = world.robots()[static_cast<std::size_t>(world.findRobot(2, 2))].pose;
  // Team 2's frame is the global one turned by pi.
  EXPECT_NEAR(p2.translation.x(), -s.match.defendingPlacement[1][0] * f.halfLength(), 1e-3f);
  EXPECT_NEAR(angleDistance(p2.rotation, pi), 0.f, 1e-4f);
  // Team 1's defender inside the circle is fine: its team kicks off.
  EXPECT_NEAR(world.robots()[static_cast<std::size_t>(world.findRobot(1, 3))].pose.translation.x(), -0.3f, 1e-4f);
}

TEST(Referee, FallsFromCollisionsAreCountedUntilTheRobotIsUp)
{
  const SceneRobot a{1, 2, Pose2f(0.f, -0.6f, 1.0f)}, b{2, 2, Pose2f(pi, 0.6f, 1.0f)};
  Scene s = scene({keeper1, keeper2, a, b});
  s.fall.fallProbability = 1.f;
  World world(s);
  Referee referee(world, 1);
  startPlaying(world, referee);
  const double start = world.time();
  while(world.time() < start + 12.0)
  {
    // Into each other at full speed, then on.
    for(const int index : {world.findRobot(1, 2), world.findRobot(2, 2)})
      world.robots()[static_cast<std::size_t>(index)].command.walkSpeed = Pose2f(0.f, 0.25f, 0.f);
    referee.prepareStep();
    world.step();
    referee.update();
  }
  const std::vector<RefereeEvent> falls = eventsOf(referee, RefereeEventType::fall);
  ASSERT_GE(falls.size(), 2u);
  for(const RefereeEvent& e : falls)
  {
    EXPECT_EQ(e.what, RefereeDetail::collision);
    EXPECT_EQ(e.number, 2);
    // Down for the fall model's lying and standing-up times.
    if(e.end >= 0.0)
    {
      EXPECT_NEAR(e.end - e.time, s.fall.lyingTime + s.fall.standUpTime, 2 * World::stepSize + 1e-6);
    }
  }
  int worldFalls = 0;
  for(const SimulatedNao& r : world.robots())
    worldFalls += r.falls;
  EXPECT_EQ(static_cast<int>(falls.size()), worldFalls);
}

TEST(Referee, RandomCallsAndStumblesComeAtTheirRates)
{
  // One robot, PLAYING for 200 s, 20 calls and 15 stumbles a minute expected. Penalties here
  // take no time (removal 0 s) and a stumble keeps it down 5 s, so the time at risk of a
  // call is 200 s minus the time down; counts are Poisson: within 4 standard deviations.
  Scene s = scene({keeper1});
  s.match.initialTime = 0.f;
  s.match.setTime = 0.f;
  s.match.duration = 202.f;
  s.match.penalties.removalTime = 0.f;
  s.match.penalties.illegalRate = 20.f;
  s.match.randomFallRate = 15.f;
  World world(s);
  Referee referee(world, 7);
  startPlaying(world, referee);
  const double playingFrom = world.time();
  runUntil(world, referee, 300.0);
  const double playing = 202.0 - playingFrom;
  const std::vector<RefereeEvent> penalties = eventsOf(referee, RefereeEventType::penalty);
  const std::vector<RefereeEvent> stumbles = eventsOf(referee, RefereeEventType::fall);
  double down = 0.0;
  for(const RefereeEvent& e : stumbles)
  {
    EXPECT_EQ(e.what, RefereeDetail::stumble);
    down += e.end - e.time;
  }
  // Stumbles: only while upright. Calls: in any posture (not while penalized, which takes no time).
  const double expectedStumbles = 15.0 / 60.0 * (playing - down);
  const double expectedCalls = 20.0 / 60.0 * playing;
  EXPECT_NEAR(static_cast<double>(stumbles.size()), expectedStumbles, 4.0 * std::sqrt(expectedStumbles));
  EXPECT_NEAR(static_cast<double>(penalties.size()), expectedCalls, 4.0 * std::sqrt(expectedCalls));
  // Same seed, same calls; another seed, others.
  World again(s);
  Referee same(again, 7);
  runUntil(again, same, 300.0);
  EXPECT_EQ(nlohmann::json(same.events()), nlohmann::json(referee.events()));
  World other(s);
  Referee different(other, 8);
  runUntil(other, different, 300.0);
  EXPECT_NE(nlohmann::json(different.events()), nlohmann::json(referee.events()));
}

TEST(Referee, InitialOnTheSideLinesOfTheOwnHalf)
{
  Scene s = scene({keeper1, keeper2, {1, 2, Pose2f(0.f, -1.f, 0.f)}, {2, 4, Pose2f(pi, 1.f, 0.f)}});
  s.match.startPositions = StartPositions::sideLines;
  World world(s);
  Referee referee(world, 1);
  // 6 x 4 m field: half length 3 m; pairs at -3 + 0.75 k, odd numbers on the left (y = +2) facing right.
  const Pose2f& k1 = world.robots()[0].pose;
  EXPECT_NEAR(k1.translation.x(), -2.25f, 1e-5f);
  EXPECT_NEAR(k1.translation.y(), 2.f, 1e-5f);
  EXPECT_NEAR(angleDistance(k1.rotation, -0.5f * pi), 0.f, 1e-5f);
  const Pose2f& s1 = world.robots()[2].pose; // team 1 number 2: the right side line
  EXPECT_NEAR(s1.translation.x(), -2.25f, 1e-5f);
  EXPECT_NEAR(s1.translation.y(), -2.f, 1e-5f);
  EXPECT_NEAR(angleDistance(s1.rotation, 0.5f * pi), 0.f, 1e-5f);
  // Team 2 number 4: its own right side line half-way, which is global (1.5, 2), facing -y.
  const Pose2f& t4 = world.robots()[3].pose;
  EXPECT_NEAR(t4.translation.x(), 1.5f, 1e-5f);
  EXPECT_NEAR(t4.translation.y(), 2.f, 1e-5f);
  EXPECT_NEAR(angleDistance(t4.rotation, -0.5f * pi), 0.f, 1e-5f);
  EXPECT_TRUE(referee.legalKickOffPosition(2, Referee::toTeam(2, t4)));
}

TEST(Referee, MatchSectionOfASceneIsCheckedAndLoaded)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tessera-referee-test";
  std::filesystem::create_directories(dir / "Scenes");
  std::filesystem::create_directories(dir / "Assets");
  std::error_code exists;
  std::filesystem::create_directory_symlink(TESSERA_SOURCE_DIR "/Assets/Backdrops", dir / "Assets" / "Backdrops",
                                            exists);
  std::filesystem::create_directory_symlink(TESSERA_SOURCE_DIR "/Config", dir / "Config", exists);
  auto write = [&](const std::string& match)
  {
    std::ofstream(dir / "Scenes" / "s.json") << R"({"backdrop": {"photo": "lab"}, "match": )" << match << "}";
    return dir / "Scenes" / "s.json";
  };
  const Scene good = loadScene(write(R"({"duration": 90, "penalties": {"illegalRate": 0.5}, "randomFallRate": 1})"));
  EXPECT_FLOAT_EQ(good.match.duration, 90.f);
  EXPECT_FLOAT_EQ(good.match.penalties.illegalRate, 0.5f);
  EXPECT_FLOAT_EQ(good.match.penalties.removalTime, 30.f); // default kept
  EXPECT_FLOAT_EQ(good.match.randomFallRate, 1.f);
  auto message = [&](const std::string& match)
  {
    try
    {
      loadScene(write(match));
    }
    catch(const ConfigError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"duraton": 90})").find("did you mean 'duration'"), std::string::npos);
  EXPECT_NE(message(R"({"duration": -1})").find("match.duration"), std::string::npos);
  EXPECT_NE(message(R"({"kickOffTeam": 3})").find("match.kickOffTeam"), std::string::npos);
  EXPECT_NE(message(R"({"startPositions": "bench"})").find("match.startPositions"), std::string::npos);
  EXPECT_NE(message(R"({"penalties": {"removalTime": "long"}})").find("removalTime"), std::string::npos);
  EXPECT_NE(
      message(
          R"({"defendingPlacement": [[0.5, 0, 0], [-0.5, 0, 0], [-0.5, 0, 0], [-0.5, 0, 0], [-0.5, 0, 0], [-0.5, 0, 0]]})")
          .find("defendingPlacement[0]"),
      std::string::npos);
  std::filesystem::remove_all(dir);
}
} // namespace tessera
