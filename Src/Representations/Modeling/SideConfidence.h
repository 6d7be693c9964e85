// How sure the robot is of its playing direction: the probability that RobotPose is not
// the mirror image of the truth. 0.5 means the symmetric field left it undecided.
#pragma once

#include "Framework/Representation.h"

namespace tessera
{
struct SideConfidence
{
  float confidence = 0.5f;
};
TESSERA_REPRESENTATION(SideConfidence, confidence)
} // namespace tessera
