// Provides Teammates from the TeamMessageInbox: each good team message (Libs/Network/
// TeamMessage.h) replaces what its sender said before; the robot's own broadcasts (its player
// number, GameState) are skipped, bad datagrams counted and ignored, and a teammate not heard
// for forgetAfter s is dropped (penalized, crashed or out of range: what it said is stale).
// The background tiles a message teaches (version 2) go to SharedBackground, this cycle's only,
// with the sender's side confidence: the BackgroundMatcher decides what to take.
#pragma once

#include "Framework/Module.h"
#include "Representations/Communication/SharedBackground.h"
#include "Representations/Communication/TeamMessageInbox.h"
#include "Representations/Communication/Teammates.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"

namespace tessera
{
struct TeamMessageReceiverParameters
{
  double forgetAfter = 10.0; // s without a message after which a teammate is dropped

  /** Throws std::invalid_argument naming the key of a value out of range. */
  void validate() const;
};
TESSERA_SERIALIZE(TeamMessageReceiverParameters, forgetAfter)

class TeamMessageReceiver : public Module
{
  Requires<TeamMessageInbox> inbox{this};
  Requires<FrameInfo> frameInfo{this};
  Requires<GameState> gameState{this};
  Provides<Teammates> teammates{this};
  Provides<SharedBackground> sharedBackground{this};
  Parameters<TeamMessageReceiverParameters> parameters{this};

public:
  void update() override;
};
} // namespace tessera
