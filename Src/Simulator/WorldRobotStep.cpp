// World: one robot's step as the NAO's motion and sensors make it: the head towards its
// targets, falling, lying and getting up, the kick, the walk with its speed error and the
// odometry, the torso's sway, and what the inertial unit and the head joints report.
#include "Simulator/World.h"

#include "Libs/Math/Angle.h"
#include "Simulator/OdeScene.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
namespace
{
constexpr float lyingHipHeight = 0.07f; // m, hip centre above the ground of a fallen NAO
constexpr float fallDuration = 0.4f;    // s from upright to lying
} // namespace

Eigen::Isometry3f SimulatedNao::torso(float standHipHeight) const
{
  float height = standHipHeight;
  if(posture != NaoPosture::upright)
  {
    const float tipped = std::max(std::abs(fallPitch), std::abs(fallRoll)) / (0.5f * pi);
    height = standHipHeight + (lyingHipHeight - standHipHeight) * std::clamp(tipped, 0.f, 1.f);
  }
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translate(Eigen::Vector3f(pose.translation.x(), pose.translation.y(), height));
  t.rotate(Eigen::AngleAxisf(pose.rotation, Eigen::Vector3f::UnitZ()));
  t.rotate(Eigen::AngleAxisf(fallPitch, Eigen::Vector3f::UnitY()));
  t.rotate(Eigen::AngleAxisf(fallRoll, Eigen::Vector3f::UnitX()));
  if(swayRoll != 0.f || swayPitch != 0.f)
  {
    t.rotate(Eigen::AngleAxisf(swayPitch, Eigen::Vector3f::UnitY()));
    t.rotate(Eigen::AngleAxisf(swayRoll, Eigen::Vector3f::UnitX()));
  }
  return t;
}

void World::fall(SimulatedNao& robot, const Eigen::Vector2f& pushDirection)
{
  // It falls the way it is pushed: mostly backwards when it ran into something ahead.
  const Eigen::Vector2f local = Eigen::Rotation2Df(-robot.pose.rotation) * pushDirection;
  robot.posture = NaoPosture::lying;
  robot.postureTime = 0.0;
  robot.kickTime = -1.0;
  robot.walkedSpeed = Pose2f();
  robot.falls++;
  if(std::abs(local.x()) >= std::abs(local.y()))
  {
    robot.fallPitch = local.x() > 0.f ? 0.5f * pi : -0.5f * pi;
    robot.fallRoll = 0.f;
  }
  else
  {
    robot.fallPitch = 0.f;
    robot.fallRoll = local.y() > 0.f ? -0.5f * pi : 0.5f * pi;
  }
}

void World::stepRobot(SimulatedNao& robot, std::size_t index)
{
  const float dt = static_cast<float>(stepSize);
  const WalkModel& walk = scene_.walk;

  // Head: towards the clipped targets at the requested speed, at most the joints' speed.
  const float yawTarget = std::clamp(robot.command.headYaw, NaoHeadLimits::minYaw, NaoHeadLimits::maxYaw);
  const float pitchTarget = std::clamp(robot.command.headPitch, NaoHeadLimits::minPitch, NaoHeadLimits::maxPitch);
  const float yawStep = std::min(std::abs(robot.command.headSpeed), NaoHeadLimits::maxYawSpeed) * dt;
  const float pitchStep = std::min(std::abs(robot.command.headSpeed), NaoHeadLimits::maxPitchSpeed) * dt;
  robot.headYaw += std::clamp(yawTarget - robot.headYaw, -yawStep, yawStep);
  robot.headPitch += std::clamp(pitchTarget - robot.headPitch, -pitchStep, pitchStep);

  if(robot.posture != NaoPosture::upright)
  {
    robot.postureTime += dt;
    const FallModel& f = scene_.fall;
    if(robot.posture == NaoPosture::lying)
    {
      const float target = robot.fallPitch != 0.f ? std::copysign(0.5f * pi, robot.fallPitch) : 0.f;
      const float targetRoll = robot.fallRoll != 0.f ? std::copysign(0.5f * pi, robot.fallRoll) : 0.f;
      const float progress = std::min(1.f, static_cast<float>(robot.postureTime) / fallDuration);
      // Animate the fall from the start angles recorded by fall(): they are +-pi/2 there, scale them in.
      robot.fallPitch = target * std::max(progress, 1e-3f);
      robot.fallRoll = targetRoll * std::max(progress, 1e-3f);
      if(robot.postureTime >= f.lyingTime)
      {
        robot.posture = NaoPosture::standingUp;
        robot.postureTime = 0.0;
      }
    }
    else
    {
      const float remaining = std::max(0.f, 1.f - static_cast<float>(robot.postureTime) / f.standUpTime);
      robot.fallPitch = robot.fallPitch == 0.f ? 0.f : std::copysign(0.5f * pi * remaining, robot.fallPitch);
      robot.fallRoll = robot.fallRoll == 0.f ? 0.f : std::copysign(0.5f * pi * remaining, robot.fallRoll);
      if(remaining <= 0.f)
      {
        robot.posture = NaoPosture::upright;
        robot.fallPitch = robot.fallRoll = 0.f;
        robot.pose.rotation = normalizeAngle(robot.pose.rotation + gaussian(f.headingNoise));
      }
    }
    return;
  }

  // Kick: the robot stands while its leg swings; the ball is hit half-way if it is in reach.
  if(robot.kickTime < 0.0 && robot.command.kick)
    robot.kickTime = 0.0;
  Pose2f target = robot.command.walkSpeed;
  if(robot.kickTime >= 0.0)
  {
    const double before = robot.kickTime;
    robot.kickTime += dt;
    target = Pose2f();
    const KickModel& k = scene_.kick;
    if(before < 0.5 * k.duration && robot.kickTime >= 0.5 * k.duration)
    {
      const BallState b = ball();
      const Eigen::Vector2f local = robot.pose.inverse() * b.position.head<2>();
      if(local.x() > 0.f && local.x() < k.reach && std::abs(local.y()) < 0.15f && b.position.z() < 0.2f)
      {
        const float direction = robot.pose.rotation + gaussian(k.directionNoise);
        const float speed = k.speed * std::max(0.f, 1.f + gaussian(k.speedNoise));
        setBall(b.position.head<2>(), speed * Eigen::Vector2f(std::cos(direction), std::sin(direction)));
        kicker_ = static_cast<int>(index); // a later kick in the same step sets the ball again: it wins
      }
    }
    if(robot.kickTime >= k.duration)
      robot.kickTime = -1.0;
  }

  // Walk: requested speed within the NAO's limits, reached with limited acceleration.
  target.translation.x() = std::clamp(target.translation.x(), -walk.maxBackward, walk.maxForward);
  target.translation.y() = std::clamp(target.translation.y(), -walk.maxSideways, walk.maxSideways);
  target.rotation = std::clamp(target.rotation, -walk.maxTurn, walk.maxTurn);
  const float dv = walk.acceleration * dt, dw = walk.turnAcceleration * dt;
  Pose2f& v = robot.walkedSpeed;
  v.translation += (target.translation - v.translation).cwiseMax(-dv).cwiseMin(dv);
  v.rotation += std::clamp(target.rotation - v.rotation, -dw, dw);

  // Truth deviates from what the walk intends by a slowly varying relative error
  // (Ornstein-Uhlenbeck, std dev speedNoise); odometry reports the intent with white noise.
  Eigen::Vector3f& bias = ode->bodies[index].speedBias;
  const float decay = std::exp(-dt / std::max(walk.noiseTime, dt));
  const float drive = walk.speedNoise * std::sqrt(1.f - decay * decay);
  for(int i = 0; i < 3; ++i)
    bias[i] = decay * bias[i] + gaussian(drive);
  const Pose2f truth(v.rotation * (1.f + bias[2]) * dt, v.translation.x() * (1.f + bias[0]) * dt,
                     v.translation.y() * (1.f + bias[1]) * dt);
  const float n = walk.odometryNoise;
  const Pose2f reported(v.rotation * (1.f + gaussian(n)) * dt, v.translation.x() * (1.f + gaussian(n)) * dt,
                        v.translation.y() * (1.f + gaussian(n)) * dt);
  robot.pose = robot.pose * truth;
  robot.odometry = robot.odometry * reported;
}

void World::sway(SimulatedNao& robot, std::size_t index)
{
  const SwayModel& model = scene_.noise.sway;
  RobotNoise& noise = ode->bodies[index].noise;
  const float dt = static_cast<float>(stepSize);
  const Pose2f& v = robot.walkedSpeed;
  const bool walking = robot.posture == NaoPosture::upright && robot.kickTime < 0.0 &&
                       (v.translation.squaredNorm() > 1e-8f || std::abs(v.rotation) > 1e-4f);
  noise.envelope = robot.posture != NaoPosture::upright || !scene_.noise.enabled
                       ? 0.f
                       : std::clamp(noise.envelope + (walking ? dt : -dt) / model.stepDuration, 0.f, 1.f);
  if(noise.envelope == 0.f)
  {
    robot.swayRoll = robot.swayPitch = 0.f;
    robot.stepPhase = 0.0;
    return;
  }
  const double before = robot.stepPhase;
  robot.stepPhase += dt / model.stepDuration;
  if(std::floor(robot.stepPhase) != std::floor(before))
  {
    noise.rollScale = 1.f + uniformWithin(noise.sway, model.variation);
    noise.pitchScale = 1.f + uniformWithin(noise.sway, model.variation);
  }
  // Both are zero at each step's start, so a step's new amplitude joins on smoothly.
  const float phase = static_cast<float>(robot.stepPhase - std::floor(robot.stepPhase / 2.0) * 2.0);
  robot.swayRoll = noise.envelope * noise.rollScale * model.roll * std::sin(pi * phase);
  robot.swayPitch = noise.envelope * noise.pitchScale * model.pitch * std::sin(2.f * pi * phase);
}

void World::sense(SimulatedNao& robot, std::size_t index)
{
  // The torso's tilt against gravity, read off its rotation in the robot frame (inverse of Ry(pitch) * Rx(roll)).
  const Eigen::Matrix3f r = torsoInRobot(static_cast<int>(index)).rotation();
  const Eigen::Vector2f truth(std::atan2(-r(1, 2), std::hypot(r(0, 2), r(2, 2))), std::atan2(r(0, 2), r(2, 2)));
  const NoiseModel& model = scene_.noise;
  Eigen::Vector2f reading = truth;
  float yaw = 0.f, pitch = 0.f;
  if(model.enabled)
  {
    RobotNoise& noise = ode->bodies[index].noise;
    noise.history.push_front(truth);
    const std::size_t lag = static_cast<std::size_t>(std::lround(model.inertial.lag / stepSize));
    while(noise.history.size() > lag + 1)
      noise.history.pop_back();
    reading = noise.history.back() + noise.bias;
    reading.x() += tessera::gaussian(noise.inertial, model.inertial.noise);
    reading.y() += tessera::gaussian(noise.inertial, model.inertial.noise);
    yaw = tessera::gaussian(noise.headJoints, model.headJoints);
    pitch = tessera::gaussian(noise.headJoints, model.headJoints);
  }
  robot.inertialRoll = reading.x();
  robot.inertialPitch = reading.y();
  robot.headYawNoise = yaw;
  robot.headPitchNoise = pitch;
}
} // namespace tessera
