// Provides the CameraMatrix of the camera that took this frame (CameraInfo says which)
// from the TorsoMatrix and the head joints, along the NAO chain torso -> neck (yaw, then
// pitch) -> camera mount offset -> mount tilt and calibration corrections
// (Tools/Geometry/CameraChain.h).
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/CameraCalibration.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/TorsoMatrix.h"

namespace tessera
{
class CameraMatrixProvider : public Module
{
  Requires<JointAngles> jointAngles{this};
  Requires<TorsoMatrix> torsoMatrix{this};
  Requires<RobotDimensions> robotDimensions{this};
  Requires<CameraCalibration> cameraCalibration{this};
  Requires<CameraInfo> cameraInfo{this};
  Provides<CameraMatrix> cameraMatrix{this};

public:
  void update() override;
};
} // namespace tessera
