// Provides the GameControllerReturnPacket (RoboCupGameControlReturnData version 4) from
// GameState, GameControllerStatus, FrameInfo and, as last known, RobotPose, BallModel and
// TorsoMatrix: player and team number, fallen, the pose (mm, rad, own field frame), the ball
// (mm, robot frame) and its age. It asks the platform to send it every `interval` s while a
// GameController is heard, to the address its packets came from (the rules: 0.5 to 2 Hz).
#pragma once

#include "Framework/Module.h"
#include "Representations/Communication/GameControllerReturnPacket.h"
#include "Representations/Communication/GameControllerStatus.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Perception/TorsoMatrix.h"

namespace tessera
{
struct GameControllerReturnProviderParameters
{
  double interval = 1.0; // s between two return packets; the rules allow 0.5 to 2

  /** Throws std::invalid_argument naming the key of a value out of range. */
  void validate() const;
};
TESSERA_SERIALIZE(GameControllerReturnProviderParameters, interval)

class GameControllerReturnProvider : public Module
{
  Requires<FrameInfo> frameInfo{this};
  Requires<GameState> gameState{this};
  Requires<GameControllerStatus> status{this};
  Uses<RobotPose> robotPose{this};
  Uses<BallModel> ballModel{this};
  Uses<TorsoMatrix> torsoMatrix{this};
  Provides<GameControllerReturnPacket> packet{this};
  Parameters<GameControllerReturnProviderParameters> parameters{this};

public:
  void update() override;

private:
  double lastSent = -1e9; // FrameInfo time
};
} // namespace tessera
