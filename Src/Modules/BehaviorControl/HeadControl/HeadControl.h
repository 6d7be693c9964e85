// Provides the HeadMotionRequest from BallModel, FrameInfo, TorsoMatrix, RobotDimensions and
// FieldDimensions: the head sweeps from side to side at a pitch that shows the field near the
// robot and the background above the horizon together (the background compass needs the
// wall tiles, the SelfLocator the lines and posts), and, while the ball is known, the sweep
// pauses on the ball for a while each time it passes it, looking at it with the upper
// camera's optical axis. A ball just lost is looked for where its estimate says it is, for a
// while; after that, while the ball is unknown, every other pass is a low one, at a pitch
// that shows the ground near the feet (the upper camera alone sees nothing nearer than
// ~0.45 m, and at the high pitch nothing nearer than ~0.7 m). The sweep is a triangle wave of
// the time spent sweeping, so the head moves at a constant speed and resumes where it left off.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/Perception/TorsoMatrix.h"

namespace tessera
{
struct HeadControlParameters
{
  float sweepYaw = 1.5f;    // rad to either side; with the camera's 61 deg opening it sees 230 deg round
  float sweepPitch = 0.2f;  // rad down: the upper camera then sees from ~0.7 m to 11 deg above the horizon
  float searchPitch = 0.5f; // rad down, every other pass while the ball is unknown: the ground from ~0.45 m to ~4 m
  float sweepSpeed = 1.5f;  // rad/s: slow enough for sharp images, a pass takes 2 s
  float moveSpeed = 4.f;    // rad/s the head may move to the ball and back to the sweep
  float ballLookTime = 1.f; // s the sweep pauses on the ball
  float sweepTimeBetweenLooks = 2.f; // s of sweeping at least between two pauses on the ball
  float lostBallLookTime = 1.5f;     // s the head looks at the estimate of a ball just lost
  float maxBallYaw = 2.f;            // rad: a ball further to the side is looked at from this yaw
  float minPitch = -0.672f;          // rad, the NAO's head pitch limits (up)
  float maxPitch = 0.5149f;          // (down)

  /** Angles finite, speeds > 0, times >= 0, minPitch <= maxPitch. */
  void validate() const;
};
TESSERA_SERIALIZE(HeadControlParameters, sweepYaw, sweepPitch, searchPitch, sweepSpeed, moveSpeed, ballLookTime,
                  sweepTimeBetweenLooks, lostBallLookTime, maxBallYaw, minPitch, maxPitch)

class HeadControl : public Module
{
  Requires<BallModel> ballModel{this};
  Requires<FrameInfo> frameInfo{this};
  Requires<TorsoMatrix> torsoMatrix{this};
  Requires<RobotDimensions> robotDimensions{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Provides<HeadMotionRequest> headMotionRequest{this};
  Parameters<HeadControlParameters> parameters{this};

public:
  void update() override;

  /** The sweep's yaw after `sweepTime` s of sweeping: from 0 to the left, then side to side. */
  static float sweepYawAt(float sweepTime, const HeadControlParameters& p);
  /** Which pass the sweep is in after `sweepTime` s: 0 until it first turns at the left, then 1, 2, ... */
  static int sweepPassAt(float sweepTime, const HeadControlParameters& p);

  /**
   * Head yaw and pitch that put the upper camera's optical axis through `target` (robot
   * frame, m), for the neck where `torsoInRobot` and `dimensions` put it.
   */
  static Eigen::Vector2f lookAt(const Eigen::Vector3f& target, const Eigen::Isometry3f& torsoInRobot,
                                const RobotDimensions& dimensions);

private:
  double lastTime = -1.0;
  float sweepTime = 0.f; // s spent sweeping so far
  float sinceLook = 0.f; // s swept since the last pause on the ball
  double lookEnd = -1.0; // FrameInfo time the current pause ends; negative: sweeping
  double lostAt = -1.0;  // FrameInfo time the ball was lost; negative: known, or never seen
};
} // namespace tessera
