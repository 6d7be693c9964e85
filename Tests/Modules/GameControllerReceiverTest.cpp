// The GameControllerReceiver through a Cycle: GameState and GameControllerStatus from packets
// built with the encoder (whose bytes GameControlDataTest checks against the header), bad
// packets counted and warned of at most every warningInterval, a packet of other teams ignored.
#include "Modules/Infrastructure/GameControllerReceiver/GameControllerReceiver.h"
#include "Framework/Cycle.h"
#include "Libs/Network/GameControlData.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
struct Receiver
{
  Cycle cycle;
  std::vector<std::string> warnings;
  int frames = 0;

  explicit Receiver(int team = 5, int number = 3) : cycle(configFor(team, number), modules())
  {
    for(const ModuleGraph::Node& node : cycle.graph().nodes())
      if(auto* receiver = dynamic_cast<GameControllerReceiver*>(node.module.get()))
        receiver->warn = [this](const std::string& w) { warnings.push_back(w); };
  }
  static Config configFor(int team, int number)
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    GameControllerReceiverParameters p;
    p.teamNumber = team;
    p.playerNumber = number;
    config.setOverride("gameControllerReceiver", nlohmann::json(p));
    return config;
  }
  static ModulesConfig modules()
  {
    return {{"FrameInfo", "GameControllerInbox"},
            {{"GameState", "GameControllerReceiver"}, {"GameControllerStatus", "GameControllerReceiver"}}};
  }
  /** A cycle 1/30 s after the last with these datagrams. */
  void frame(std::vector<std::vector<std::uint8_t>> packets)
  {
    Blackboard& b = cycle.blackboard();
    b.provide<FrameInfo>().time = ++frames / 30.0;
    auto& inbox = b.provide<GameControllerInbox>().datagrams;
    inbox.clear();
    for(auto& p : packets)
      inbox.push_back({std::move(p), "10.0.0.1"});
    cycle.run();
  }
  const GameState& state() { return cycle.blackboard().get<GameState>(); }
  const GameControllerStatus& status() { return cycle.blackboard().get<GameControllerStatus>(); }
};

gc::GameControlData game(gc::State state)
{
  gc::GameControlData d;
  d.playersPerTeam = 5;
  d.state = state;
  d.kickingTeam = 12;
  d.secsRemaining = 300;
  d.secondaryTime = 12;
  d.setPlay = gc::SetPlay::cornerKick;
  d.teams[0].teamNumber = 12;
  d.teams[0].score = 3;
  d.teams[1].teamNumber = 5;
  d.teams[1].score = 1;
  d.teams[1].messageBudget = 777;
  d.teams[1].players[3].penalty = gc::Penalty::playerPushing; // player 4 of team 5
  return d;
}
} // namespace

TEST(GameControllerReceiver, WithoutPacketsTheRobotStaysInInitial)
{
  Receiver r;
  r.frame({});
  EXPECT_EQ(r.state().phase, GamePhase::initial);
  EXPECT_EQ(r.state().team, 5);
  EXPECT_EQ(r.state().number, 3);
  EXPECT_FALSE(r.status().connected);
}

TEST(GameControllerReceiver, TheStateKickOffScoreAndSecondaryStateComeFromThePacket)
{
  Receiver r;
  const std::pair<gc::State, GamePhase> states[] = {
      {gc::State::initial, GamePhase::initial},   {gc::State::ready, GamePhase::ready},
      {gc::State::set, GamePhase::set},           {gc::State::playing, GamePhase::playing},
      {gc::State::finished, GamePhase::finished}, {gc::State::standby, GamePhase::initial}};
  for(const auto& [state, phase] : states)
  {
    r.frame({gc::encode(game(state))});
    EXPECT_EQ(r.state().phase, phase);
    EXPECT_EQ(r.status().standby, state == gc::State::standby);
  }
  EXPECT_FALSE(r.state().ownKickOff); // team 12 kicks
  EXPECT_EQ(r.state().ownScore, 1);   // team 5 is teams[1]
  EXPECT_EQ(r.state().opponentScore, 3);
  EXPECT_DOUBLE_EQ(r.state().secondsRemaining, 300.0);
  EXPECT_FALSE(r.state().penalized);
  EXPECT_EQ(r.status().setPlay, 3);
  EXPECT_EQ(r.status().secondaryTime, 12);
  EXPECT_EQ(r.status().messageBudget, 777);
  EXPECT_EQ(r.status().teammatesPlaying, 4); // of 5, player 4 is penalized
  EXPECT_EQ(r.status().gameController, "10.0.0.1");
  EXPECT_TRUE(r.status().connected);
  EXPECT_EQ(r.status().accepted, 6);
  gc::GameControlData own = game(gc::State::playing);
  own.kickingTeam = 5;
  r.frame({gc::encode(own)});
  EXPECT_TRUE(r.state().ownKickOff);
}

TEST(GameControllerReceiver, ThePenaltyIsThisPlayersOwn)
{
  Receiver four(5, 4);
  four.frame({gc::encode(game(gc::State::playing))});
  EXPECT_TRUE(four.state().penalized);
  EXPECT_EQ(four.status().penalty, 2);
  Receiver other(12, 4); // the same number in the other team is not penalized
  other.frame({gc::encode(game(gc::State::playing))});
  EXPECT_FALSE(other.state().penalized);
  EXPECT_TRUE(other.state().ownKickOff);
}

TEST(GameControllerReceiver, BadPacketsAreIgnoredCountedAndWarnedOfAtMostEveryTenSeconds)
{
  Receiver r;
  r.frame({gc::encode(game(gc::State::playing))});
  std::vector<std::uint8_t> wrongVersion = gc::encode(game(gc::State::ready));
  wrongVersion[4] = 17;
  gc::GameControlData others = game(gc::State::finished);
  others.teams[1].teamNumber = 6;
  // 20.3 s at 30 Hz: each frame a short packet, one of another version and one of other teams.
  for(int i = 0; i < 610; ++i)
    r.frame({{'R', 'G', 'm', 'e'}, wrongVersion, gc::encode(others)});
  EXPECT_EQ(r.state().phase, GamePhase::playing); // none of them changed it
  EXPECT_EQ(r.status().rejected, 1830);
  EXPECT_EQ(r.status().lastRejection, "team 5 does not play in it");
  // The first bad frame (2/30 s) warns, then one each 10 s (302/30, 602/30 s), each of the bad
  // packets since the last: 3, then 300 frames of 3.
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_NE(r.warnings[0].find("ignored 3 bad"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("ignored 900 bad"), std::string::npos) << r.warnings[1];
  EXPECT_NE(r.warnings[2].find("ignored 900 bad"), std::string::npos) << r.warnings[2];
  // Without a good packet for the timeout the GameController counts as gone; the state stays.
  EXPECT_FALSE(r.status().connected);
}

TEST(GameControllerReceiver, OfSeveralPacketsInACycleTheNewestGoodOneCounts)
{
  Receiver r;
  std::vector<std::uint8_t> broken = gc::encode(game(gc::State::finished));
  broken[10] = 9;
  r.frame({gc::encode(game(gc::State::ready)), gc::encode(game(gc::State::set)), broken});
  EXPECT_EQ(r.state().phase, GamePhase::set);
  EXPECT_EQ(r.status().accepted, 2);
  EXPECT_EQ(r.status().rejected, 1);
  EXPECT_EQ(r.status().lastRejection, "state 9 unknown");
}

TEST(GameControllerReceiver, ParametersOutOfRangeNameTheirKey)
{
  GameControllerReceiverParameters p;
  p.playerNumber = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.playerNumber = 21;
  try
  {
    p.validate();
    FAIL();
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("playerNumber"), std::string::npos);
  }
  p = {};
  p.teamNumber = 255;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  EXPECT_NO_THROW(p.validate());
}
