// The datagrams that arrived on the team's port (10000 + team number) since the last cycle,
// oldest first, not yet checked (the robot's own broadcasts among them). Written by the platform.
#pragma once

#include "Representations/Communication/Datagram.h"

namespace tessera
{
struct TeamMessageInbox
{
  std::vector<Datagram> datagrams;
};
TESSERA_REPRESENTATION(TeamMessageInbox, datagrams)
} // namespace tessera
