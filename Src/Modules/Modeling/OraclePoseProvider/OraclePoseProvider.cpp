#include "Modules/Modeling/OraclePoseProvider/OraclePoseProvider.h"

namespace tessera
{
void OraclePoseProvider::update()
{
  // Known exactly, upright or fallen (a fallen robot still lies where it lies). The
  // covariance is not zero so that whoever inverts it can.
  robotPose->pose = groundTruthRobotPose->pose;
  robotPose->covariance = Eigen::Matrix3f::Identity() * 1e-6f;
  robotPose->isValid = true;
  robotPose->validity = 1.f;
  robotPose->timestamp = groundTruthRobotPose->timestamp;
  sideConfidence->confidence = 1.f;
}

MAKE_MODULE(OraclePoseProvider)
} // namespace tessera
