// Provides the representations that are configuration, not computation (FieldDimensions,
// RobotDimensions, CameraCalibration, CameraIntrinsics), each loaded once from
// `<lowerCamelName>.json` along the config search path, strictly, over its defaults.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/CameraCalibration.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"

namespace tessera
{
class ConfigurationDataProvider : public Module
{
  Provides<FieldDimensions> fieldDimensions{this};
  Provides<RobotDimensions> robotDimensions{this};
  Provides<CameraCalibration> cameraCalibration{this};
  Provides<CameraIntrinsics> cameraIntrinsics{this};

public:
  void initialize() override;
  void update() override {} // configuration does not change during a run
};
} // namespace tessera
