#include "Libs/Network/GameControlData.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace tessera::gc
{
namespace
{
// Little-endian writing and reading, one field at a time (the header's structs are packed:
// every field lies at its natural alignment, so there is no padding to skip).
struct Writer
{
  std::vector<std::uint8_t> bytes;
  void u8(unsigned value) { bytes.push_back(static_cast<std::uint8_t>(value)); }
  void u16(unsigned value)
  {
    u8(value & 0xffu);
    u8((value >> 8) & 0xffu);
  }
  void f32(float value)
  {
    std::uint32_t bits;
    std::memcpy(&bits, &value, 4);
    u16(bits & 0xffffu);
    u16(bits >> 16);
  }
  void text(const char* four) { bytes.insert(bytes.end(), four, four + 4); }
};

struct Reader
{
  const std::uint8_t* bytes;
  std::size_t offset = 0;
  unsigned u8() { return bytes[offset++]; }
  unsigned u16()
  {
    const unsigned low = u8();
    return low | (u8() << 8);
  }
  std::int16_t i16() { return static_cast<std::int16_t>(static_cast<std::uint16_t>(u16())); }
  float f32()
  {
    const std::uint32_t low = u16();
    const std::uint32_t bits = low | (static_cast<std::uint32_t>(u16()) << 16);
    float value;
    std::memcpy(&value, &bits, 4);
    return value;
  }
};

bool knownPenalty(unsigned code)
{
  return code <= 11 || code == 14 || code == 15;
}

// Beyond an hour either way no clock of a game reads (a half is 10 min, a timeout 5 min).
constexpr int maxClock = 3600;

template <typename T> Decoded<T> reject(const std::string& why)
{
  return Decoded<T>{std::nullopt, why};
}
} // namespace

const TeamInfo* GameControlData::team(int teamNumber) const
{
  for(const TeamInfo& t : teams)
    if(t.teamNumber == teamNumber)
      return &t;
  return nullptr;
}

std::vector<std::uint8_t> encode(const GameControlData& data)
{
  Writer w;
  w.text("RGme");
  w.u8(dataVersion);
  w.u8(data.packetNumber);
  w.u8(data.playersPerTeam);
  w.u8(data.competitionPhase);
  w.u8(data.competitionType);
  w.u8(static_cast<unsigned>(data.gamePhase));
  w.u8(static_cast<unsigned>(data.state));
  w.u8(static_cast<unsigned>(data.setPlay));
  w.u8(data.firstHalf ? 1 : 0);
  w.u8(data.kickingTeam);
  w.u16(static_cast<std::uint16_t>(data.secsRemaining));
  w.u16(static_cast<std::uint16_t>(data.secondaryTime));
  for(const TeamInfo& team : data.teams)
  {
    w.u8(team.teamNumber);
    w.u8(team.fieldPlayerColour);
    w.u8(team.goalkeeperColour);
    w.u8(team.goalkeeper);
    w.u8(team.score);
    w.u8(team.penaltyShot);
    w.u16(team.singleShots);
    w.u16(team.messageBudget);
    for(const RobotInfo& player : team.players)
    {
      w.u8(static_cast<unsigned>(player.penalty));
      w.u8(player.secsTillUnpenalised);
    }
  }
  return w.bytes;
}

std::vector<std::uint8_t> encode(const GameControlReturnData& data)
{
  Writer w;
  w.text("RGrt");
  w.u8(returnVersion);
  w.u8(data.playerNum);
  w.u8(data.teamNum);
  w.u8(data.fallen ? 1 : 0);
  for(float value : data.pose)
    w.f32(value);
  w.f32(data.ballAge);
  for(float value : data.ball)
    w.f32(value);
  return w.bytes;
}

Decoded<GameControlData> decodeGameControlData(const std::uint8_t* bytes, std::size_t size)
{
  using D = GameControlData;
  if(size != dataSize)
    return reject<D>("size " + std::to_string(size) + " bytes, not " + std::to_string(dataSize));
  if(std::memcmp(bytes, "RGme", 4) != 0)
    return reject<D>("header is not RGme");
  Reader r{bytes, 4};
  if(const unsigned version = r.u8(); version != dataVersion)
    return reject<D>("version " + std::to_string(version) + ", not " + std::to_string(dataVersion));
  D d;
  d.packetNumber = static_cast<std::uint8_t>(r.u8());
  d.playersPerTeam = static_cast<std::uint8_t>(r.u8());
  if(d.playersPerTeam < 1 || d.playersPerTeam > maxPlayers)
    return reject<D>("playersPerTeam " + std::to_string(d.playersPerTeam) + " outside 1..20");
  d.competitionPhase = static_cast<std::uint8_t>(r.u8());
  d.competitionType = static_cast<std::uint8_t>(r.u8());
  const unsigned gamePhase = r.u8(), state = r.u8(), setPlay = r.u8(), firstHalf = r.u8();
  if(d.competitionPhase > 1)
    return reject<D>("competitionPhase " + std::to_string(d.competitionPhase) + " unknown");
  if(d.competitionType > 1)
    return reject<D>("competitionType " + std::to_string(d.competitionType) + " unknown");
  if(gamePhase > 3)
    return reject<D>("gamePhase " + std::to_string(gamePhase) + " unknown");
  if(state > 5)
    return reject<D>("state " + std::to_string(state) + " unknown");
  if(setPlay > 5)
    return reject<D>("setPlay " + std::to_string(setPlay) + " unknown");
  if(firstHalf > 1)
    return reject<D>("firstHalf " + std::to_string(firstHalf) + " is not 0 or 1");
  d.gamePhase = static_cast<GamePhase>(gamePhase);
  d.state = static_cast<State>(state);
  d.setPlay = static_cast<SetPlay>(setPlay);
  d.firstHalf = firstHalf == 1;
  d.kickingTeam = static_cast<std::uint8_t>(r.u8());
  d.secsRemaining = r.i16();
  d.secondaryTime = r.i16();
  if(std::abs(d.secsRemaining) > maxClock)
    return reject<D>("secsRemaining " + std::to_string(d.secsRemaining) + " beyond an hour");
  if(std::abs(d.secondaryTime) > maxClock)
    return reject<D>("secondaryTime " + std::to_string(d.secondaryTime) + " beyond an hour");
  for(std::size_t t = 0; t < 2; ++t)
  {
    TeamInfo& team = d.teams[t];
    const std::string which = "teams[" + std::to_string(t) + "].";
    team.teamNumber = static_cast<std::uint8_t>(r.u8());
    team.fieldPlayerColour = static_cast<std::uint8_t>(r.u8());
    team.goalkeeperColour = static_cast<std::uint8_t>(r.u8());
    team.goalkeeper = static_cast<std::uint8_t>(r.u8());
    team.score = static_cast<std::uint8_t>(r.u8());
    team.penaltyShot = static_cast<std::uint8_t>(r.u8());
    team.singleShots = static_cast<std::uint16_t>(r.u16());
    team.messageBudget = static_cast<std::uint16_t>(r.u16());
    if(team.fieldPlayerColour > maxColour || team.goalkeeperColour > maxColour)
      return reject<D>(which + "colour " + std::to_string(std::max(team.fieldPlayerColour, team.goalkeeperColour)) +
                       " unknown");
    // 0: no goalkeeper (the GameController sends 0 when none is chosen).
    if(team.goalkeeper > maxPlayers)
      return reject<D>(which + "goalkeeper " + std::to_string(team.goalkeeper) + " outside 0..20");
    for(std::size_t p = 0; p < team.players.size(); ++p)
    {
      const unsigned penalty = r.u8();
      if(!knownPenalty(penalty))
        return reject<D>(which + "players[" + std::to_string(p) + "].penalty " + std::to_string(penalty) + " unknown");
      team.players[p].penalty = static_cast<Penalty>(penalty);
      team.players[p].secsTillUnpenalised = static_cast<std::uint8_t>(r.u8());
    }
  }
  if(d.teams[0].teamNumber == d.teams[1].teamNumber)
    return reject<D>("both teams have team number " + std::to_string(d.teams[0].teamNumber));
  if(d.kickingTeam != kickingTeamNone && !d.team(d.kickingTeam))
    return reject<D>("kickingTeam " + std::to_string(d.kickingTeam) + " is neither team");
  return Decoded<D>{d, ""};
}

Decoded<GameControlReturnData> decodeReturnData(const std::uint8_t* bytes, std::size_t size)
{
  using D = GameControlReturnData;
  if(size != returnSize)
    return reject<D>("size " + std::to_string(size) + " bytes, not " + std::to_string(returnSize));
  if(std::memcmp(bytes, "RGrt", 4) != 0)
    return reject<D>("header is not RGrt");
  Reader r{bytes, 4};
  if(const unsigned version = r.u8(); version != returnVersion)
    return reject<D>("version " + std::to_string(version) + ", not " + std::to_string(returnVersion));
  D d;
  d.playerNum = static_cast<std::uint8_t>(r.u8());
  d.teamNum = static_cast<std::uint8_t>(r.u8());
  const unsigned fallen = r.u8();
  if(d.playerNum < 1 || d.playerNum > maxPlayers)
    return reject<D>("playerNum " + std::to_string(d.playerNum) + " outside 1..20");
  if(fallen > 1)
    return reject<D>("fallen " + std::to_string(fallen) + " is not 0 or 1");
  d.fallen = fallen == 1;
  for(float& value : d.pose)
    value = r.f32();
  d.ballAge = r.f32();
  for(float& value : d.ball)
    value = r.f32();
  for(float value : {d.pose[0], d.pose[1], d.pose[2], d.ballAge, d.ball[0], d.ball[1]})
    if(!std::isfinite(value))
      return reject<D>("pose, ballAge or ball is not a finite number");
  return Decoded<D>{d, ""};
}
} // namespace tessera::gc
