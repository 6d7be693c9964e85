// The Sim platform for one robot: each frame it writes what the NAO's hardware would
// deliver — the camera Image (with the robot's image noise) and its CameraInfo, the measured
// JointAngles and InertialData, OdometryData, FrameInfo, and the TorsoMatrix from the
// inertial unit's angles (the body's own when the scene's noise is off) — into the robot's
// blackboard, plus ground truth (GroundTruthRobotPose, GroundTruthBall) in the robot's own team
// frame (team 2 sees the global frame rotated by pi). It applies the robot's MotionRequest and
// HeadMotionRequest to the simulated body. Where the module graph has the platform write
// RobotPose and SideConfidence (no SelfLocator yet), it writes them from ground truth.
#pragma once

#include "Framework/Blackboard.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Simulator/ImageNoise.h"
#include "Simulator/Renderer.h"
#include "Simulator/World.h"
#include "Libs/Math/Pose2f.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tessera
{
class SimulatedRobot
{
public:
  /**
   * `platformRepresentations` is the module graph's platform list (ModulesConfig::platform):
   * RobotPose and SideConfidence are written (as oracles from ground truth) only if it names them.
   */
  SimulatedRobot(World& world, Renderer& renderer, int robotIndex, const CameraIntrinsics& intrinsics,
                 const std::vector<std::string>& platformRepresentations = {});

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
  Eigen::Vector2f toTeamFrame(const Eigen::Vector2f& global) const { return team() == 2 ? Eigen::Vector2f(-global) : global; }

private:
  World& world;
  Renderer& renderer;
  int index;
  CameraIntrinsics intrinsics;
  ImageNoise imageNoise;
  std::int64_t frames = 0;
  bool oraclePose = false, oracleSide = false;
};
} // namespace tessera
