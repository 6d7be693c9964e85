// What else the GameController's packets say, beyond GameState: the set play, the game's
// phase (normal, penalty shoot-out, overtime, timeout), the secondary clock, standby, this
// robot's penalty and the team's message budget; and how the packets arrive (accepted,
// rejected and why). Provided by the GameControllerReceiver.
#pragma once

#include "Framework/Representation.h"

#include <string>

namespace tessera
{
struct GameControllerStatus
{
  bool connected = false;       // a packet was accepted within the receiver's timeout
  double lastPacketTime = -1.0; // FrameInfo time of the last packet accepted; negative: none yet
  int packetNumber = -1;        // of that packet
  std::string gameController;   // its sender's address: where the return packet goes
  int accepted = 0, rejected = 0;
  std::string lastRejection; // why the last bad packet was rejected
  bool standby = false;      // STATE_STANDBY (GameState's phase says initial then)
  int setPlay = 0;   // SET_PLAY_*: 0 none, 1 goal kick, 2 pushing free kick, 3 corner kick, 4 kick-in, 5 penalty kick
  int gamePhase = 0; // GAME_PHASE_*: 0 normal, 1 penalty shoot-out, 2 overtime, 3 timeout
  bool firstHalf = true;
  int kickingTeam = 255; // team number, 255: none (or hidden)
  int secondaryTime = 0; // s
  int penalty = 0;       // PENALTY_* of this robot
  int secondsTillUnpenalised = 0;
  int playersPerTeam = 0;
  int teammatesPlaying = 0; // players of the own team not penalized (this robot included)
  int messageBudget = 0;    // team messages the team may still send this game
};
TESSERA_REPRESENTATION(GameControllerStatus, connected, lastPacketTime, packetNumber, gameController, accepted,
                       rejected, lastRejection, standby, setPlay, gamePhase, firstHalf, kickingTeam, secondaryTime,
                       penalty, secondsTillUnpenalised, playersPerTeam, teammatesPlaying, messageBudget)
} // namespace tessera
