// The GameController's packets against bytes built by hand from the public header
// (RoboCup-SPL/GameController3, game_controller_msgs/headers/RoboCupGameControlData.h:
// RoboCupGameControlData version 18, RoboCupGameControlReturnData version 4). The offsets
// below are worked out from the header's field order and sizes (all fields at their natural
// alignment, so no padding), not from the encoder:
//
// RoboCupGameControlData (118 bytes)      TeamInfo (50 bytes; teams[0] at 18, teams[1] at 68)
//    0 char header[4] "RGme"                +0 uint8 teamNumber
//    4 uint8 version (18)                   +1 uint8 fieldPlayerColour
//    5 uint8 packetNumber                   +2 uint8 goalkeeperColour
//    6 uint8 playersPerTeam                 +3 uint8 goalkeeper
//    7 uint8 competitionPhase               +4 uint8 score
//    8 uint8 competitionType                +5 uint8 penaltyShot
//    9 uint8 gamePhase                      +6 uint16 singleShots
//   10 uint8 state                          +8 uint16 messageBudget
//   11 uint8 setPlay                       +10 RobotInfo players[20]: +10+2p penalty, +11+2p secsTillUnpenalised
//   12 uint8 firstHalf
//   13 uint8 kickingTeam
//   14 int16 secsRemaining
//   16 int16 secondaryTime
//   18 TeamInfo teams[2]
//
// RoboCupGameControlReturnData (32 bytes): 0 "RGrt", 4 version (4), 5 playerNum, 6 teamNum,
// 7 fallen, 8 float pose[3], 20 float ballAge, 24 float ball[2]. Little-endian throughout.
#include "Libs/Network/GameControlData.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tessera;

namespace
{
constexpr std::size_t team0 = 18, team1 = 68;

void put16(std::vector<std::uint8_t>& b, std::size_t at, unsigned value)
{
  b[at] = static_cast<std::uint8_t>(value & 0xff);
  b[at + 1] = static_cast<std::uint8_t>(value >> 8);
}

/** A PLAYING packet of team 5 (blue, keeper 1) against team 12 (red), written byte by byte. */
std::vector<std::uint8_t> handBuiltPacket()
{
  std::vector<std::uint8_t> b(118, 0);
  b[0] = 'R', b[1] = 'G', b[2] = 'm', b[3] = 'e';
  b[4] = 18;
  b[5] = 201;           // packetNumber
  b[6] = 7;             // playersPerTeam
  b[7] = 1;             // playoff
  b[8] = 0;             // normal competition
  b[9] = 0;             // GAME_PHASE_NORMAL
  b[10] = 3;            // STATE_PLAYING
  b[11] = 4;            // SET_PLAY_KICK_IN
  b[12] = 1;            // first half
  b[13] = 12;           // kicking team
  put16(b, 14, 431);    // secsRemaining: 0x01AF
  put16(b, 16, 0xFFF6); // secondaryTime: -10
  b[team0 + 0] = 5;
  b[team0 + 1] = 0; // TEAM_BLUE
  b[team0 + 2] = 3; // TEAM_BLACK
  b[team0 + 3] = 1;
  b[team0 + 4] = 2;
  b[team0 + 5] = 0;
  put16(b, team0 + 6, 0);
  put16(b, team0 + 8, 1033);  // messageBudget 0x0409
  b[team0 + 10 + 2 * 2] = 6;  // player 3: PENALTY_SPL_LEAVING_THE_FIELD ...
  b[team0 + 11 + 2 * 2] = 27; // ... 27 s to go
  b[team1 + 0] = 12;
  b[team1 + 1] = 1; // TEAM_RED
  b[team1 + 2] = 4; // TEAM_WHITE
  b[team1 + 3] = 2;
  b[team1 + 4] = 1;
  put16(b, team1 + 8, 987);
  b[team1 + 10 + 2 * 6] = 14; // player 7: substitute
  return b;
}

gc::GameControlData expectedPacket()
{
  gc::GameControlData d;
  d.packetNumber = 201;
  d.playersPerTeam = 7;
  d.competitionPhase = 1;
  d.state = gc::State::playing;
  d.setPlay = gc::SetPlay::kickIn;
  d.firstHalf = true;
  d.kickingTeam = 12;
  d.secsRemaining = 431;
  d.secondaryTime = -10;
  d.teams[0].teamNumber = 5;
  d.teams[0].goalkeeperColour = 3;
  d.teams[0].goalkeeper = 1;
  d.teams[0].score = 2;
  d.teams[0].messageBudget = 1033;
  d.teams[0].players[2] = {gc::Penalty::leavingTheField, 27};
  d.teams[1].teamNumber = 12;
  d.teams[1].fieldPlayerColour = 1;
  d.teams[1].goalkeeperColour = 4;
  d.teams[1].goalkeeper = 2;
  d.teams[1].score = 1;
  d.teams[1].messageBudget = 987;
  d.teams[1].players[6].penalty = gc::Penalty::substitute;
  return d;
}

void expectSameBytes(const std::vector<std::uint8_t>& actual, const std::vector<std::uint8_t>& expected)
{
  ASSERT_EQ(actual.size(), expected.size());
  for(std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(static_cast<int>(actual[i]), static_cast<int>(expected[i])) << "at offset " << i;
}

std::string rejection(std::vector<std::uint8_t> bytes)
{
  const auto decoded = gc::decodeGameControlData(bytes);
  EXPECT_FALSE(decoded.value.has_value());
  return decoded.error;
}
} // namespace

TEST(GameControlData, TheHeadersSizesAndPortsAreThoseOfVersion18)
{
  EXPECT_EQ(gc::dataSize, 118u);
  EXPECT_EQ(gc::returnSize, 32u);
  EXPECT_EQ(gc::dataPort, 3838);
  EXPECT_EQ(gc::returnPort, 3939);
  EXPECT_EQ(gc::encode(gc::GameControlData{}).size(), 118u);
  EXPECT_EQ(gc::encode(gc::GameControlReturnData{}).size(), 32u);
}

TEST(GameControlData, EncodingWritesEveryFieldAtTheHeadersOffset)
{
  expectSameBytes(gc::encode(expectedPacket()), handBuiltPacket());
}

TEST(GameControlData, DecodingReadsEveryFieldFromTheHeadersOffset)
{
  const auto decoded = gc::decodeGameControlData(handBuiltPacket());
  ASSERT_TRUE(decoded.value) << decoded.error;
  const gc::GameControlData& d = *decoded.value;
  EXPECT_EQ(d.packetNumber, 201);
  EXPECT_EQ(d.playersPerTeam, 7);
  EXPECT_EQ(d.competitionPhase, 1);
  EXPECT_EQ(d.state, gc::State::playing);
  EXPECT_EQ(d.setPlay, gc::SetPlay::kickIn);
  EXPECT_TRUE(d.firstHalf);
  EXPECT_EQ(d.kickingTeam, 12);
  EXPECT_EQ(d.secsRemaining, 431);
  EXPECT_EQ(d.secondaryTime, -10);
  EXPECT_EQ(d.teams[0].teamNumber, 5);
  EXPECT_EQ(d.teams[0].goalkeeperColour, 3);
  EXPECT_EQ(d.teams[0].score, 2);
  EXPECT_EQ(d.teams[0].messageBudget, 1033);
  EXPECT_EQ(d.teams[0].players[2].penalty, gc::Penalty::leavingTheField);
  EXPECT_EQ(d.teams[0].players[2].secsTillUnpenalised, 27);
  EXPECT_EQ(d.teams[1].teamNumber, 12);
  EXPECT_EQ(d.teams[1].fieldPlayerColour, 1);
  EXPECT_EQ(d.teams[1].goalkeeper, 2);
  EXPECT_EQ(d.teams[1].messageBudget, 987);
  EXPECT_EQ(d.teams[1].players[6].penalty, gc::Penalty::substitute);
  ASSERT_NE(d.team(12), nullptr);
  EXPECT_EQ(d.team(12)->score, 1);
  EXPECT_EQ(d.team(6), nullptr);
}

TEST(GameControlData, EveryStateSetPlayAndGamePhaseSitsInItsByte)
{
  for(unsigned state = 0; state <= 5; ++state) // INITIAL, READY, SET, PLAYING, FINISHED, STANDBY
  {
    std::vector<std::uint8_t> bytes = handBuiltPacket();
    bytes[10] = static_cast<std::uint8_t>(state);
    gc::GameControlData d = expectedPacket();
    d.state = static_cast<gc::State>(state);
    expectSameBytes(gc::encode(d), bytes);
    const auto decoded = gc::decodeGameControlData(bytes);
    ASSERT_TRUE(decoded.value) << decoded.error;
    EXPECT_EQ(static_cast<unsigned>(decoded.value->state), state);
  }
  for(unsigned setPlay = 0; setPlay <= 5; ++setPlay) // none, goal kick, pushing free kick, corner, kick-in, penalty
  {
    std::vector<std::uint8_t> bytes = handBuiltPacket();
    bytes[11] = static_cast<std::uint8_t>(setPlay);
    gc::GameControlData d = expectedPacket();
    d.setPlay = static_cast<gc::SetPlay>(setPlay);
    expectSameBytes(gc::encode(d), bytes);
    EXPECT_EQ(static_cast<unsigned>(gc::decodeGameControlData(bytes).value->setPlay), setPlay);
  }
  for(unsigned phase = 0; phase <= 3; ++phase) // normal, penalty shoot-out, overtime, timeout
  {
    std::vector<std::uint8_t> bytes = handBuiltPacket();
    bytes[9] = static_cast<std::uint8_t>(phase);
    gc::GameControlData d = expectedPacket();
    d.gamePhase = static_cast<gc::GamePhase>(phase);
    expectSameBytes(gc::encode(d), bytes);
    EXPECT_EQ(static_cast<unsigned>(gc::decodeGameControlData(bytes).value->gamePhase), phase);
  }
}

TEST(GameControlData, EveryPenaltyOfTheHeaderSitsInItsPlayersByte)
{
  for(unsigned penalty : {0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 10u, 11u, 14u, 15u})
    for(std::size_t team : {0u, 1u})
    {
      const std::size_t player = 19; // the last of MAX_NUM_PLAYERS
      std::vector<std::uint8_t> bytes = handBuiltPacket();
      bytes[(team == 0 ? team0 : team1) + 10 + 2 * player] = static_cast<std::uint8_t>(penalty);
      bytes[(team == 0 ? team0 : team1) + 11 + 2 * player] = 255;
      gc::GameControlData d = expectedPacket();
      d.teams[team].players[player] = {static_cast<gc::Penalty>(penalty), 255};
      expectSameBytes(gc::encode(d), bytes);
      const auto decoded = gc::decodeGameControlData(bytes);
      ASSERT_TRUE(decoded.value) << decoded.error;
      EXPECT_EQ(static_cast<unsigned>(decoded.value->teams[team].players[player].penalty), penalty);
      EXPECT_EQ(decoded.value->teams[team].players[player].secsTillUnpenalised, 255);
    }
}

TEST(GameControlData, ShortLongOrForeignPacketsAreRejectedWithTheReason)
{
  std::vector<std::uint8_t> bytes = handBuiltPacket();
  EXPECT_EQ(rejection(std::vector<std::uint8_t>(bytes.begin(), bytes.end() - 1)), "size 117 bytes, not 118");
  bytes.push_back(0);
  EXPECT_EQ(rejection(bytes), "size 119 bytes, not 118");
  EXPECT_EQ(rejection({}), "size 0 bytes, not 118");
  bytes = handBuiltPacket();
  bytes[3] = 't'; // "RGmt"
  EXPECT_EQ(rejection(bytes), "header is not RGme");
  for(std::uint8_t version : {17, 19, 0})
  {
    bytes = handBuiltPacket();
    bytes[4] = version;
    EXPECT_EQ(rejection(bytes), "version " + std::to_string(version) + ", not 18");
  }
  // The return packet is no data packet.
  EXPECT_NE(rejection(gc::encode(gc::GameControlReturnData{})), "");
}

TEST(GameControlData, AbsurdValuesAreRejectedNamingTheField)
{
  auto with = [](std::size_t at, std::uint8_t value)
  {
    std::vector<std::uint8_t> bytes = handBuiltPacket();
    bytes[at] = value;
    return bytes;
  };
  EXPECT_EQ(rejection(with(6, 0)), "playersPerTeam 0 outside 1..20");
  EXPECT_EQ(rejection(with(6, 21)), "playersPerTeam 21 outside 1..20");
  EXPECT_EQ(rejection(with(7, 2)), "competitionPhase 2 unknown");
  EXPECT_EQ(rejection(with(8, 2)), "competitionType 2 unknown");
  EXPECT_EQ(rejection(with(9, 4)), "gamePhase 4 unknown");
  EXPECT_EQ(rejection(with(10, 6)), "state 6 unknown");
  EXPECT_EQ(rejection(with(11, 6)), "setPlay 6 unknown");
  EXPECT_EQ(rejection(with(12, 2)), "firstHalf 2 is not 0 or 1");
  EXPECT_EQ(rejection(with(13, 7)), "kickingTeam 7 is neither team");
  EXPECT_EQ(rejection(with(team0 + 1, 10)), "teams[0].colour 10 unknown");
  EXPECT_EQ(rejection(with(team1 + 2, 200)), "teams[1].colour 200 unknown");
  EXPECT_EQ(rejection(with(team0 + 3, 21)), "teams[0].goalkeeper 21 outside 0..20");
  EXPECT_EQ(rejection(with(team1 + 10 + 2 * 4, 12)), "teams[1].players[4].penalty 12 unknown");
  EXPECT_EQ(rejection(with(team0 + 10, 13)), "teams[0].players[0].penalty 13 unknown");
  EXPECT_EQ(rejection(with(team1, 5)), "both teams have team number 5");
  std::vector<std::uint8_t> bytes = handBuiltPacket();
  put16(bytes, 14, 3601);
  EXPECT_EQ(rejection(bytes), "secsRemaining 3601 beyond an hour");
  bytes = handBuiltPacket();
  put16(bytes, 16, 0x8000); // -32768
  EXPECT_EQ(rejection(bytes), "secondaryTime -32768 beyond an hour");
  // The edges are no absurdity: no goalkeeper (0), no kicking team (255), a clock at -1 h.
  for(auto [at, value] : {std::pair<std::size_t, std::uint8_t>{team0 + 3, 0}, {13, 255}})
    EXPECT_TRUE(gc::decodeGameControlData(with(at, value)).value) << "offset " << at;
  bytes = handBuiltPacket();
  put16(bytes, 14, static_cast<unsigned>(static_cast<std::uint16_t>(-3600)));
  EXPECT_TRUE(gc::decodeGameControlData(bytes).value);
}

TEST(GameControlReturnData, EncodingWritesEveryFieldAtTheHeadersOffset)
{
  gc::GameControlReturnData r;
  r.playerNum = 3;
  r.teamNum = 5;
  r.fallen = true;
  r.pose = {1000.f, -2000.f, 0.5f};
  r.ballAge = 1.5f;
  r.ball = {-1.f, 0.f};
  // IEEE 754 single precision by hand: 1000 = 0x447A0000, -2000 = 0xC4FA0000, 0.5 = 0x3F000000,
  // 1.5 = 0x3FC00000, -1 = 0xBF800000; little-endian, lowest byte first.
  const std::vector<std::uint8_t> expected = {'R',  'G',  'r', 't',  4,    3,    5, 1, 0x00, 0x00, 0x7A,
                                              0x44, 0,    0,   0xFA, 0xC4, 0,    0, 0, 0x3F, 0,    0,
                                              0xC0, 0x3F, 0,   0,    0x80, 0xBF, 0, 0, 0,    0};
  expectSameBytes(gc::encode(r), expected);
  const auto decoded = gc::decodeReturnData(expected);
  ASSERT_TRUE(decoded.value) << decoded.error;
  EXPECT_EQ(decoded.value->playerNum, 3);
  EXPECT_EQ(decoded.value->teamNum, 5);
  EXPECT_TRUE(decoded.value->fallen);
  EXPECT_EQ(decoded.value->pose[1], -2000.f);
  EXPECT_EQ(decoded.value->pose[2], 0.5f);
  EXPECT_EQ(decoded.value->ballAge, 1.5f);
  EXPECT_EQ(decoded.value->ball[0], -1.f);
}

TEST(GameControlReturnData, MalformedReturnPacketsAreRejected)
{
  gc::GameControlReturnData r;
  r.playerNum = 2;
  const std::vector<std::uint8_t> good = gc::encode(r);
  ASSERT_TRUE(gc::decodeReturnData(good).value);
  auto error = [](std::vector<std::uint8_t> bytes) { return gc::decodeReturnData(bytes).error; };
  EXPECT_EQ(error(std::vector<std::uint8_t>(good.begin(), good.end() - 1)), "size 31 bytes, not 32");
  auto with = [&](std::size_t at, std::uint8_t value)
  {
    std::vector<std::uint8_t> bytes = good;
    bytes[at] = value;
    return bytes;
  };
  EXPECT_EQ(error(with(0, 'X')), "header is not RGrt");
  EXPECT_EQ(error(with(4, 3)), "version 3, not 4");
  EXPECT_EQ(error(with(5, 0)), "playerNum 0 outside 1..20");
  EXPECT_EQ(error(with(5, 21)), "playerNum 21 outside 1..20");
  EXPECT_EQ(error(with(7, 2)), "fallen 2 is not 0 or 1");
  std::vector<std::uint8_t> nan = good; // pose[1] = quiet NaN 0x7FC00000
  nan[12] = 0, nan[13] = 0, nan[14] = 0xC0, nan[15] = 0x7F;
  EXPECT_EQ(error(nan), "pose, ballAge or ball is not a finite number");
}
