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

TEST(SideBelief, AJumpToTheMirrorImageTurnsTheBeliefOverAJumpElsewhereLosesIt)
{
  const Pose2f previous(0.3f, 1.f, 0.5f);
  const float jump = 1.f; // clusterRadius 0.5 m + clusterAngle 0.5 rad
  SideBelief belief;
  belief.reset(true);
  // Within the cluster's extent (0.2 m + 0.1 rad): no jump.
  belief.followEstimate(previous, Pose2f(0.4f, 1.2f, 0.5f), jump);
  EXPECT_NEAR(belief.logOdds(), 4.595120f, 1e-5f);
  // Near the mirror image (-1, -0.5) turned by pi: the same belief about the other pose.
  belief.followEstimate(previous, Pose2f(0.3f - pi, -0.9f, -0.5f), jump);
  EXPECT_NEAR(belief.logOdds(), -4.595120f, 1e-5f);
  // Elsewhere (relocalized): the symmetric percepts cannot say on which side.
  belief.followEstimate(previous, Pose2f(0.3f, 2.f, -1.f), jump);
  EXPECT_EQ(belief.logOdds(), 0.f);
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
