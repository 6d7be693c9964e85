// One UDP datagram as the network delivered it: its bytes and who sent it.
#pragma once

#include "Framework/Representation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tessera
{
struct Datagram
{
  std::vector<std::uint8_t> bytes;
  std::string sender; // IPv4 address ("192.168.1.2"); "simulator" in a simulated match
};
TESSERA_SERIALIZE(Datagram, bytes, sender)
} // namespace tessera
