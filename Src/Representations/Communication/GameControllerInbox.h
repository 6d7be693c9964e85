// The datagrams that arrived on the GameController's port (3838) since the last cycle, oldest
// first, not yet checked. Written by the platform (the NAO's socket, the simulator's referee).
#pragma once

#include "Representations/Communication/Datagram.h"

namespace tessera
{
struct GameControllerInbox
{
  std::vector<Datagram> datagrams;
};
TESSERA_REPRESENTATION(GameControllerInbox, datagrams)
} // namespace tessera
