// The robot's status packet for the GameController (RoboCupGameControlReturnData): the
// platform sends `bytes` to `destination`, port 3939, in the cycles where `send` is set.
#pragma once

#include "Framework/Representation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tessera
{
struct GameControllerReturnPacket
{
  std::vector<std::uint8_t> bytes;
  std::string destination; // the GameController's address: the sender of the last packet accepted
  bool send = false;
};
TESSERA_REPRESENTATION(GameControllerReturnPacket, bytes, destination, send)
} // namespace tessera
