// SideBelief on hand-worked numbers (default parameters: gain 0.1, reliability 0.85, flip
// below 0.1, known side 0.99, saturation 0.999): a start on the own half, compass evidence
// of a known strength and its clamp, how many contradicting frames turn a known side,
// saturation, fading with sensor resets (not once decided), jumps of the estimate, and the
// cap by the particles' mass.
#include "Modules/Modeling/SelfLocator/SideBelief.h"

#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tessera;

namespace
{
/** Mass `near` at 0 degrees, the rest at 180 degrees: mirroredProbability at orientation 0 is 1 - near. */
OrientationBins twoBins(float near)
{
  OrientationBins density{};
  density[0] = near;
  density[180] = 1.f - near;
  return density;
}
} // namespace

TEST(SideBelief, AStartOnTheOwnHalfDecidesTheSideAnUnknownStartLeavesItOpen)
{
  SideBelief belief;
  belief.reset(true);
  // logit(0.99) = ln 99.
  EXPECT_NEAR(belief.logOdds(), 4.595120f, 1e-5f);
  EXPECT_NEAR(belief.confidence(), 0.99f, 1e-6f);
  EXPECT_TRUE(belief.decided());
  EXPECT_FALSE(belief.estimateMirrored());
  belief.reset(false);
  EXPECT_EQ(belief.logOdds(), 0.f);
  EXPECT_EQ(belief.confidence(), 0.5f);
  EXPECT_FALSE(belief.decided());
}

TEST(SideBelief, CompassEvidenceAddsItsLogOddsTimesTheGain)
{
  SideBelief belief;
  belief.reset(false);
  // 0.8 of the mass at the estimate's orientation, 0.2 at the opposite one: log-odds ln 4,
  // inside the clamp logit(0.85) = 1.7346; times 0.1.
  belief.observeCompass(twoBins(0.8f), 0.f);
  EXPECT_NEAR(belief.logOdds(), 0.1386294f, 1e-6f);
  // 1 / (1 + 4^-0.1)
  EXPECT_NEAR(belief.confidence(), 0.5346020f, 1e-6f);
  // The same evidence for the opposite orientation takes it back.
  belief.observeCompass(twoBins(0.8f), pi);
  EXPECT_NEAR(belief.logOdds(), 0.f, 1e-6f);
}

TEST(SideBelief, AFrameSaysAtMostWhatTheCompassReliabilityAllows)
{
  SideBelief belief;
  belief.reset(false);
  // 0.99 of the mass opposite: log-odds -ln 99 = -4.5951, clamped to -logit(0.85) = -1.7346;
  // times 0.1.
  belief.observeCompass(twoBins(0.01f), 0.f);
  EXPECT_NEAR(belief.logOdds(), -0.1734601f, 1e-6f);

  // Believed up to logit(0.999) = 6.9: unclamped.
  SideBeliefParameters trusting;
  trusting.compassReliability = 0.999f;
  SideBelief believer(trusting);
  believer.reset(false);
  believer.observeCompass(twoBins(0.01f), 0.f);
  EXPECT_NEAR(believer.logOdds(), -0.4595120f, 1e-5f);
}

TEST(SideBelief, AContradictingCompassTurnsAKnownSideAfterFortyFrames)
{
  // From ln 99 = 4.5951 down to logit(0.1) = -2.1972 in steps of 0.17346: 39 frames leave
  // -2.1698 (confidence 0.1025), the 40th -2.3433 (0.0876).
  SideBelief belief;
  belief.reset(true);
  for(int frame = 0; frame < 39; ++frame)
    belief.observeCompass(twoBins(0.f), 0.f);
  EXPECT_NEAR(belief.confidence(), 0.102493f, 1e-4f);
  EXPECT_FALSE(belief.estimateMirrored());
  belief.observeCompass(twoBins(0.f), 0.f);
  EXPECT_NEAR(belief.confidence(), 0.087601f, 1e-4f);
  EXPECT_TRUE(belief.estimateMirrored());
  // The SelfLocator mirrors its particles; the belief is then about the mirror image.
  belief.turnOver();
  EXPECT_NEAR(belief.confidence(), 1.f - 0.087601f, 1e-4f);
  EXPECT_FALSE(belief.estimateMirrored());
}

TEST(SideBelief, TheBeliefSaturatesSoThatItCanStillTurn)
{
  SideBelief belief;
  belief.reset(true);
  for(int frame = 0; frame < 100; ++frame)
    belief.observeCompass(twoBins(1.f), 0.f);
  // logit(0.999) = ln 999 (in float, 1 - 0.999 keeps only a few digits).
  EXPECT_NEAR(belief.logOdds(), 6.906755f, 1e-4f);
  EXPECT_NEAR(belief.confidence(), 0.999f, 1e-6f);
  belief.turnOver();
  EXPECT_NEAR(belief.logOdds(), -6.906755f, 1e-4f);
}

TEST(SideBelief, SensorResetsFadeAnUndecidedBeliefButNotADecidedOne)
{
  SideBelief belief;
  belief.reset(false);
  belief.observeCompass(twoBins(0.8f), 0.f);
  // A quarter of the particles replaced: three quarters of ln 4 / 10 remain.
  belief.fade(0.25f);
  EXPECT_NEAR(belief.logOdds(), 0.1039721f, 1e-6f);

  // Decided: new samples stand on the believed side, so nothing fades, however many.
  belief.reset(true);
  for(int frame = 0; frame < 100; ++frame)
    belief.fade(0.2f);
  EXPECT_NEAR(belief.logOdds(), 4.595120f, 1e-5f);
  EXPECT_TRUE(belief.decided());
}

TEST(SideBelief, AJumpGoesWithWhicheverOfTheNewPoseAndItsMirrorImageContinuesTheOldOne)
{
  const Pose2f previous(0.3f, 1.f, 0.5f);
  const float jump = 1.f;        // clusterRadius 0.5 m + clusterAngle 0.5 rad
  const float known = 4.595120f; // logit(0.99)
  // By hand, with the defaults (moveScale 0.5 m, 0.2 m a radian, teleports 0.01): a pose d
  // away is 0.99 exp(-d / 0.5) + 0.01 plausible, k = log of the pose's over its mirror
  // image's plausibility, odds' = log(e^(odds + k) + 1) - log(e^odds + e^k).
  auto after = [&](const Pose2f& current)
  {
    SideBelief belief;
    belief.reset(true);
    belief.followEstimate(previous, current, jump);
    return belief.logOdds();
  };
  // Within the cluster's extent (0.2 m + 0.1 rad): no jump, the same belief.
  EXPECT_NEAR(after(Pose2f(0.4f, 1.2f, 0.5f)), known, 1e-5f);
  // Near the mirror image (-1, -0.5) turned by pi: 2.147 m + 0.2 pi against 0.1 m, k = -4.0820: turned over.
  EXPECT_NEAR(after(Pose2f(0.3f - pi, -0.9f, -0.5f)), -3.613034f, 1e-4f);
  // Turned by 2.8 rad where it stood (a fall): 0.56 m against 2.236 m + 0.068 m, k = 2.8193: kept.
  EXPECT_NEAR(after(Pose2f(0.3f + 2.8f, 1.f, 0.5f)), 2.663429f, 1e-4f);
  // 1.8 m on: 1.803 m against 3.041 m + 0.2 pi, k = 1.2433: mostly lost (it may have been carried).
  EXPECT_NEAR(after(Pose2f(0.3f, 2.f, -1.f)), 1.211821f, 1e-4f);
  // At the centre, turned a quarter: as near the one as the other (k = 0), the belief is lost.
  EXPECT_NEAR(after(Pose2f(0.3f + pi / 2.f, 0.f, 0.f)), 0.f, 1e-5f);
}

TEST(SideBelief, ContinuationComparesThePosesPlausibilityFromTheLastOne)
{
  SideBelief belief;
  const Pose2f last(0.f, -3.f, 0.f);
  // (-2, 0.5): 1.118 m, plausibility 0.99 e^-2.236 + 0.01; its mirror image (2, -0.5) turned
  // by pi: 5.025 m + 0.628 m, 0.99 e^-11.31 + 0.01: k = 2.4481.
  EXPECT_NEAR(belief.continuation(last, Pose2f(0.f, -2.f, 0.5f)), 2.448142f, 1e-4f);
  EXPECT_NEAR(belief.continuation(last, Pose2f(pi, 2.f, -0.5f)), -2.448142f, 1e-4f);
  SideBeliefParameters wide;
  wide.moveScale = 1.f;
  EXPECT_NEAR(SideBelief(wide).continuation(last, Pose2f(0.f, -2.f, 0.5f)), 3.209560f, 1e-4f);
}

TEST(SideBelief, TheParticlesCapTheConfidenceWhereTheyKeepBothHypotheses)
{
  SideBelief belief;
  belief.reset(true);
  // As much weight at the mirror image as at the estimate: a coin toss, whatever the belief.
  EXPECT_NEAR(belief.confidence(0.3f, 0.3f, 200), 0.5f, 1e-6f);
  // All weight at the estimate: (1 + 0.0025) / (1 + 0.005) = 0.9975, above the belief's 0.99.
  EXPECT_NEAR(belief.confidence(1.f, 0.f, 200), 0.99f, 1e-6f);
  // 0.1 at the mirror image: (0.9 + 0.0025) / (1 + 0.005) = 0.8980.
  EXPECT_NEAR(belief.confidence(0.9f, 0.1f, 200), 0.8980100f, 1e-6f);
}
