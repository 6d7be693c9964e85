// What the world keeps of a simulated NAO besides its state (SimulatedNao, World.h): its ODE
// body and collision shapes, the walk's speed error, its own noise generators and the
// sway's and the inertial unit's state, and what it touched. Internal to the world.
#pragma once

#include "Libs/Math/Random.h"

#include <Eigen/Core>
#include <ode/ode.h>

#include <deque>
#include <random>
#include <set>
#include <vector>

namespace tessera
{
/** A robot's own noise: generators, the sway's state, the inertial unit's bias and recent readings. */
struct RobotNoise
{
  std::mt19937 sway, inertial, headJoints;
  float envelope = 0.f;  // 0 standing .. 1 walking: the sway fades in and out over a step
  float rollScale = 1.f; // this step's amplitudes relative to the nominal
  float pitchScale = 1.f;
  Eigen::Vector2f bias = Eigen::Vector2f::Zero(); // roll, pitch
  std::deque<Eigen::Vector2f> history;            // true roll and pitch of the last steps, newest first
};

struct RobotBody
{
  dBodyID body = nullptr;                              // kinematic: the walk model moves it
  std::vector<dGeomID> geoms;                          // torso, head, legs; in no space (collided with the ball only)
  Eigen::Vector3f speedBias = Eigen::Vector3f::Zero(); // slowly varying relative error of vx, vy, omega
  RobotNoise noise;
  std::set<int> touching; // obstacles (index) and robots (-1 - index) touched last step
  float ballDepth = -1.f; // deepest contact with the ball this step, negative: none
};

} // namespace tessera
