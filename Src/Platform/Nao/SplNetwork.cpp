#include "Platform/Nao/SplNetwork.h"

#include "Libs/Network/GameControlData.h"
#include "Representations/Communication/GameControllerInbox.h"
#include "Representations/Communication/GameControllerReturnPacket.h"
#include "Representations/Communication/TeamMessageInbox.h"
#include "Representations/Communication/TeamMessageOutbox.h"

#include <iostream>
#include <stdexcept>

namespace tessera
{
void SplNetworkParameters::validate() const
{
  for(const auto& [key, port] : {std::pair<const char*, int>{"gameControllerPort", gameControllerPort},
                                 {"returnPort", returnPort},
                                 {"teamPortBase", teamPortBase}})
    if(port < 1 || port > 65535)
      throw std::invalid_argument(std::string("splNetwork: ") + key + " " + std::to_string(port) + " outside 1..65535");
  if(teamPortBase + 255 > 65535)
    throw std::invalid_argument("splNetwork: teamPortBase " + std::to_string(teamPortBase) +
                                " leaves no port for team numbers up to 255");
  if(broadcastAddress.empty())
    throw std::invalid_argument("splNetwork: broadcastAddress is empty");
}

SplNetwork::SplNetwork(const SplNetworkParameters& parameters, int teamNumber)
    : parameters((parameters.validate(), parameters)), teamPort(parameters.teamPortBase + teamNumber),
      gameController(parameters.gameControllerPort), team(teamPort)
{
}

namespace
{
std::vector<Datagram> datagramsOf(std::vector<ReceivedDatagram> received)
{
  std::vector<Datagram> datagrams;
  for(ReceivedDatagram& r : received)
    datagrams.push_back({std::move(r.bytes), std::move(r.sender)});
  return datagrams;
}
} // namespace

void SplNetwork::receive(Blackboard& blackboard)
{
  // Read even where nothing takes them, so that the sockets' buffers do not fill up.
  std::vector<Datagram> fromGameController = datagramsOf(gameController.receiveAll());
  std::vector<Datagram> fromTeam = datagramsOf(team.receiveAll());
  if(blackboard.contains(representationName<GameControllerInbox>()))
    blackboard.provide<GameControllerInbox>().datagrams = std::move(fromGameController);
  if(blackboard.contains(representationName<TeamMessageInbox>()))
    blackboard.provide<TeamMessageInbox>().datagrams = std::move(fromTeam);
}

void SplNetwork::send(const Blackboard& blackboard)
{
  auto failed = [&](const std::string& what)
  {
    // Once, then every 100th: a missing network must not flood the log.
    if(failedSends++ % 100 == 0)
      std::cerr << "tessera: warning: could not send " << what << " (" << failedSends << " failed sends so far)"
                << std::endl;
  };
  if(blackboard.contains(representationName<GameControllerReturnPacket>()))
  {
    const GameControllerReturnPacket& packet = blackboard.get<GameControllerReturnPacket>();
    if(packet.send && !gameController.sendTo(packet.destination, parameters.returnPort, packet.bytes))
      failed("the return packet to " + packet.destination + ":" + std::to_string(parameters.returnPort));
  }
  if(blackboard.contains(representationName<TeamMessageOutbox>()))
  {
    const TeamMessageOutbox& outbox = blackboard.get<TeamMessageOutbox>();
    if(outbox.send && outbox.bytes.size() > gc::teamMessageMaxSize)
      failed("a team message of " + std::to_string(outbox.bytes.size()) + " bytes (the SPL allows 128)");
    else if(outbox.send && !team.sendTo(parameters.broadcastAddress, teamPort, outbox.bytes))
      failed("the team message to " + parameters.broadcastAddress + ":" + std::to_string(teamPort));
  }
}

std::string SplNetwork::describe() const
{
  return "GameController on UDP " + std::to_string(gameController.port()) + " (return to " +
         std::to_string(parameters.returnPort) + "), team messages on " + std::to_string(team.port());
}
} // namespace tessera
