#include "Modules/BehaviorControl/HeadControl/HeadControl.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
void HeadControlParameters::validate() const
{
  checkNonNegative("sweepYaw", sweepYaw);
  checkFinite("sweepPitch", sweepPitch);
  checkFinite("searchPitch", searchPitch);
  checkPositive("sweepSpeed", sweepSpeed);
  checkPositive("moveSpeed", moveSpeed);
  checkNonNegative("ballLookTime", ballLookTime);
  checkNonNegative("sweepTimeBetweenLooks", sweepTimeBetweenLooks);
  checkNonNegative("lostBallLookTime", lostBallLookTime);
  checkNonNegative("maxBallYaw", maxBallYaw);
  checkFinite("minPitch", minPitch);
  checkNotBelow("maxPitch", maxPitch, "minPitch", minPitch);
}

namespace
{
/** Where in its period (0 .. 2 passes) the sweep is: at 0 at the right end, at one pass at the left. */
float sweepPhase(float sweepTime, const HeadControlParameters& p)
{
  const float pass = 2.f * p.sweepYaw / p.sweepSpeed; // s from one side to the other
  // Started half a pass in, so that the sweep begins at yaw 0 going left.
  return std::fmod(sweepTime + 0.5f * pass, 2.f * pass);
}

/** Whether the sweep, from `before` to `after` s of sweeping, passed `yaw` (at most a pass apart). */
bool sweptOver(float yaw, float before, float after, const HeadControlParameters& p)
{
  const float from = HeadControl::sweepYawAt(before, p), to = HeadControl::sweepYawAt(after, p);
  const float pass = 2.f * p.sweepYaw / p.sweepSpeed;
  const float phaseFrom = sweepPhase(before, p), phaseTo = sweepPhase(after, p);
  const bool turnedLeft = phaseFrom < pass && phaseTo >= pass; // went up to +sweepYaw and back
  const bool turnedRight = phaseTo < phaseFrom;                // went down to -sweepYaw and back
  const float low = turnedRight ? -p.sweepYaw : std::min(from, to);
  const float high = turnedLeft ? p.sweepYaw : std::max(from, to);
  return yaw >= low && yaw <= high;
}
} // namespace

float HeadControl::sweepYawAt(float sweepTime, const HeadControlParameters& p)
{
  const float pass = 2.f * p.sweepYaw / p.sweepSpeed;
  const float phase = sweepPhase(sweepTime, p);
  return phase < pass ? -p.sweepYaw + p.sweepSpeed * phase : p.sweepYaw - p.sweepSpeed * (phase - pass);
}

int HeadControl::sweepPassAt(float sweepTime, const HeadControlParameters& p)
{
  const float pass = 2.f * p.sweepYaw / p.sweepSpeed;
  return static_cast<int>(std::floor((sweepTime + 0.5f * pass) / pass));
}

Eigen::Vector2f HeadControl::lookAt(const Eigen::Vector3f& target, const Eigen::Isometry3f& torsoInRobot,
                                    const RobotDimensions& dimensions)
{
  const Eigen::Vector3f neck = torsoInRobot * Eigen::Vector3f(0.f, 0.f, dimensions.hipToNeckLength);
  const Eigen::Vector3f toTarget = target - neck;
  const float yaw = std::atan2(toTarget.y(), toTarget.x());
  const float ahead = toTarget.head<2>().norm(); // along the yawed head's x axis
  const float below = -toTarget.z();
  const CameraMount& camera = dimensions.upperCamera;
  // The camera sits off the pitch axis, so where it is depends on the pitch sought: a few
  // fixed-point steps converge, the offsets being small against the distance.
  float pitch = std::atan2(below, ahead) - camera.tilt;
  for(int i = 0; i < 4; ++i)
  {
    const float forward = camera.xOffset * std::cos(pitch) + camera.zOffset * std::sin(pitch);
    const float up = -camera.xOffset * std::sin(pitch) + camera.zOffset * std::cos(pitch);
    pitch = std::atan2(below + up, ahead - forward) - camera.tilt;
  }
  return {yaw, pitch};
}

void HeadControl::update()
{
  const HeadControlParameters& p = *parameters;
  const double now = frameInfo->time;
  const float dt = lastTime < 0.0 ? 0.f : std::clamp(static_cast<float>(now - lastTime), 0.f, 0.1f);
  lastTime = now;
  HeadMotionRequest& request = *headMotionRequest;
  request.speed = p.moveSpeed;

  const BallModel& ball = *ballModel;
  const Eigen::Vector3f ballPoint(ball.position.x(), ball.position.y(), fieldDimensions->ballRadius);
  const Eigen::Vector2f atBall = lookAt(ballPoint, torsoMatrix->pose, *robotDimensions);

  if(lookEnd >= 0.0 && (!ball.isValid || now >= lookEnd))
  {
    lookEnd = -1.0;
    sinceLook = 0.f;
  }
  // A ball just lost is most likely still near its estimate (which the ball model keeps
  // moving with the robot's odometry): look there for a while before sweeping for it.
  if(ball.isValid || ball.lastSeen < 0.0)
    lostAt = -1.0;
  else if(lostAt < 0.0)
    lostAt = now;
  const bool justLost = lostAt >= 0.0 && now - lostAt < p.lostBallLookTime;
  if(lookEnd < 0.0 && !justLost)
  {
    const float before = sweepTime;
    sweepTime += dt;
    sinceLook += dt;
    const float yaw = sweepYawAt(sweepTime, p);
    // Pause when the sweep has passed the ball's direction in this frame; a ball beyond the
    // sweep's ends counts as passed where the sweep turns.
    if(ball.isValid && sinceLook >= p.sweepTimeBetweenLooks &&
       sweptOver(std::clamp(atBall.x(), -p.sweepYaw, p.sweepYaw), before, sweepTime, p))
      lookEnd = now + p.ballLookTime;
    else
    {
      request.yaw = yaw;
      request.pitch = !ball.isValid && sweepPassAt(sweepTime, p) % 2 == 1 ? p.searchPitch : p.sweepPitch;
      return;
    }
  }
  request.yaw = std::clamp(atBall.x(), -p.maxBallYaw, p.maxBallYaw);
  request.pitch = std::clamp(atBall.y(), p.minPitch, p.maxPitch);
}

MAKE_MODULE(HeadControl)
} // namespace tessera
