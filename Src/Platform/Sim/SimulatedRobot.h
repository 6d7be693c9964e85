// The Sim platform for one robot: each frame it writes what the NAO's hardware would
// deliver — the camera Image (taken with its camera's auto exposure and white balance, with the robot's
// image noise) and its CameraInfo, the measured
// JointAngles and InertialData, OdometryData, FrameInfo, and the TorsoMatrix from the
// inertial unit's angles (the body's own when the scene's noise is off) — into the robot's
// blackboard, plus ground truth (GroundTruthRobotPose, GroundTruthBall) in the robot's own team
// frame (team 2 sees the global frame rotated by pi). It applies the robot's MotionRequest and
// HeadMotionRequest to the simulated body. What the robot believes (RobotPose, SideConfidence)
// is the modules' business: the SelfLocator's, or the OraclePoseProvider's from ground truth.
#pragma once

#include "Framework/Blackboard.h"
#include "Libs/Math/Pose2f.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Simulator/CameraExposure.h"
#include "Simulator/ImageNoise.h"
#include "Simulator/Renderer.h"
#include "Simulator/World.h"

#include <cstdint>

namespace tessera
{
class SimulatedRobot
{
public:
  SimulatedRobot(World& world, Renderer& renderer, int robotIndex, const CameraIntrinsics& intrinsics);

  /** Renders `camera` as the world is now and writes the frame's representations. */
  void writeFrame(Blackboard& blackboard, CameraId camera) { writeFrame(blackboard, camera, renderer); }
  /**
   * The same with another renderer (one current in the calling thread). Only reads the world,
   * so robots can write their frames side by side on threads of their own.
   */
  void writeFrame(Blackboard& blackboard, CameraId camera, Renderer& renderer);
  /** Hands the blackboard's MotionRequest and HeadMotionRequest (if it has them) to the body. */
  void applyRequests(const Blackboard& blackboard);

  int robotIndex() const { return index; }
  int team() const { return world.robots()[static_cast<std::size_t>(index)].team; }
  /** Global frame -> this robot's team frame. */
  Pose2f toTeamFrame(const Pose2f& global) const { return team() == 2 ? global.mirrored() : global; }
  Eigen::Vector2f toTeamFrame(const Eigen::Vector2f& global) const
  {
    return team() == 2 ? Eigen::Vector2f(-global) : global;
  }

private:
  World& world;
  Renderer& renderer;
  int index;
  CameraIntrinsics intrinsics;
  ImageNoise imageNoise;
  CameraExposure exposure[2]; // each camera's own automatics, indexed by CameraId
  std::int64_t frames = 0;
};
} // namespace tessera
