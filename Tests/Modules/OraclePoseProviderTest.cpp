// The OraclePoseProvider through a Cycle: the ground truth the simulator writes (already in
// the robot's own team frame) is this frame's RobotPose, exactly, valid and near-certain,
// fallen or not, and the side is known (SideConfidence 1).
#include "Modules/Modeling/OraclePoseProvider/OraclePoseProvider.h"
#include "Framework/Cycle.h"
#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
struct Oracle
{
  Cycle cycle{Config::fromRoot(TESSERA_SOURCE_DIR "/Config"),
              ModulesConfig{{"GroundTruthRobotPose"},
                            {{"RobotPose", "OraclePoseProvider"}, {"SideConfidence", "OraclePoseProvider"}}}};

  const RobotPose& see(const GroundTruthRobotPose& truth)
  {
    cycle.blackboard().provide<GroundTruthRobotPose>() = truth;
    cycle.run();
    return cycle.blackboard().get<RobotPose>();
  }
  float sideConfidence() const { return cycle.blackboard().get<SideConfidence>().confidence; }
};
} // namespace

TEST(OraclePoseProvider, TheTruePoseIsThisFramesEstimate)
{
  Oracle oracle;
  EXPECT_EQ(oracle.cycle.blackboard().get<SideConfidence>().confidence, 0.5f); // undecided before the first frame
  const RobotPose& pose = oracle.see({Pose2f(1.2f, 0.5f, -1.f), true, 0.1});
  EXPECT_EQ(pose.pose.rotation, 1.2f);
  EXPECT_EQ(pose.pose.translation, Eigen::Vector2f(0.5f, -1.f));
  EXPECT_TRUE(pose.isValid);
  EXPECT_EQ(pose.validity, 1.f);
  EXPECT_EQ(pose.timestamp, 0.1);
  EXPECT_TRUE(pose.covariance.isApprox(Eigen::Matrix3f::Identity() * 1e-6f));
  EXPECT_EQ(oracle.sideConfidence(), 1.f);

  // The next frame's truth, not the last frame's.
  oracle.see({Pose2f(-2.f, 3.f, 1.5f), true, 0.2});
  EXPECT_EQ(pose.pose.rotation, -2.f);
  EXPECT_EQ(pose.pose.translation, Eigen::Vector2f(3.f, 1.5f));
  EXPECT_EQ(pose.timestamp, 0.2);
}

TEST(OraclePoseProvider, ThePoseIsInTheRobotsTeamFrameAsTheGroundTruthIs)
{
  // A robot of team 2 at global (1.2, -0.8) facing -x, i.e. towards team 1's goal. Team 2's
  // frame is the global one turned by pi, so the simulator's ground truth for it says
  // (-1.2, 0.8) facing +x: in its own half, facing its opponent's goal. The oracle says the
  // same; it does not turn the frame a second time.
  Oracle oracle;
  const Pose2f global(pi, 1.2f, -0.8f);
  const RobotPose& pose = oracle.see({global.mirrored(), true, 0.0});
  EXPECT_NEAR(pose.pose.translation.x(), -1.2f, 1e-6f);
  EXPECT_NEAR(pose.pose.translation.y(), 0.8f, 1e-6f);
  EXPECT_NEAR(pose.pose.rotation, 0.f, 1e-6f);
}

TEST(OraclePoseProvider, AFallenRobotStillKnowsWhereItLies)
{
  Oracle oracle;
  const RobotPose& pose = oracle.see({Pose2f(0.3f, -2.f, 1.f), false, 4.5});
  EXPECT_TRUE(pose.isValid);
  EXPECT_EQ(pose.validity, 1.f);
  EXPECT_EQ(pose.pose.translation, Eigen::Vector2f(-2.f, 1.f));
  EXPECT_EQ(oracle.sideConfidence(), 1.f);
}
