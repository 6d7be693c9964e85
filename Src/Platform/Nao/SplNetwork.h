// The robot's SPL network: it hears the GameController on UDP 3838 and its team on
// 10000 + team number, and before each cycle writes what arrived into GameControllerInbox and
// TeamMessageInbox; after the cycle it sends the GameControllerReturnPacket to the
// GameController's port 3939 and broadcasts the TeamMessageOutbox, each when the modules ask
// for it (they keep the rates and the budget). A team message over the SPL's 128 bytes is
// never sent. Ports and the broadcast address are settings (`splNetwork.json`).
#pragma once

#include "Framework/Blackboard.h"
#include "Framework/Representation.h"
#include "Platform/Nao/UdpSocket.h"

#include <memory>
#include <string>

namespace tessera
{
struct SplNetworkParameters
{
  int gameControllerPort = 3838; // GAMECONTROLLER_DATA_PORT
  int returnPort = 3939;         // GAMECONTROLLER_RETURN_PORT
  int teamPortBase = 10000;      // the team's port is this + its team number
  std::string broadcastAddress =
      "255.255.255.255"; // the team's messages go here (e.g. the robots' subnet, 10.0.255.255)

  /** Throws std::invalid_argument naming the key of a value out of range. */
  void validate() const;
};
TESSERA_SERIALIZE(SplNetworkParameters, gameControllerPort, returnPort, teamPortBase, broadcastAddress)

class SplNetwork
{
public:
  /** Binds the GameController's port and `teamNumber`'s team port; a port in use is an error naming it. */
  SplNetwork(const SplNetworkParameters& parameters, int teamNumber);

  /** Writes what arrived into the blackboard's GameControllerInbox and TeamMessageInbox (those it has). */
  void receive(Blackboard& blackboard);
  /** Sends what the blackboard's GameControllerReturnPacket and TeamMessageOutbox ask to send. */
  void send(const Blackboard& blackboard);

  std::string describe() const;

private:
  SplNetworkParameters parameters;
  int teamPort;
  UdpSocket gameController, team;
  int failedSends = 0;
};
} // namespace tessera
