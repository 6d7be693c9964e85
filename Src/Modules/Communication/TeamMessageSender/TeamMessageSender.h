// Provides the TeamMessageOutbox (Libs/Network/TeamMessage.h, 24 bytes) from RobotPose with
// its covariance, SideConfidence, BallModel with its age, BehaviorStatus's role and
// TorsoMatrix (fallen), as last known, and sends it as often as the team's message budget
// allows (Libs/Network/MessageBudget.h): the budget left and the players still playing from
// GameControllerStatus, the game time left from GameState. It sends only while a
// GameController is heard (its packets carry the budget), in READY, SET and PLAYING, and not
// while penalized: then the teammates' positions do not matter and the budget is saved.
// With shareBackground, each message also teaches the next run of the BackgroundModel's ring
// (Tools/Background/BackgroundSharing.h) in the bytes the SPL's 128 leave, while the robot is
// at least minTeachingSideConfidence sure of its side: a robot unsure of it does not teach.
#pragma once

#include "Framework/Module.h"
#include "Libs/Network/MessageBudget.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/Communication/GameControllerStatus.h"
#include "Representations/Communication/TeamMessageOutbox.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"
#include "Representations/Modeling/BackgroundModel.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/Perception/TorsoMatrix.h"

#include <cstdint>

namespace tessera
{
struct TeamMessageSenderParameters
{
  int reserve = 40;                        // messages of the team's budget left unspent (in flight, restarts)
  double minInterval = 1.0;                // s between two messages of this robot at the most
  double halfDuration = 600.;              // s of a half: in the first half, the second is still to come
  bool shareBackground = false;            // teach runs of the learned ring (message version 2, up to 128 bytes)
  float minTeachingSideConfidence = 0.95f; // SideConfidence from which the robot teaches

  /** Throws std::invalid_argument naming the key of a value out of range. */
  void validate() const;
};
TESSERA_SERIALIZE(TeamMessageSenderParameters, reserve, minInterval, halfDuration, shareBackground,
                  minTeachingSideConfidence)

class TeamMessageSender : public Module
{
  Requires<FrameInfo> frameInfo{this};
  Requires<GameState> gameState{this};
  Requires<GameControllerStatus> status{this};
  Uses<RobotPose> robotPose{this};
  Uses<SideConfidence> sideConfidence{this};
  Uses<BallModel> ballModel{this};
  Uses<BehaviorStatus> behaviorStatus{this};
  Uses<TorsoMatrix> torsoMatrix{this};
  Uses<BackgroundModel> backgroundModel{this};
  Provides<TeamMessageOutbox> outbox{this};
  Parameters<TeamMessageSenderParameters> parameters{this};

public:
  void update() override;

private:
  double lastSent = -1e9; // FrameInfo time
  std::uint16_t sequence = 0;
  int nextColumn = -1; // of the ring to teach next; < 0: not yet started
};
} // namespace tessera
