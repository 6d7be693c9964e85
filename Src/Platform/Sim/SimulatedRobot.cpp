#include "Platform/Sim/SimulatedRobot.h"

#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GroundTruthBall.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Infrastructure/InertialData.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Representations/MotionControl/OdometryData.h"
#include "Representations/Perception/TorsoMatrix.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tessera
{
SimulatedRobot::SimulatedRobot(World& world, Renderer& renderer, int robotIndex, const CameraIntrinsics& intrinsics)
    : world(world), renderer(renderer), index(robotIndex), intrinsics(intrinsics),
      imageNoise(world.scene().noise.enabled ? world.scene().noise.image : ImageNoiseLevels{0.f, 0.f},
                 robotRandom(world.scene().seed, world.robots().at(static_cast<std::size_t>(robotIndex)).team,
                             world.robots().at(static_cast<std::size_t>(robotIndex)).number, NoiseSource::image)),
      exposure{CameraExposure(world.scene().camera), CameraExposure(world.scene().camera)}
{
  if(robotIndex < 0 || robotIndex >= static_cast<int>(world.robots().size()))
    throw std::out_of_range("SimulatedRobot: the world has no robot " + std::to_string(robotIndex));
}

void SimulatedRobot::writeFrame(Blackboard& blackboard, CameraId camera, Renderer& renderer)
{
  const World& world = this->world;
  const SimulatedNao& robot = world.robots()[static_cast<std::size_t>(index)];
  const double time = world.time();

  const CameraInfo& info = intrinsics[camera];
  blackboard.provide<CameraInfo>() = info;
  Image& image = blackboard.provide<Image>();
  CameraExposure& automatics = exposure[static_cast<int>(camera)];
  const CameraAutomatics& settings = world.scene().camera;
  const bool automatic = settings.autoExposure || settings.autoWhiteBalance;
  renderer.renderCamera(world.cameraPose(index, camera == CameraId::upper), info, world.renderState(), index, image,
                        automatics.gains());
  imageNoise.apply(image);
  // The chip measures the frame it delivered and sets the gains of the next one.
  if(automatic)
    automatics.update(image, time);

  blackboard.provide<FrameInfo>() = FrameInfo{time, frames++};
  blackboard.provide<JointAngles>() =
      JointAngles{robot.headYaw + robot.headYawNoise, robot.headPitch + robot.headPitchNoise, time};

  InertialData& inertial = blackboard.provide<InertialData>();
  inertial.roll = robot.inertialRoll;
  inertial.pitch = robot.inertialPitch;
  inertial.fallen = robot.posture != NaoPosture::upright;
  inertial.timestamp = time;

  // As a NAO's platform does: the hip's height from the legs (here the body's own), the
  // torso's tilt from the inertial unit (NaoSensors.h). Without noise, the body's exact rotation.
  TorsoMatrix& torso = blackboard.provide<TorsoMatrix>();
  torso.pose = world.torsoInRobot(index);
  if(world.scene().noise.enabled)
    torso.pose.linear() = (Eigen::AngleAxisf(inertial.pitch, Eigen::Vector3f::UnitY()) *
                           Eigen::AngleAxisf(inertial.roll, Eigen::Vector3f::UnitX()))
                              .toRotationMatrix();
  torso.isValid = robot.posture == NaoPosture::upright;

  blackboard.provide<OdometryData>() = OdometryData{robot.odometry, time};

  blackboard.provide<GroundTruthRobotPose>() =
      GroundTruthRobotPose{toTeamFrame(robot.pose), robot.posture == NaoPosture::upright, time};
  const BallState ball = world.ball();
  GroundTruthBall& trueBall = blackboard.provide<GroundTruthBall>();
  trueBall.position = toTeamFrame(Eigen::Vector2f(ball.position.head<2>()));
  trueBall.velocity = toTeamFrame(Eigen::Vector2f(ball.velocity.head<2>()));
  trueBall.relative = robot.pose.inverse() * Eigen::Vector2f(ball.position.head<2>());
  trueBall.timestamp = time;
}

void SimulatedRobot::applyRequests(const Blackboard& blackboard)
{
  NaoCommand& command = world.robots()[static_cast<std::size_t>(index)].command;
  if(blackboard.contains(representationName<MotionRequest>()))
  {
    const MotionRequest& motion = blackboard.get<MotionRequest>();
    command.walkSpeed = motion.walkSpeed;
    command.kick = motion.kick;
  }
  if(blackboard.contains(representationName<HeadMotionRequest>()))
  {
    const HeadMotionRequest& head = blackboard.get<HeadMotionRequest>();
    command.headYaw = head.yaw;
    command.headPitch = head.pitch;
    command.headSpeed = head.speed;
  }
}
} // namespace tessera
