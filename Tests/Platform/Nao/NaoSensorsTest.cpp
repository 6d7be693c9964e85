// JointAngles, InertialData and TorsoMatrix from LoLA's sensor values, against numbers
// worked out by hand and against the reading of roll and pitch off a torso rotation that
// the Sim platform uses (an independent formula).
#include "Platform/Nao/NaoSensors.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tessera;

TEST(NaoSensors, HeadJointsAndInertialAnglesComeStraightFromLola)
{
  LolaSensors sensors;
  sensors.position[0] = -0.4f;
  sensors.position[1] = 0.25f;
  sensors.angles = {0.1f, -0.3f};
  const JointAngles joints = jointAnglesFromLola(sensors, 1.5);
  EXPECT_FLOAT_EQ(joints.headYaw, -0.4f);
  EXPECT_FLOAT_EQ(joints.headPitch, 0.25f);
  EXPECT_DOUBLE_EQ(joints.timestamp, 1.5);
  const InertialData inertial = inertialDataFromLola(sensors, 2.0, 0.8f);
  EXPECT_FLOAT_EQ(inertial.roll, 0.1f);
  EXPECT_FLOAT_EQ(inertial.pitch, -0.3f);
  EXPECT_FALSE(inertial.fallen);
  EXPECT_DOUBLE_EQ(inertial.timestamp, 2.0);

  sensors.angles = {0.f, 0.81f};
  EXPECT_TRUE(inertialDataFromLola(sensors, 0, 0.8f).fallen);
  sensors.angles = {-0.9f, 0.f};
  EXPECT_TRUE(inertialDataFromLola(sensors, 0, 0.8f).fallen);
}

TEST(NaoSensors, UprightTorsoStandsOnStraightLegs)
{
  const RobotDimensions dimensions;
  const TorsoMatrix torso = torsoMatrixFromInertial(InertialData{}, dimensions);
  EXPECT_TRUE(torso.isValid);
  EXPECT_TRUE(torso.pose.linear().isIdentity(1e-6f));
  // 0.100 upper leg + 0.1029 lower leg + 0.04519 foot height.
  EXPECT_NEAR(torso.pose.translation().z(), 0.24809f, 1e-6f);
  EXPECT_NEAR(torso.pose.translation().head<2>().norm(), 0.f, 1e-9f);
}

TEST(NaoSensors, LeaningForwardTiltsTheTorsoAndLowersTheHip)
{
  InertialData inertial;
  inertial.pitch = 0.1f;
  const TorsoMatrix torso = torsoMatrixFromInertial(inertial, RobotDimensions{});
  // The torso's forward axis points 0.1 rad below the horizon: (cos 0.1, 0, -sin 0.1).
  const Eigen::Vector3f forward = torso.pose.linear() * Eigen::Vector3f::UnitX();
  EXPECT_NEAR(forward.x(), 0.995004f, 1e-6f);
  EXPECT_NEAR(forward.z(), -0.0998334f, 1e-6f);
  EXPECT_NEAR(torso.pose.translation().z(), 0.04519f + 0.2029f * 0.995004f, 1e-6f);

  inertial.roll = 0.2f; // and leaning to the right: the left axis points up, by sin 0.2 cos 0.1
  const Eigen::Vector3f left =
      torsoMatrixFromInertial(inertial, RobotDimensions{}).pose.linear() * Eigen::Vector3f::UnitY();
  EXPECT_NEAR(left.z(), 0.198669f * 0.995004f, 1e-6f);
}

TEST(NaoSensors, RollAndPitchReadBackOffTheTorsoRotation)
{
  for(const auto& [roll, pitch] : {std::pair{0.2f, -0.15f}, std::pair{-0.35f, 0.4f}, std::pair{0.f, 0.6f}})
  {
    InertialData inertial;
    inertial.roll = roll;
    inertial.pitch = pitch;
    const Eigen::Matrix3f r = torsoMatrixFromInertial(inertial, RobotDimensions{}).pose.linear();
    EXPECT_NEAR(std::atan2(r(0, 2), r(2, 2)), pitch, 1e-6f);
    EXPECT_NEAR(std::atan2(-r(1, 2), std::hypot(r(0, 2), r(2, 2))), roll, 1e-6f);
  }
}

TEST(NaoSensors, FallenTorsoIsInvalid)
{
  InertialData inertial;
  inertial.pitch = 1.4f;
  inertial.fallen = true;
  EXPECT_FALSE(torsoMatrixFromInertial(inertial, RobotDimensions{}).isValid);
}
