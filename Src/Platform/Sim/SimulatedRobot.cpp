#include "Platform/Sim/SimulatedRobot.h"

#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GroundTruthBall.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Infrastructure/InertialData.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/MotionControl/OdometryData.h"
#include "Representations/Perception/TorsoMatrix.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
SimulatedRobot::SimulatedRobot(World& world, Renderer& renderer, int robotIndex, const CameraIntrinsics& intrinsics,
                               const std::vector<std::string>& platformRepresentations)
    : world(world), renderer(renderer), index(robotIndex), intrinsics(intrinsics)
{
  auto listed = [&](const char* name) {
    return std::find(platformRepresentations.begin(), platformRepresentations.end(), name) != platformRepresentations.end();
  };
  oraclePose = listed(representationName<RobotPose>());
  oracleSide = listed(representationName<SideConfidence>());
  if(robotIndex < 0 || robotIndex >= static_cast<int>(world.robots().size()))
    throw std::out_of_range("SimulatedRobot: the world has no robot " + std::to_string(robotIndex));
}

void SimulatedRobot::writeFrame(Blackboard& blackboard, CameraId camera)
{
  const SimulatedNao& robot = world.robots()[static_cast<std::size_t>(index)];
  const double time = world.time();

  const CameraInfo& info = intrinsics[camera];
  blackboard.provide<CameraInfo>() = info;
  renderer.renderCamera(world.cameraPose(index, camera == CameraId::upper), info, world.renderState(), index,
                        blackboard.provide<Image>());

  blackboard.provide<FrameInfo>() = FrameInfo{time, frames++};
  blackboard.provide<JointAngles>() = JointAngles{robot.headYaw, robot.headPitch, time};

  // Torso in the robot frame: the global torso pose seen from the ground point below the
  // hip, turned with the robot's heading.
  const Eigen::Isometry3f ground =
      Eigen::Translation3f(robot.pose.translation.x(), robot.pose.translation.y(), 0.f) *
      Eigen::AngleAxisf(robot.pose.rotation, Eigen::Vector3f::UnitZ());
  TorsoMatrix& torso = blackboard.provide<TorsoMatrix>();
  torso.pose = ground.inverse() * world.torsoPose(index);
  torso.isValid = robot.posture == NaoPosture::upright;

  InertialData& inertial = blackboard.provide<InertialData>();
  const Eigen::Matrix3f r = torso.pose.rotation();
  inertial.pitch = std::atan2(r(0, 2), r(2, 2)) ;
  inertial.roll = std::atan2(-r(1, 2), std::hypot(r(0, 2), r(2, 2)));
  inertial.fallen = robot.posture != NaoPosture::upright;
  inertial.timestamp = time;

  blackboard.provide<OdometryData>() = OdometryData{robot.odometry, time};

  blackboard.provide<GroundTruthRobotPose>() =
      GroundTruthRobotPose{toTeamFrame(robot.pose), robot.posture == NaoPosture::upright, time};
  const BallState ball = world.ball();
  GroundTruthBall& trueBall = blackboard.provide<GroundTruthBall>();
  trueBall.position = toTeamFrame(Eigen::Vector2f(ball.position.head<2>()));
  trueBall.velocity = toTeamFrame(Eigen::Vector2f(ball.velocity.head<2>()));
  trueBall.relative = robot.pose.inverse() * Eigen::Vector2f(ball.position.head<2>());
  trueBall.timestamp = time;

  if(oraclePose)
  {
    RobotPose& pose = blackboard.provide<RobotPose>();
    pose.pose = toTeamFrame(robot.pose);
    pose.covariance = Eigen::Matrix3f::Identity() * 1e-6f;
    pose.isValid = true;
    pose.validity = 1.f;
    pose.timestamp = time;
  }
  if(oracleSide)
    blackboard.provide<SideConfidence>().confidence = 1.f;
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
