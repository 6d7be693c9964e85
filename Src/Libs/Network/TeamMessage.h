// Tessera's team message: what a robot tells its teammates, in 24 bytes (the SPL allows 128
// of payload, broadcast on UDP port 10000 + team number; RoboCup-SPL/GameController3's
// TEAM_MESSAGE_MAX_SIZE and TEAM_MESSAGE_PORT_BASE), and in version 2 optionally a run of the
// sender's background ring after them (Libs/Network/SharedTiles.h: 6 + 9 bytes a tile, so 24 +
// 6 + 9 n <= 128 allows n <= 10 tiles). Versioned: a receiver rejects any other magic, version
// or size rather than guess; version 1 (the same 24 bytes, never a block) is still read.
// Little-endian, fields quantized:
//
//   offset size  field
//    0     2     magic "TS"
//    2     1     version (2; 1 is read too)
//    3     1     player number, 1..20
//    4     1     flags: bit 0 pose valid, bit 1 ball seen, bit 2 fallen, bit 3 background block
//                follows (version 2 only); others 0
//    5     1     role: 0 none, 1 keeper, 2 striker, 3 defender, 4 supporter
//    6     2     pose x, int16 mm, own field frame (saturated at +-32.767 m)
//    8     2     pose y, int16 mm
//   10     2     pose rotation, int16 in 1e-4 rad, within +-31416
//   12     1     pose deviation along x, uint8 cm (saturated at 2.55 m)
//   13     1     pose deviation along y, uint8 cm
//   14     1     rotation deviation, uint8 in 0.01 rad (saturated at 2.55 rad)
//   15     1     side confidence, uint8: 0..255 for 0..1
//   16     2     ball x, int16 mm, robot frame
//   18     2     ball y, int16 mm, robot frame
//   20     2     ball age, uint16 in 10 ms (65535: never seen or older than 655 s)
//   22     2     sequence number, uint16, one more each message the robot sends (wraps)
//   24     ...   with flag bit 3: the background block (SharedTiles.h), to the end of the message
#pragma once

#include "Libs/Network/GameControlData.h"
#include "Libs/Network/SharedTiles.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tessera::team
{
constexpr int version = 2;
constexpr std::size_t size = 24; // without a background block
/** The most bytes a background block may take: the SPL's payload less the 24. */
constexpr std::size_t maxBlockSize = gc::teamMessageMaxSize - size;
constexpr int maxRole = 4;
constexpr float neverSeen = -1.f;

struct TeamMessage
{
  int playerNumber = 1;
  bool poseValid = false;
  bool ballSeen = false;
  bool fallen = false;
  int role = 0;
  float x = 0.f, y = 0.f, rotation = 0.f;                            // m, m, rad
  float deviationX = 0.f, deviationY = 0.f, deviationRotation = 0.f; // m, m, rad (one standard deviation)
  float sideConfidence = 0.5f;                                       // 0..1
  float ballX = 0.f, ballY = 0.f;                                    // m, robot frame
  float ballAge = neverSeen;                                         // s; negative: never seen
  std::uint16_t sequence = 0;
  std::optional<SharedTilesBlock> background; // a run of the sender's ring, if it teaches
};

/** The message's bytes (version 2); values beyond a field's range are saturated (see the layout). */
std::vector<std::uint8_t> encode(const TeamMessage& message);
/** The message, or why these bytes are none (size, magic, version, player, role, flags, rotation, block). */
gc::Decoded<TeamMessage> decode(const std::uint8_t* bytes, std::size_t size);
inline gc::Decoded<TeamMessage> decode(const std::vector<std::uint8_t>& bytes)
{
  return decode(bytes.data(), bytes.size());
}
} // namespace tessera::team
