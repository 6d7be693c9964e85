// The SPL GameController's two UDP packets, as RoboCup-SPL/GameController3 defines them in
// game_controller_msgs/headers/RoboCupGameControlData.h (checked 2026-12-22, repository
// head of 2026-03-19): RoboCupGameControlData version 18 ("RGme", 118 bytes, sent by the
// GameController to port 3838) and RoboCupGameControlReturnData version 4 ("RGrt", 32 bytes,
// sent by each robot to the GameController's port 3939 at 0.5 to 2 Hz). Both are packed
// little-endian, as the GameController writes them; the encoder and decoder here write and
// read them byte by byte, so they work whatever the host's byte order or struct padding.
// The decoder is strict: a packet of another size, header or version, or with a value the
// header does not define (a state, set play, penalty, colour, player number) is rejected with
// a reason, never half read.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tessera::gc
{
constexpr int dataPort = 3838;
constexpr int returnPort = 3939;
constexpr int teamMessagePortBase = 10000; // a team broadcasts on 10000 + its team number
constexpr std::size_t teamMessageMaxSize = 128;
constexpr int dataVersion = 18;
constexpr int returnVersion = 4;
constexpr std::size_t dataSize = 118;
constexpr std::size_t returnSize = 32;
constexpr int maxPlayers = 20; // MAX_NUM_PLAYERS
constexpr int kickingTeamNone = 255;
constexpr int maxColour = 9; // TEAM_BLUE 0 .. TEAM_GRAY 9

enum class State : std::uint8_t
{
  initial = 0,
  ready = 1,
  set = 2,
  playing = 3,
  finished = 4,
  standby = 5
};
enum class SetPlay : std::uint8_t
{
  none = 0,
  goalKick = 1,
  pushingFreeKick = 2,
  cornerKick = 3,
  kickIn = 4,
  penaltyKick = 5
};
enum class GamePhase : std::uint8_t
{
  normal = 0,
  penaltyShoot = 1,
  overtime = 2,
  timeout = 3
};
// PENALTY_*: 0 none, 1..11 the SPL's, 14 substitute, 15 manual.
enum class Penalty : std::uint8_t
{
  none = 0,
  illegalBallContact = 1,
  playerPushing = 2,
  illegalMotionInSet = 3,
  inactivePlayer = 4,
  illegalPosition = 5,
  leavingTheField = 6,
  requestForPickup = 7,
  localGameStuck = 8,
  illegalPositionInSet = 9,
  playerStance = 10,
  illegalMotionInStandby = 11,
  substitute = 14,
  manual = 15
};

struct RobotInfo
{
  Penalty penalty = Penalty::none;
  std::uint8_t secsTillUnpenalised = 0;
};

struct TeamInfo
{
  std::uint8_t teamNumber = 0;
  std::uint8_t fieldPlayerColour = 0;
  std::uint8_t goalkeeperColour = 0;
  std::uint8_t goalkeeper = 1; // player number, 1..20
  std::uint8_t score = 0;
  std::uint8_t penaltyShot = 0;
  std::uint16_t singleShots = 0;
  std::uint16_t messageBudget = 0; // team messages left for the rest of the game
  std::array<RobotInfo, maxPlayers> players{};
};

struct GameControlData
{
  std::uint8_t packetNumber = 0;
  std::uint8_t playersPerTeam = 5;
  std::uint8_t competitionPhase = 0; // 0 round robin, 1 playoff
  std::uint8_t competitionType = 0;  // 0 normal, 1 most passes
  GamePhase gamePhase = GamePhase::normal;
  State state = State::initial;
  SetPlay setPlay = SetPlay::none;
  bool firstHalf = true;
  std::uint8_t kickingTeam = kickingTeamNone; // a team number, or 255
  std::int16_t secsRemaining = 0;
  std::int16_t secondaryTime = 0;
  std::array<TeamInfo, 2> teams{};

  /** The team of `teamNumber` (nullptr if neither plays). */
  const TeamInfo* team(int teamNumber) const;
};

struct GameControlReturnData
{
  std::uint8_t playerNum = 0; // 1..20
  std::uint8_t teamNum = 0;
  bool fallen = false;
  std::array<float, 3> pose{}; // x, y (mm), theta (rad); own field frame
  float ballAge = -1.f;        // s since the ball was seen; -1: never
  std::array<float, 2> ball{}; // mm, robot frame
};

/** A decoded packet, or why there is none. */
template <typename T> struct Decoded
{
  std::optional<T> value;
  std::string error; // empty when value is set
};

std::vector<std::uint8_t> encode(const GameControlData& data);
std::vector<std::uint8_t> encode(const GameControlReturnData& data);
Decoded<GameControlData> decodeGameControlData(const std::uint8_t* bytes, std::size_t size);
Decoded<GameControlReturnData> decodeReturnData(const std::uint8_t* bytes, std::size_t size);
inline Decoded<GameControlData> decodeGameControlData(const std::vector<std::uint8_t>& bytes)
{
  return decodeGameControlData(bytes.data(), bytes.size());
}
inline Decoded<GameControlReturnData> decodeReturnData(const std::vector<std::uint8_t>& bytes)
{
  return decodeReturnData(bytes.data(), bytes.size());
}
} // namespace tessera::gc
