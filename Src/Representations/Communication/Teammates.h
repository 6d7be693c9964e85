// What the teammates said in their last team messages, one entry a teammate heard from, in
// the order of their player numbers. Provided by the TeamMessageReceiver.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"

#include <Eigen/Core>
#include <vector>

namespace tessera
{
struct Teammate
{
  int number = 0;
  Role role = Role::none;
  bool poseValid = false, fallen = false;
  Pose2f pose;                                         // own field frame
  Eigen::Vector3f deviation = Eigen::Vector3f::Zero(); // of x, y (m) and rotation (rad)
  float sideConfidence = 0.5f;
  bool ballSeen = false;
  Eigen::Vector2f ball = Eigen::Vector2f::Zero(); // m, in the teammate's robot frame
  double ballSeenAt = -1.0;                       // FrameInfo time the teammate last saw it (its age at reception)
  double receivedAt = -1.0;                       // FrameInfo time of the message
  int sequence = 0;
};
TESSERA_SERIALIZE(Teammate, number, role, poseValid, fallen, pose, deviation, sideConfidence, ballSeen, ball,
                  ballSeenAt, receivedAt, sequence)

struct Teammates
{
  std::vector<Teammate> teammates;
  int received = 0, rejected = 0; // messages since start (own broadcasts not counted)
};
TESSERA_REPRESENTATION(Teammates, teammates, received, rejected)
} // namespace tessera
