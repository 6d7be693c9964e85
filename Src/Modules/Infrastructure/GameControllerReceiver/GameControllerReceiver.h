// Provides GameState and GameControllerStatus from the GameController's packets
// (GameControllerInbox, RoboCupGameControlData version 18; Libs/Network/GameControlData.h):
// the game state, this robot's penalty, the kick-off team, the set play, the secondary clock
// and the team's message budget. Of the packets of a cycle the newest good one counts; a bad
// one (malformed, another version, not naming this robot's team) is ignored and counted, with
// a warning at most every warningInterval s that says how many and why the last was bad.
// Without any packet the robot stays in INITIAL. The same decoder serves the NAO (packets
// from UDP 3838) and the simulator (its referee's packets, handed over as bytes).
#pragma once

#include "Framework/Module.h"
#include "Representations/Communication/GameControllerInbox.h"
#include "Representations/Communication/GameControllerStatus.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"

#include <functional>
#include <string>

namespace tessera
{
struct GameControllerReceiverParameters
{
  int teamNumber = 1;            // this robot's SPL team number (the GameController's teams.yaml)
  int playerNumber = 1;          // 1..20; 1 is the keeper by default
  double timeout = 4.0;          // s without a good packet after which the GameController counts as gone
  double warningInterval = 10.0; // s at least between two warnings of bad packets

  /** Throws std::invalid_argument naming the key of a value out of range. */
  void validate() const;
};
TESSERA_SERIALIZE(GameControllerReceiverParameters, teamNumber, playerNumber, timeout, warningInterval)

class GameControllerReceiver : public Module
{
  Requires<GameControllerInbox> inbox{this};
  Requires<FrameInfo> frameInfo{this};
  Provides<GameState> gameState{this};
  Provides<GameControllerStatus> status{this};
  Parameters<GameControllerReceiverParameters> parameters{this};

public:
  void update() override;

  /** Where warnings go (standard error unless a test says otherwise). */
  std::function<void(const std::string&)> warn;

private:
  void reject(const std::string& why, const std::string& sender);
  int unwarned = 0;          // bad packets since the last warning
  double lastWarning = -1e9; // FrameInfo time
  std::string unwarnedReason;
};
} // namespace tessera
