#include "Modules/Infrastructure/GameControllerReceiver/GameControllerReceiver.h"

#include "Libs/Network/GameControlData.h"

#include <iostream>
#include <stdexcept>

namespace tessera
{
void GameControllerReceiverParameters::validate() const
{
  if(teamNumber < 0 || teamNumber > 254)
    throw std::invalid_argument("gameControllerReceiver: teamNumber " + std::to_string(teamNumber) +
                                " outside 0..254 (255 means no team)");
  if(playerNumber < 1 || playerNumber > gc::maxPlayers)
    throw std::invalid_argument("gameControllerReceiver: playerNumber " + std::to_string(playerNumber) +
                                " outside 1..20");
  if(!(timeout > 0.0))
    throw std::invalid_argument("gameControllerReceiver: timeout must be > 0 s");
  if(!(warningInterval >= 0.0))
    throw std::invalid_argument("gameControllerReceiver: warningInterval must be >= 0 s");
}

namespace
{
GamePhase phaseOf(gc::State state)
{
  switch(state)
  {
  case gc::State::ready:
    return GamePhase::ready;
  case gc::State::set:
    return GamePhase::set;
  case gc::State::playing:
    return GamePhase::playing;
  case gc::State::finished:
    return GamePhase::finished;
  default: // initial, and standby (robots stand where they are, as in INITIAL; GameControllerStatus says which)
    return GamePhase::initial;
  }
}
} // namespace

void GameControllerReceiver::reject(const std::string& why, const std::string& sender)
{
  ++status->rejected;
  status->lastRejection = why;
  ++unwarned;
  unwarnedReason = why + " (from " + sender + ")";
}

void GameControllerReceiver::update()
{
  const GameControllerReceiverParameters& p = *parameters;
  const double now = frameInfo->time;
  GameState& state = *gameState;
  GameControllerStatus& s = *status;
  state.team = p.teamNumber;
  state.number = p.playerNumber;

  const gc::GameControlData* newest = nullptr;
  gc::Decoded<gc::GameControlData> decoded;
  std::string sender;
  for(const Datagram& datagram : inbox->datagrams)
  {
    gc::Decoded<gc::GameControlData> packet = gc::decodeGameControlData(datagram.bytes);
    if(!packet.value)
      reject(packet.error, datagram.sender);
    else if(!packet.value->team(p.teamNumber))
      reject("team " + std::to_string(p.teamNumber) + " does not play in it", datagram.sender);
    else
    {
      decoded = std::move(packet);
      newest = &*decoded.value;
      sender = datagram.sender;
      ++s.accepted;
    }
  }
  if(unwarned > 0 && now - lastWarning >= p.warningInterval - 1e-9) // frame times are not exact
  {
    const std::string message = "GameControllerReceiver: ignored " + std::to_string(unwarned) +
                                " bad GameController packet(s); the last: " + unwarnedReason;
    if(warn)
      warn(message);
    else
      std::cerr << message << std::endl;
    unwarned = 0;
    lastWarning = now;
  }

  if(newest)
  {
    const gc::GameControlData& d = *newest;
    const gc::TeamInfo& own = *d.team(p.teamNumber);
    const gc::TeamInfo& other = &own == &d.teams[0] ? d.teams[1] : d.teams[0];
    const gc::RobotInfo& self = own.players[static_cast<std::size_t>(p.playerNumber - 1)];
    state.phase = phaseOf(d.state);
    state.ownKickOff = d.kickingTeam == p.teamNumber;
    state.penalized = self.penalty != gc::Penalty::none;
    state.secondsRemaining = d.secsRemaining;
    state.ownScore = own.score;
    state.opponentScore = other.score;

    s.lastPacketTime = now;
    s.packetNumber = d.packetNumber;
    s.gameController = sender;
    s.standby = d.state == gc::State::standby;
    s.setPlay = static_cast<int>(d.setPlay);
    s.gamePhase = static_cast<int>(d.gamePhase);
    s.firstHalf = d.firstHalf;
    s.kickingTeam = d.kickingTeam;
    s.secondaryTime = d.secondaryTime;
    s.penalty = static_cast<int>(self.penalty);
    s.secondsTillUnpenalised = self.secsTillUnpenalised;
    s.playersPerTeam = d.playersPerTeam;
    s.teammatesPlaying = 0;
    for(int i = 0; i < d.playersPerTeam; ++i)
      s.teammatesPlaying += own.players[static_cast<std::size_t>(i)].penalty == gc::Penalty::none ? 1 : 0;
    s.messageBudget = own.messageBudget;
  }
  s.connected = s.lastPacketTime >= 0.0 && now - s.lastPacketTime <= p.timeout;
}

MAKE_MODULE(GameControllerReceiver)
} // namespace tessera
