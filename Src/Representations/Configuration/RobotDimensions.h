// The NAO's kinematic dimensions that the camera chain needs (metres, radians), as in
// B-Human's robot dimensions. The torso frame's origin is the hip centre.
#pragma once

#include "Framework/Representation.h"
#include "Framework/Validation.h"

namespace tessera
{
struct CameraMount
{
  float xOffset = 0.f; // from the neck joint, forward
  float zOffset = 0.f; // from the neck joint, up
  float tilt = 0.f;    // downward pitch of the optical axis
};
TESSERA_SERIALIZE(CameraMount, xOffset, zOffset, tilt)

struct RobotDimensions
{
  float hipToNeckLength = 0.2115f;
  CameraMount upperCamera{0.05871f, 0.06364f, 0.020944f}; // 1.2 deg
  CameraMount lowerCamera{0.05071f, 0.01774f, 0.692896f}; // 39.7 deg
  float yHipOffset = 0.050f;
  float upperLegLength = 0.100f;
  float lowerLegLength = 0.1029f;
  float footHeight = 0.04519f;

  const CameraMount& camera(bool upper) const { return upper ? upperCamera : lowerCamera; }

  /** The links' lengths > 0, the hip offset >= 0 (the camera mounts may lie anywhere). */
  void validate() const
  {
    checkPositive("hipToNeckLength", hipToNeckLength);
    checkNonNegative("yHipOffset", yHipOffset);
    checkPositive("upperLegLength", upperLegLength);
    checkPositive("lowerLegLength", lowerLegLength);
    checkPositive("footHeight", footHeight);
  }
};
TESSERA_REPRESENTATION(RobotDimensions, hipToNeckLength, upperCamera, lowerCamera, yHipOffset, upperLegLength,
                       lowerLegLength, footHeight)
} // namespace tessera
