// The team message to broadcast this cycle (the platform sends `bytes` to the team's port in
// the cycles where `send` is set), and how many this robot has sent.
#pragma once

#include "Framework/Representation.h"

#include <cstdint>
#include <vector>

namespace tessera
{
struct TeamMessageOutbox
{
  std::vector<std::uint8_t> bytes;
  bool send = false;
  int sent = 0;          // messages sent so far, this one included
  double nextSend = 0.0; // FrameInfo time from which the budget allows the next
};
TESSERA_REPRESENTATION(TeamMessageOutbox, bytes, send, sent, nextSend)
} // namespace tessera
