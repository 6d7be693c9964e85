// Provides RobotPose and SideConfidence from the simulator's ground truth
// (GroundTruthRobotPose, already in the robot's own team frame): the pose a perfect
// localization would report, certain of the playing direction. It exists to measure the
// background compass apart from the localization (the Oracle scenario); the SelfLocator is
// the default.
#pragma once

#include "Framework/Module.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"

namespace tessera
{
class OraclePoseProvider : public Module
{
  Requires<GroundTruthRobotPose> groundTruthRobotPose{this};
  Provides<RobotPose> robotPose{this};
  Provides<SideConfidence> sideConfidence{this};

public:
  void update() override;
};
} // namespace tessera
