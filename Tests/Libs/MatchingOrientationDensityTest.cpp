// From offset costs to a density over orientation, and what is read off it, on cases
// worked out by hand.
#include "Libs/Matching/OrientationDensity.h"

#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

using namespace tessera;

namespace
{
float sum(const OrientationBins& bins)
{
  return std::accumulate(bins.begin(), bins.end(), 0.f);
}

Eigen::Vector2f unit(float angleDeg)
{
  return {std::cos(degToRad(angleDeg)), std::sin(degToRad(angleDeg))};
}
} // namespace

TEST(OrientationDensity, BinsAreCentredOnWholeDegrees)
{
  EXPECT_EQ(orientationBin(0.f), 0);
  EXPECT_EQ(orientationBin(degToRad(0.49f)), 0);
  EXPECT_EQ(orientationBin(degToRad(0.51f)), 1);
  EXPECT_EQ(orientationBin(degToRad(-1.f)), 359);
  EXPECT_EQ(orientationBin(pi), 180);
  EXPECT_EQ(orientationBin(-pi), 180);
  EXPECT_EQ(orientationBin(degToRad(725.f)), 5);
  EXPECT_NEAR(binOrientation(270), degToRad(-90.f), 1e-6f);
  EXPECT_NEAR(binOrientation(180), pi, 1e-6f);
}

TEST(OrientationDensity, ImpliedOrientationIsTileDirectionMinusBearing)
{
  // Eight columns whose directions are 0, 45, ..., 315 degrees; two rows, the upper one
  // (indices 8..15) in the same directions. Tiles: row 0 column 1 at bearing +10 deg, row
  // 1 column 0 at bearing -30 deg. Offset d: (45(1 + d) - 10) and (45 d + 30): their
  // circular mean is 45 d + 32.5 deg.
  std::vector<Eigen::Vector2f> directions;
  for(int row = 0; row < 2; ++row)
    for(int c = 0; c < 8; ++c)
      directions.push_back(unit(45.f * static_cast<float>(c)));
  const std::vector<int> ringIndices{1, 8};
  const std::vector<float> bearings{degToRad(10.f), degToRad(-30.f)};
  const std::vector<float> orientations = impliedOrientations(directions, 8, ringIndices, bearings);
  ASSERT_EQ(orientations.size(), 8u);
  for(int d = 0; d < 8; ++d)
    EXPECT_NEAR(
        angleDistance(orientations[static_cast<std::size_t>(d)], degToRad(45.f * static_cast<float>(d) + 32.5f)), 0.f,
        1e-5f)
        << "offset " << d;
}

TEST(OrientationDensity, ImpliedOrientationFollowsTheMatchedColumns)
{
  // One row of eight columns at 0, 45, ... deg; two tiles at bearings +10 and -10 deg.
  // At offset 3 they matched columns 4 and 2 (180 - 10 and 90 + 10: mean 135 deg); at
  // offset 5 the first was occluded (column 6: 270 + 10 = 280 deg); at offset 1 both were
  // occluded, so the undrifted columns 2 and 1 count (80 and 55: mean 67.5 deg).
  std::vector<Eigen::Vector2f> directions;
  for(int c = 0; c < 8; ++c)
    directions.push_back(unit(45.f * static_cast<float>(c)));
  const std::vector<int> ringIndices{1, 0};
  const std::vector<float> bearings{degToRad(10.f), degToRad(-10.f)};
  std::vector<int> matched(16);
  for(int d = 0; d < 8; ++d)
  {
    matched[2 * d] = (1 + d) % 8;
    matched[2 * d + 1] = d;
  }
  matched[6] = 4;
  matched[7] = 2;
  matched[10] = -1;
  matched[11] = 6;
  matched[2] = matched[3] = -1;
  const std::vector<float> orientations = impliedOrientations(directions, 8, ringIndices, bearings, matched);
  EXPECT_NEAR(radToDeg(angleDistance(orientations[3], degToRad(135.f))), 0.f, 1e-4f);
  EXPECT_NEAR(radToDeg(angleDistance(orientations[5], degToRad(280.f))), 0.f, 1e-4f);
  EXPECT_NEAR(radToDeg(angleDistance(orientations[1], degToRad(67.5f))), 0.f, 1e-4f);
  EXPECT_NEAR(radToDeg(angleDistance(orientations[0], degToRad(22.5f))), 0.f, 1e-4f); // 45-10, 0+10
}

TEST(OrientationDensity, InterpolatesLinearlyAroundTheCircle)
{
  // Points at 0, 90, 180, 270 deg with values 1, 0, 0, 0.5.
  const std::vector<float> orientations{0.f, pi / 2.f, pi, -pi / 2.f};
  const std::vector<float> values{1.f, 0.f, 0.f, 0.5f};
  OrientationBins bins;
  interpolateAroundCircle(orientations, values, bins);
  EXPECT_NEAR(bins[0], 1.f, 1e-6f);
  EXPECT_NEAR(bins[45], 0.5f, 1e-5f);
  EXPECT_NEAR(bins[90], 0.f, 1e-6f);
  EXPECT_NEAR(bins[135], 0.f, 1e-6f);
  EXPECT_NEAR(bins[270], 0.5f, 1e-5f);
  EXPECT_NEAR(bins[315], 0.75f, 1e-5f); // half way from 0.5 (270) to 1 (360)
  EXPECT_NEAR(bins[225], 0.25f, 1e-5f);
}

TEST(OrientationDensity, LikelihoodIsExponentialInCostAndNormalized)
{
  // Four offsets at 0, 90, 180, 270 deg (the same at the mirror position), costs 0, 1, 1,
  // 1 at temperature 1: likelihoods 1 and e^-1; bins 0 and 90 stand in the ratio e.
  const std::vector<float> costs{0.f, 1.f, 1.f, 1.f};
  const std::vector<float> orientations{0.f, pi / 2.f, pi, -pi / 2.f};
  const OrientationBins density = orientationDensity(costs, 1.f, orientations, orientations, 0.f);
  EXPECT_NEAR(sum(density), 1.f, 1e-5f);
  EXPECT_NEAR(density[0] / density[90], std::exp(1.f), 1e-4f);
  EXPECT_NEAR(density[180], density[90], 1e-7f);
  EXPECT_EQ(orientationBin(peakOrientation(density)), 0);
}

TEST(OrientationDensity, ReadsTheEstimateNearItAndTheMirrorImageOppositeIt)
{
  // Two offsets; offset 0 is cheap. At the estimate it implies 10 deg, at the mirror
  // position 200 deg (offset 1: 190 and 20). Estimate heading 10 deg: near 10 deg the
  // density follows the estimate's mapping (peak at 10, where weight 1), near 190 deg
  // the mirror's (peak at 200).
  const std::vector<float> costs{0.f, 5.f};
  const std::vector<float> atEstimate{degToRad(10.f), degToRad(190.f)};
  const std::vector<float> atMirror{degToRad(200.f), degToRad(20.f)};
  const OrientationBins density = orientationDensity(costs, 1.f, atEstimate, atMirror, degToRad(10.f));
  EXPECT_EQ(orientationBin(peakOrientation(density)), 10);
  // At 190 deg (weight 0 for the estimate) the mirror mapping reads offset 0 at 200 and
  // offset 1 at 20: 190 lies 170/180 of the way from 20 to 200 along the shorter arc.
  const float l1 = std::exp(-5.f);
  const float at190 = l1 + (170.f / 180.f) * (1.f - l1);
  const float at10 = 1.f; // estimate mapping, weight 1
  EXPECT_NEAR(density[190] / density[10], at190 / at10, 1e-4f);
}

TEST(OrientationDensity, MirroredProbabilityComparesTheTwoHalves)
{
  OrientationBins density{};
  density[10] = 0.75f;
  density[190] = 0.25f;
  EXPECT_NEAR(mirroredProbability(density, degToRad(10.f), pi / 2.f), 0.25f, 1e-6f);
  EXPECT_NEAR(mirroredProbability(density, degToRad(190.f), pi / 2.f), 0.75f, 1e-6f);
  // Half-window 30 deg: mass at 60 deg from the estimate counts to neither side.
  density[70] = 1.f;
  EXPECT_NEAR(mirroredProbability(density, degToRad(10.f), degToRad(30.f)), 0.25f, 1e-6f);
  // A bin exactly 90 deg away counts half to each side.
  OrientationBins border{};
  border[100] = 1.f;
  EXPECT_NEAR(mirroredProbability(border, degToRad(10.f), pi / 2.f), 0.5f, 1e-6f);
  EXPECT_NEAR(mirroredProbability(OrientationBins{}, 0.f, pi / 2.f), 0.5f, 1e-6f);
}

TEST(OrientationDensity, InformativenessIsOneMinusRelativeEntropy)
{
  OrientationBins flat;
  flat.fill(1.f / orientationBins);
  EXPECT_NEAR(informativeness(flat), 0.f, 1e-5f);
  OrientationBins one{};
  one[42] = 1.f;
  EXPECT_NEAR(informativeness(one), 1.f, 1e-6f);
  OrientationBins two{};
  two[0] = two[180] = 0.5f;
  EXPECT_NEAR(informativeness(two), 1.f - std::log(2.f) / std::log(360.f), 1e-5f);
}

TEST(OrientationDensity, NormalizeFlattensEmptyBins)
{
  OrientationBins zero{};
  normalize(zero);
  EXPECT_NEAR(zero[7], 1.f / 360.f, 1e-7f);
  EXPECT_NEAR(sum(zero), 1.f, 1e-5f);
}
