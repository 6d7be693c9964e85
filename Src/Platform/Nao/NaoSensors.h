// What the NAO platform makes of LoLA's sensor message: JointAngles (the head), InertialData
// (torso roll and pitch from the inertial unit) and a TorsoMatrix from those angles.
#pragma once

#include "Platform/Nao/LolaMessages.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/InertialData.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Perception/TorsoMatrix.h"

namespace tessera
{
/** The head joints of a sensor message taken at `time`. */
JointAngles jointAnglesFromLola(const LolaSensors& sensors, double time);

/** Roll and pitch from LoLA's inertial angles; fallen once either exceeds `fallenAngle` (rad). */
InertialData inertialDataFromLola(const LolaSensors& sensors, double time, float fallenAngle);

/**
 * The torso in the robot frame, taking the robot as standing on straight legs tilted with
 * the torso about its feet: rotation Ry(pitch) * Rx(roll) (the inverse of how roll and
 * pitch are read off a torso rotation), the hip centre footHeight plus the tilted leg
 * length above the ground point below it. Invalid while fallen.
 */
TorsoMatrix torsoMatrixFromInertial(const InertialData& inertial, const RobotDimensions& dimensions);
} // namespace tessera
