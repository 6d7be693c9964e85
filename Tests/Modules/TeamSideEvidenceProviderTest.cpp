// The TeamSideEvidenceProvider in a cycle on ball and pose situations built by hand: a teammate
// whose ball lies where this robot's does (the estimate is right), one whose ball lies at its
// mirror image (the estimate is mirrored), a teammate unsure of its side (ignored), a ball at the
// centre (no word either way), each message taken once, and a robot sure of its side outvoted only
// by two sure teammates; the log-odds worked out by hand from the module's formula.
#include "Modules/Modeling/TeamSideEvidenceProvider/TeamSideEvidenceProvider.h"
#include "Framework/Cycle.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tessera;

namespace
{
struct EvidenceCycle
{
  Cycle cycle{[]
              {
                Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
                config.setOverride("teamSideEvidenceProvider", nlohmann::json{{"gain", 1.0}});
                return config;
              }(),
              ModulesConfig{{"Teammates", "FrameInfo", "GameState", "RobotPose", "BallModel", "SideConfidence"},
                            {{"TeamSideEvidence", "TeamSideEvidenceProvider"}}}};

  /**
   * This robot at (1, 0) facing +x, certain of its position but not of its side (0.5), the ball 1 m
   * ahead (field (2, 0)), seen now.
   */
  EvidenceCycle()
  {
    Blackboard& b = cycle.blackboard();
    b.provide<FrameInfo>() = FrameInfo{10.0, 300};
    b.provide<GameState>().phase = GamePhase::playing;
    RobotPose& pose = b.provide<RobotPose>();
    pose.pose = Pose2f(0.f, 1.f, 0.f);
    pose.covariance.setZero();
    pose.isValid = true;
    BallModel& ball = b.provide<BallModel>();
    ball.position = Eigen::Vector2f(1.f, 0.f);
    ball.lastSeen = 10.0;
    ball.isValid = true;
  }

  /** One cycle with these teammates' messages, each received at `received` (a new message each time). */
  const TeamSideEvidence& run(std::vector<Teammate> teammates)
  {
    received += 0.01;
    for(Teammate& t : teammates)
      t.receivedAt = received;
    cycle.blackboard().provide<Teammates>().teammates = teammates;
    cycle.run();
    return cycle.blackboard().get<TeamSideEvidence>();
  }
  double received = 9.5;
};

/** A teammate at (-1, 1) facing +x, sure of its side, which saw the ball at `ball` (its robot frame) now. */
Teammate teammate(const Eigen::Vector2f& ball, float sideConfidence = 0.99f)
{
  Teammate t;
  t.number = 2;
  t.poseValid = true;
  t.pose = Pose2f(0.f, -1.f, 1.f);
  t.sideConfidence = sideConfidence;
  t.ballSeen = true;
  t.ball = ball;
  t.ballSeenAt = 10.0;
  t.receivedAt = 9.5;
  return t;
}

// Both sightings now and no pose deviation: sigma^2 = ballDeviation^2 = 0.16. The hypothesis the
// balls fit: 0.05 + exp(0) = 1.05; the other, 4 m off: 0.05 + exp(-16 / 0.32) = 0.05 (+2e-22).
const float fullWord = std::log(0.05f / 1.05f); // -3.0445
} // namespace

TEST(TeamSideEvidenceProvider, ATeammateWhoseBallAgreesSaysTheEstimateIsRight)
{
  EvidenceCycle robot;
  // Field (2, 0) from (-1, 1): 3 m ahead, 1 m to the right.
  const TeamSideEvidence& e = robot.run({teammate({3.f, -1.f})});
  EXPECT_EQ(e.teammatesCounted, 1);
  EXPECT_EQ(e.teammatesIgnored, 0);
  EXPECT_NEAR(e.mirroredLogOdds, fullWord, 1e-4f);
  EXPECT_LT(e.mirroredProbability(), 0.05f);
}

TEST(TeamSideEvidenceProvider, ATeammateWhoseBallIsTheMirrorImageSaysTheEstimateIsMirrored)
{
  EvidenceCycle robot;
  // Field (-2, 0), the mirror image of (2, 0): 1 m behind the teammate, 1 m to its right.
  const TeamSideEvidence& e = robot.run({teammate({-1.f, -1.f})});
  EXPECT_EQ(e.teammatesCounted, 1);
  EXPECT_NEAR(e.mirroredLogOdds, -fullWord, 1e-4f);
  EXPECT_GT(e.mirroredProbability(), 0.95f);
}

TEST(TeamSideEvidenceProvider, ATeammateUnsureOfItsSideIsIgnored)
{
  EvidenceCycle robot;
  const TeamSideEvidence& e = robot.run({teammate({-1.f, -1.f}, 0.9f)});
  EXPECT_EQ(e.teammatesCounted, 0);
  EXPECT_EQ(e.teammatesIgnored, 1);
  EXPECT_FLOAT_EQ(e.mirroredLogOdds, 0.f);
  // So is one that has fallen, has no valid pose, or whose ball is older than maxBallAge (2 s).
  Teammate fallen = teammate({-1.f, -1.f}), lost = fallen, stale = fallen;
  fallen.fallen = true;
  lost.poseValid = false;
  stale.ballSeenAt = 7.5;
  EXPECT_EQ(robot.run({fallen, lost, stale}).teammatesIgnored, 3);
}

TEST(TeamSideEvidenceProvider, SureTeammatesAddUpAndABallAtTheCentreSaysNothing)
{
  EvidenceCycle robot;
  Teammate agreeing = teammate({3.f, -1.f}), mirrored = teammate({-1.f, -1.f}), mirroredToo = mirrored;
  mirrored.number = 3;
  mirroredToo.number = 4;
  EXPECT_NEAR(robot.run({agreeing, mirrored, mirroredToo}).mirroredLogOdds, -fullWord, 1e-4f);
  // The ball at the centre is its own mirror image: this robot 1 m behind it, the teammate 1 m before it.
  robot.cycle.blackboard().provide<BallModel>().position = Eigen::Vector2f(-1.f, 0.f);
  EXPECT_NEAR(robot.run({teammate({1.f, -1.f})}).mirroredLogOdds, 0.f, 1e-6f);
}

TEST(TeamSideEvidenceProvider, BallsSeenAtDifferentTimesAreComparedMoreLoosely)
{
  EvidenceCycle robot;
  // Seen 1.5 s apart: sigma^2 = 0.16 + 1.5^2 = 2.41. The teammate's ball at field (-1, 0) lies 3 m
  // from this robot's (2, 0) and 1 m from its mirror image (-2, 0).
  Teammate t = teammate({0.f, -1.f}); // field (-1, 0)
  t.ballSeenAt = 8.5;
  const float expected = std::log(0.05f + std::exp(-1.f / 4.82f)) - std::log(0.05f + std::exp(-9.f / 4.82f));
  EXPECT_NEAR(robot.run({t}).mirroredLogOdds, expected, 1e-4f);
}

TEST(TeamSideEvidenceProvider, AMessageSaysItsWordOnce)
{
  EvidenceCycle robot;
  Teammate t = teammate({-1.f, -1.f});
  t.receivedAt = 9.9;
  robot.cycle.blackboard().provide<Teammates>().teammates = {t};
  robot.cycle.run();
  EXPECT_NEAR(robot.cycle.blackboard().get<TeamSideEvidence>().mirroredLogOdds, -fullWord, 1e-4f);
  // The next cycles, the same message (received at 9.9): nothing new.
  robot.cycle.blackboard().provide<FrameInfo>() = FrameInfo{10.033, 301};
  robot.cycle.run();
  EXPECT_FLOAT_EQ(robot.cycle.blackboard().get<TeamSideEvidence>().mirroredLogOdds, 0.f);
  EXPECT_EQ(robot.cycle.blackboard().get<TeamSideEvidence>().teammatesCounted, 0);
}

TEST(TeamSideEvidenceProvider, ARobotSureOfItsSideIsOutvotedOnlyByTwoSureTeammates)
{
  EvidenceCycle robot;
  robot.cycle.blackboard().provide<SideConfidence>().confidence = 0.99f;
  Teammate two = teammate({-1.f, -1.f}), three = two;
  three.number = 3;
  // One sure teammate against a sure robot: either may have been moved; no word.
  EXPECT_FLOAT_EQ(robot.run({two}).mirroredLogOdds, 0.f);
  // A second one saying the same within maxMessageAge (3 s): both words count, this one's now.
  EXPECT_NEAR(robot.run({three}).mirroredLogOdds, -fullWord, 1e-4f);
  // Agreeing words count from one teammate alone.
  EXPECT_NEAR(robot.run({teammate({3.f, -1.f})}).mirroredLogOdds, fullWord, 1e-4f);
}

TEST(TeamSideEvidenceProvider, BeforePlayingTheTeammatesHaveNoSay)
{
  EvidenceCycle robot;
  robot.cycle.blackboard().provide<GameState>().phase = GamePhase::ready;
  const TeamSideEvidence& e = robot.run({teammate({-1.f, -1.f})});
  EXPECT_EQ(e.teammatesCounted, 0);
  EXPECT_FLOAT_EQ(e.mirroredLogOdds, 0.f);
}

TEST(TeamSideEvidenceProviderParameters, OutOfRangeValuesAreNamed)
{
  TeamSideEvidenceProviderParameters p;
  EXPECT_NO_THROW(p.validate());
  p.outlierProbability = 0.f;
  EXPECT_THROW(
      {
        try
        {
          p.validate();
        }
        catch(const ValueError& e)
        {
          EXPECT_NE(std::string(e.what()).find("outlierProbability"), std::string::npos);
          throw;
        }
      },
      ValueError);
  p = {};
  p.minTeammateSideConfidence = 1.5f;
  EXPECT_THROW(p.validate(), ValueError);
}
