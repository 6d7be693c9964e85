#include "Platform/Nao/NaoSensors.h"

#include <cmath>

namespace tessera
{
JointAngles jointAnglesFromLola(const LolaSensors& sensors, double time)
{
  // LoLA and JointAngles share NAO's conventions: yaw positive to the left, pitch positive down.
  return JointAngles{sensors[LolaJoint::headYaw], sensors[LolaJoint::headPitch], time};
}

InertialData inertialDataFromLola(const LolaSensors& sensors, double time, float fallenAngle)
{
  InertialData inertial;
  inertial.roll = sensors.angles[0];
  inertial.pitch = sensors.angles[1];
  inertial.fallen = std::abs(inertial.roll) > fallenAngle || std::abs(inertial.pitch) > fallenAngle;
  inertial.timestamp = time;
  return inertial;
}

TorsoMatrix torsoMatrixFromInertial(const InertialData& inertial, const RobotDimensions& dimensions)
{
  const Eigen::Matrix3f rotation = (Eigen::AngleAxisf(inertial.pitch, Eigen::Vector3f::UnitY()) *
                                    Eigen::AngleAxisf(inertial.roll, Eigen::Vector3f::UnitX()))
                                       .toRotationMatrix();
  const float legLength = dimensions.upperLegLength + dimensions.lowerLegLength;
  TorsoMatrix torso;
  torso.pose = Eigen::Isometry3f::Identity();
  torso.pose.linear() = rotation;
  torso.pose.translation() = Eigen::Vector3f(0.f, 0.f, dimensions.footHeight + legLength * rotation(2, 2));
  torso.isValid = !inertial.fallen;
  return torso;
}
} // namespace tessera
