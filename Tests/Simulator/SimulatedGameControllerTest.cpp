// The simulator's GameController: its packets, decoded by the robots' decoder, say what the
// referee decided (phase, kick-off, penalties with the seconds left, scores, clocks), and it
// counts team messages against each team's budget.
#include "Simulator/SimulatedGameController.h"

#include "RefereeSteps.h"

#include <gtest/gtest.h>

namespace tessera
{
namespace
{
Scene twoAGside()
{
  Scene s = refereeSteps::scene({{1, 1, Pose2f(0.f, -2.5f, 0.f)},
                                 {1, 2, Pose2f(0.f, -1.f, 0.5f)},
                                 {2, 1, Pose2f(0.f, 2.5f, 0.f)},
                                 {2, 3, Pose2f(3.14f, 1.f, 0.f)}});
  s.match.duration = 120.f;
  return s;
}
using refereeSteps::runUntil;

gc::GameControlData decoded(SimulatedGameController& controller)
{
  const auto d = gc::decodeGameControlData(controller.packet());
  EXPECT_TRUE(d.value) << d.error;
  return d.value.value_or(gc::GameControlData{});
}
} // namespace

TEST(SimulatedGameController, ItsPacketsSayWhatTheRefereeDecided)
{
  const Scene scene = twoAGside();
  World world(scene, RobotDimensions{});
  Referee referee(world, scene.match, 1);
  SimulatedGameController controller(referee, world);
  gc::GameControlData d = decoded(controller);
  EXPECT_EQ(d.state, gc::State::initial);
  EXPECT_EQ(d.playersPerTeam, 2);
  EXPECT_EQ(d.kickingTeam, 1);
  EXPECT_EQ(d.secsRemaining, 120);
  EXPECT_EQ(d.teams[0].teamNumber, 1);
  EXPECT_EQ(d.teams[1].teamNumber, 2);
  EXPECT_EQ(d.teams[0].messageBudget, 120); // a message a second of match
  // The players the match has play; the rest of the 20 are substitutes (team 2 has 1 and 3).
  EXPECT_EQ(d.teams[0].players[0].penalty, gc::Penalty::none);
  EXPECT_EQ(d.teams[0].players[1].penalty, gc::Penalty::none);
  EXPECT_EQ(d.teams[0].players[2].penalty, gc::Penalty::substitute);
  EXPECT_EQ(d.teams[1].players[1].penalty, gc::Penalty::substitute);
  EXPECT_EQ(d.teams[1].players[2].penalty, gc::Penalty::none);

  runUntil(world, referee, 3.5); // INITIAL lasts 3 s
  d = decoded(controller);
  ASSERT_EQ(referee.phase(), GamePhase::ready);
  EXPECT_EQ(d.state, gc::State::ready);
  EXPECT_EQ(d.secondaryTime, 45);  // 45 s of READY, about 0.5 s gone: 44.5 rounded up
  EXPECT_EQ(d.secsRemaining, 117); // 116.5 rounded up
  EXPECT_EQ(d.packetNumber, 1);    // the second packet

  referee.penalize(1, RefereeDetail::leavingTheField);
  runUntil(world, referee, 14.0);
  d = decoded(controller);
  EXPECT_EQ(d.teams[0].players[1].penalty, gc::Penalty::leavingTheField);
  EXPECT_EQ(d.teams[0].players[1].secsTillUnpenalised, 20); // 30 s from 3.5 s: 19.5 s left at 14 s
  referee.penalize(3, RefereeDetail::illegalDefender);
  EXPECT_EQ(decoded(controller).teams[1].players[2].penalty, gc::Penalty::illegalPosition);
  referee.penalize(0, RefereeDetail::illegalRandom);
  EXPECT_EQ(decoded(controller).teams[0].players[0].penalty, gc::Penalty::playerPushing);
  EXPECT_EQ(decoded(controller).teams[0].players[0].secsTillUnpenalised, 30);
}

TEST(SimulatedGameController, TeamMessagesAreCountedAgainstTheirTeamsBudget)
{
  const Scene scene = twoAGside();
  World world(scene, RobotDimensions{});
  Referee referee(world, scene.match, 1);
  SimulatedGameController controller(referee, world);
  for(int i = 0; i < 118; ++i)
    controller.teamMessageSent(2, 24);
  controller.teamMessageSent(2, 129);
  EXPECT_EQ(decoded(controller).teams[1].messageBudget, 1);
  EXPECT_EQ(decoded(controller).teams[0].messageBudget, 120);
  controller.teamMessageSent(2, 24);
  controller.teamMessageSent(2, 24);
  const TeamBudgetCount& c = controller.count(2);
  EXPECT_EQ(c.sent, 121);
  EXPECT_EQ(c.left, 0);
  EXPECT_EQ(c.overBudget, 1);
  EXPECT_EQ(c.oversize, 1);
  EXPECT_EQ(c.largest, 129);
  EXPECT_EQ(decoded(controller).teams[1].messageBudget, 0);
}
} // namespace tessera
