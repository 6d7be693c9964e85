// Per-robot corrections of the camera chain found by calibration (radians): small
// rotations of each camera and of the body that the nominal dimensions do not include.
#pragma once

#include "Framework/Representation.h"

namespace tessera
{
struct CameraCorrection
{
  float roll = 0.f; // about the optical axis
  float tilt = 0.f; // about the camera's y axis; positive looks further down
  float pan = 0.f;  // about the camera's z axis; positive looks further left
};
TESSERA_SERIALIZE(CameraCorrection, roll, tilt, pan)

struct CameraCalibration
{
  CameraCorrection upperCamera;
  CameraCorrection lowerCamera;
  float bodyRollCorrection = 0.f;
  float bodyTiltCorrection = 0.f;

  const CameraCorrection& camera(bool upper) const { return upper ? upperCamera : lowerCamera; }

  void validate() const {} // any (finite) corrections: calibration may find large ones
};
TESSERA_REPRESENTATION(CameraCalibration, upperCamera, lowerCamera, bodyRollCorrection, bodyTiltCorrection)
} // namespace tessera
