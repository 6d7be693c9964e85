// The TeamMessageSender and TeamMessageReceiver through Cycles: five robots of a team over a
// simulated 10-minute half, their GameController packets (2 Hz, as the real one sends) and their
// team messages each lost with probability 0.3, the GameController counting what it hears and
// sending the budget left. The team stays within its budget and still uses most of it, also
// when every message teaches a run of the background ring (version 2, up to 128 bytes); what a
// robot says arrives at its teammates as it was said, the ring's run too.
#include "Modules/Communication/TeamMessageSender/TeamMessageSender.h"
#include "Framework/Cycle.h"
#include "Libs/Network/GameControlData.h"
#include "Libs/Network/TeamMessage.h"
#include "Modules/Infrastructure/GameControllerReceiver/GameControllerReceiver.h"
#include "Representations/Communication/SharedBackground.h"
#include "Representations/Communication/TeamMessageInbox.h"
#include "Representations/Communication/Teammates.h"
#include "Representations/Modeling/BackgroundModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

using namespace tessera;

namespace
{
/** A ring of one row and 100 columns, every tile learned, tile c's histogram all in bin c % 14. */
BackgroundModel learnedRing()
{
  BackgroundModel model;
  model.rows = 1;
  model.columns = 100;
  model.tiles.resize(100);
  for(std::size_t c = 0; c < model.tiles.size(); ++c)
  {
    model.tiles[c].histogram.bins[c % 14] = 1.f;
    model.tiles[c].histogram.pixelCount = 900.f;
    model.tiles[c].timesSeen = 40;
    model.tiles[c].learned = true;
  }
  return model;
}

/** Robot `number` of team 7; if it `teaches`, sure of its side with a learned ring to share. */
std::unique_ptr<Cycle> robot(int number, bool teaches = false)
{
  Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
  if(teaches)
    config.setOverride("teamMessageSender", nlohmann::json{{"shareBackground", true}});
  GameControllerReceiverParameters identity;
  identity.teamNumber = 7;
  identity.playerNumber = number;
  config.setOverride("gameControllerReceiver", nlohmann::json(identity));
  auto cycle = std::make_unique<Cycle>(
      config, ModulesConfig{{"FrameInfo", "GameControllerInbox", "TeamMessageInbox", "RobotPose", "BallModel",
                             "SideConfidence", "BehaviorStatus", "TorsoMatrix", "BackgroundModel"},
                            {{"GameState", "GameControllerReceiver"},
                             {"GameControllerStatus", "GameControllerReceiver"},
                             {"TeamMessageOutbox", "TeamMessageSender"},
                             {"Teammates", "TeamMessageReceiver"},
                             {"SharedBackground", "TeamMessageReceiver"}}});
  if(teaches)
  {
    Blackboard& b = cycle->blackboard();
    b.provide<BackgroundModel>() = learnedRing();
    b.provide<SideConfidence>().confidence = 0.99f;
    b.provide<RobotPose>().isValid = true;
  }
  return cycle;
}

struct HalfResult
{
  int sent = 0, heard = 0, heardOverBudget = 0, largest = 0, delivered = 0;
  int budget = 0;
  int tilesTaught = 0; // SharedBackground tiles that arrived at the teammates
};

/** A half of `duration` s with `budget` messages, five robots, the losses given. */
HalfResult playHalf(double duration, int budget, double packetLoss, double messageLoss, bool gameControllerHearsAll,
                    bool teach = false)
{
  std::vector<std::unique_ptr<Cycle>> robots;
  for(int number = 1; number <= 5; ++number)
    robots.push_back(robot(number, teach));
  std::mt19937 random(17);
  std::uniform_real_distribution<double> draw(0.0, 1.0);
  HalfResult result;
  result.budget = budget;
  int left = budget;
  std::vector<std::vector<Datagram>> inboxes(robots.size());
  for(int frame = 0; frame <= static_cast<int>(duration * 30.0); ++frame)
  {
    const double time = frame / 30.0;
    const bool packetDue = frame % 15 == 0; // 2 Hz
    gc::GameControlData d;
    d.playersPerTeam = 5;
    d.state = gc::State::playing;
    d.firstHalf = false; // the half is all the game there is: its budget must last it
    d.secsRemaining = static_cast<std::int16_t>(std::ceil(duration - time));
    d.teams[0].teamNumber = 7;
    d.teams[0].messageBudget = static_cast<std::uint16_t>(left);
    d.teams[1].teamNumber = 8;
    const std::vector<std::uint8_t> packet = gc::encode(d);
    for(std::size_t i = 0; i < robots.size(); ++i)
    {
      Blackboard& b = robots[i]->blackboard();
      b.provide<FrameInfo>() = FrameInfo{time, frame};
      auto& gcInbox = b.provide<GameControllerInbox>().datagrams;
      gcInbox.clear();
      if(packetDue && draw(random) >= packetLoss)
        gcInbox.push_back({packet, "10.0.0.1"});
      b.provide<TeamMessageInbox>().datagrams = std::move(inboxes[i]);
      inboxes[i].clear();
      robots[i]->run();
      result.tilesTaught += static_cast<int>(b.get<SharedBackground>().tiles.size());
    }
    for(std::size_t i = 0; i < robots.size(); ++i)
    {
      const TeamMessageOutbox& out = robots[i]->blackboard().get<TeamMessageOutbox>();
      if(!out.send)
        continue;
      ++result.sent;
      result.largest = std::max(result.largest, static_cast<int>(out.bytes.size()));
      if(gameControllerHearsAll || draw(random) >= messageLoss)
      {
        ++result.heard;
        if(left == 0)
          ++result.heardOverBudget;
        else
          --left;
      }
      for(std::size_t j = 0; j < robots.size(); ++j)
        if(j != i && draw(random) >= messageLoss)
        {
          inboxes[j].push_back({out.bytes, "10.0.7." + std::to_string(i + 1)});
          ++result.delivered;
        }
    }
  }
  return result;
}
} // namespace

TEST(TeamMessageSender, AHalfAtThirtyPercentLossStaysWithinItsBudgetAndUsesMostOfIt)
{
  // The GameController hears every message (the simulator's does), the robots 70 % of its packets.
  const HalfResult r = playHalf(600.0, 600, 0.3, 0.3, true);
  EXPECT_LE(r.heard, r.budget);
  EXPECT_EQ(r.heardOverBudget, 0);
  EXPECT_GE(r.sent, r.budget * 9 / 10) << "the policy leaves much of the budget unused";
  EXPECT_EQ(r.largest, 24);
  EXPECT_LE(r.largest, static_cast<int>(gc::teamMessageMaxSize));
  // Each message reaches each of the 4 teammates with probability 0.7: 2.8 copies, give or take.
  EXPECT_NEAR(static_cast<double>(r.delivered) / r.sent, 2.8, 0.15);
}

TEST(TeamMessageSender, AHalfOfTeachingMessagesAtThirtyPercentLossStaysWithinBudgetAndSize)
{
  const HalfResult r = playHalf(600.0, 600, 0.3, 0.3, true, true);
  EXPECT_LE(r.heard, r.budget);
  EXPECT_EQ(r.heardOverBudget, 0);
  EXPECT_GE(r.sent, r.budget * 9 / 10);
  // Ten tiles of one row a message: 24 + 6 + 10 * 9 bytes, within the SPL's 128.
  EXPECT_EQ(r.largest, 120);
  EXPECT_LE(r.largest, static_cast<int>(gc::teamMessageMaxSize));
  // Every copy that arrives teaches its ten tiles (but those of the last frame, which arrive after the half:
  // at most 5 senders x 4 teammates).
  EXPECT_LE(r.tilesTaught, 10 * r.delivered);
  EXPECT_GE(r.tilesTaught, 10 * (r.delivered - 20));
}

TEST(TeamMessageSender, AGameControllerThatMissesMessagesNeverSeesTheBudgetOverspent)
{
  // It hears 70 % of them, so it counts fewer and the robots spend more; what it counts stays within.
  const HalfResult r = playHalf(600.0, 600, 0.3, 0.3, false);
  EXPECT_LE(r.heard, r.budget);
  EXPECT_EQ(r.heardOverBudget, 0);
  EXPECT_GT(r.sent, r.heard);
}

TEST(TeamMessageSender, NothingIsSentWithoutAGameControllerNorWhilePenalized)
{
  std::unique_ptr<Cycle> c = robot(2);
  Blackboard& b = c->blackboard();
  for(int frame = 0; frame < 90; ++frame)
  {
    b.provide<FrameInfo>() = FrameInfo{frame / 30.0, frame};
    c->run();
    EXPECT_FALSE(b.get<TeamMessageOutbox>().send);
  }
  gc::GameControlData d;
  d.state = gc::State::playing;
  d.secsRemaining = 600;
  d.teams[0].teamNumber = 7;
  d.teams[0].messageBudget = 1200;
  d.teams[0].players[1].penalty = gc::Penalty::illegalPosition;
  d.teams[1].teamNumber = 8;
  for(int frame = 90; frame < 180; ++frame)
  {
    b.provide<FrameInfo>() = FrameInfo{frame / 30.0, frame};
    b.provide<GameControllerInbox>().datagrams = {{gc::encode(d), "10.0.0.1"}};
    c->run();
    EXPECT_FALSE(b.get<TeamMessageOutbox>().send);
  }
  d.teams[0].players[1].penalty = gc::Penalty::none;
  b.provide<GameControllerInbox>().datagrams = {{gc::encode(d), "10.0.0.1"}};
  c->run();
  EXPECT_TRUE(b.get<TeamMessageOutbox>().send);
}

TEST(TeamMessageReceiver, ATeammatesMessageArrivesAsItWasSaidAndItsOwnIsSkipped)
{
  std::unique_ptr<Cycle> c = robot(2);
  Blackboard& b = c->blackboard();
  team::TeamMessage m;
  m.playerNumber = 4;
  m.poseValid = true;
  m.x = 1.5f;
  m.y = -0.5f;
  m.rotation = 0.25f;
  m.deviationX = 0.1f;
  m.sideConfidence = 0.9f;
  m.ballSeen = true;
  m.ballX = 0.8f;
  m.ballAge = 0.5f;
  m.role = 2;
  team::TeamMessage own = m;
  own.playerNumber = 2;
  b.provide<FrameInfo>() = FrameInfo{10.0, 300};
  b.provide<TeamMessageInbox>().datagrams = {
      {team::encode(m), "10.0.7.4"}, {team::encode(own), "10.0.7.2"}, {{'T', 'S', 9}, "10.0.7.9"}};
  c->run();
  const Teammates& t = b.get<Teammates>();
  ASSERT_EQ(t.teammates.size(), 1u);
  EXPECT_EQ(t.received, 1);
  EXPECT_EQ(t.rejected, 1);
  const Teammate& four = t.teammates[0];
  EXPECT_EQ(four.number, 4);
  EXPECT_EQ(four.role, Role::striker);
  EXPECT_NEAR(four.pose.translation.x(), 1.5f, 1e-3f);
  EXPECT_NEAR(four.pose.rotation, 0.25f, 1e-4f);
  EXPECT_NEAR(four.deviation.x(), 0.1f, 0.005f);
  EXPECT_NEAR(four.sideConfidence, 0.9f, 0.002f);
  EXPECT_NEAR(four.ballSeenAt, 9.5, 0.005);
  EXPECT_DOUBLE_EQ(four.receivedAt, 10.0);
  // Not heard for more than forgetAfter (10 s): dropped.
  b.provide<TeamMessageInbox>().datagrams.clear();
  b.provide<FrameInfo>() = FrameInfo{20.5, 615};
  c->run();
  EXPECT_TRUE(b.get<Teammates>().teammates.empty());
}

TEST(TeamMessageSender, ARobotUnsureOfItsSideTeachesNothingAndOneSureOfItTeachesItsRingInTurn)
{
  std::unique_ptr<Cycle> c = robot(3, true);
  Blackboard& b = c->blackboard();
  gc::GameControlData d;
  d.state = gc::State::playing;
  d.secsRemaining = 600;
  d.teams[0].teamNumber = 7;
  d.teams[0].messageBudget = 1200;
  d.teams[1].teamNumber = 8;
  std::vector<team::TeamMessage> said;
  for(int frame = 0; frame < 30 * 40; ++frame) // a message every 5 s or so
  {
    b.provide<FrameInfo>() = FrameInfo{frame / 30.0, frame};
    b.provide<GameControllerInbox>().datagrams = {{gc::encode(d), "10.0.0.1"}};
    // Unsure for the first 6 s.
    b.provide<SideConfidence>().confidence = frame < 180 ? 0.94f : 0.99f;
    c->run();
    if(b.get<TeamMessageOutbox>().send)
      said.push_back(*team::decode(b.get<TeamMessageOutbox>().bytes).value);
  }
  ASSERT_GE(said.size(), 6u);
  int taught = 0, next = -1;
  for(const team::TeamMessage& m : said)
  {
    if(m.sideConfidence < 0.95f)
    {
      EXPECT_FALSE(m.background);
      continue;
    }
    ASSERT_TRUE(m.background);
    // Player 3 starts two fifths round the ring (column 40), then run after run of ten.
    EXPECT_EQ(m.background->firstColumn, next < 0 ? 40 : next);
    EXPECT_EQ(m.background->runColumns, 10);
    EXPECT_FLOAT_EQ(m.background->tiles[0].histogram.bins[static_cast<std::size_t>(m.background->firstColumn % 14)],
                    1.f);
    next = (m.background->firstColumn + 10) % 100;
    ++taught;
  }
  EXPECT_GE(taught, 4);
  EXPECT_LT(taught, static_cast<int>(said.size()));
}
