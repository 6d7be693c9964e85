// The background matcher's density on a synthetic ring of distinct histograms, against
// orientations worked out by hand (robot at the centre: column c is at (c + 0.5) * 5 deg)
// or by casting rays against the wall (robot off the centre).
#include "BackgroundMatcherScene.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace tessera;
using namespace tessera::test;

namespace
{
constexpr int columns = 72; // 5 degrees a column
constexpr float columnDeg = 360.f / columns;

float degreesBetween(float a, float b)
{
  return radToDeg(angleDistance(a, b));
}

struct BackgroundMatching : ::testing::Test
{
  BackgroundWall wall = circularWall(columns);
  std::vector<ColourHistogram> background = randomBackground(wall, 7);
  BackgroundModel model = learnedModel(wall, background);
  BackgroundMatcherParameters parameters;

  OrientationPDF match(const View& view) const
  {
    return matchBackground(model, wall, view.tiles, view.histograms, parameters);
  }
};
} // namespace

TEST_F(BackgroundMatching, PeakIsAtTheKnownOffsetFromTheCentre)
{
  // Estimated heading 20 deg; the robot really is turned by k columns (5k deg).
  const Pose2f estimate(degToRad(20.f), 0.f, 0.f);
  for(const int k : {0, 1, 5, -7, 30, 36})
  {
    SCOPED_TRACE("offset " + std::to_string(k));
    const float truth = estimate.rotation + degToRad(columnDeg * static_cast<float>(k));
    const OrientationPDF pdf = match(see(wall, background, estimate, Pose2f(truth, 0.f, 0.f)));
    ASSERT_TRUE(pdf.isValid);
    EXPECT_EQ(pdf.tilesUsed, 24); // 12 columns in 60 degrees, two rows
    EXPECT_LE(degreesBetween(pdf.peak, truth), 1.f);
    EXPECT_NEAR(std::accumulate(pdf.density.begin(), pdf.density.end(), 0.f), 1.f, 1e-4f);
    EXPECT_GT(pdf.informativeness, 0.5f);
  }
}

TEST_F(BackgroundMatching, PeakIsAtTheTrueOrientationOffTheCentre)
{
  // Heading errors that are no multiple of a column: the density can only place its peak
  // at the orientation of the best offset, within half a column as seen from the robot
  // (columns nearer than the centre look wider than 5 deg), plus a bin.
  const Eigen::Vector2f position(1.5f, -1.f);
  const Pose2f estimate(degToRad(100.f), position);
  for(const float errorDeg : {0.f, 12.f, -23.f, 61.f})
  {
    SCOPED_TRACE("heading error " + std::to_string(errorDeg));
    const float truth = estimate.rotation + degToRad(errorDeg);
    const OrientationPDF pdf = match(see(wall, background, estimate, Pose2f(truth, position)));
    ASSERT_TRUE(pdf.isValid);
    // Apparent width of a column straight ahead: from the wall point hit, its distance and
    // the angle between the ray and the wall's normal there.
    const Eigen::Vector2f u(std::cos(truth), std::sin(truth));
    const float b = position.dot(u), c = position.squaredNorm() - 25.f;
    const Eigen::Vector2f hit = position + (-b + std::sqrt(b * b - c)) * u;
    const float distance = (hit - position).norm();
    const float incidence = std::acos(u.dot(hit.normalized()));
    const float apparentDeg = columnDeg * 5.f / distance * std::cos(incidence);
    EXPECT_LE(degreesBetween(pdf.peak, truth), 0.5f * apparentDeg + 1.f)
        << "column looks " << apparentDeg << " deg wide";
  }
}

TEST_F(BackgroundMatching, OccludedTilesDoNotMoveThePeak)
{
  const Pose2f estimate(degToRad(-40.f), 0.5f, 0.5f);
  const float truth = estimate.rotation + degToRad(3.f * columnDeg);
  std::mt19937 random(3);
  for(const std::vector<int>& occluded : std::vector<std::vector<int>>{{4}, {0, 9}, {6, 7}, {11, 23}})
  {
    View view = see(wall, background, estimate, Pose2f(truth, estimate.translation));
    for(const int j : occluded)
      view.histograms.histograms[static_cast<std::size_t>(j)] = randomHistogram(random); // a robot, a person
    const OrientationPDF pdf = match(view);
    EXPECT_LE(degreesBetween(pdf.peak, truth), 0.5f * columnDeg + 1.f) << "occluded " << occluded.front();
    EXPECT_LT(pdf.mirroredProbability, 0.01f);
  }
}

TEST_F(BackgroundMatching, MirroredPoseEstimatePutsThePeakOppositeIt)
{
  // The truth is off the centre; the estimate is its mirror image, which the symmetric
  // field cannot tell apart. The background can: the peak is at estimate + pi, the truth.
  const Pose2f truth(degToRad(30.f), 1.2f, 0.8f);
  const Pose2f estimate = truth.mirrored();
  const OrientationPDF mirrored = match(see(wall, background, estimate, truth));
  ASSERT_TRUE(mirrored.isValid);
  EXPECT_LE(degreesBetween(mirrored.peak, estimate.rotation + pi), 1.f);
  EXPECT_GT(mirrored.mirroredProbability, 0.99f);

  const OrientationPDF right = match(see(wall, background, truth, truth));
  EXPECT_LE(degreesBetween(right.peak, truth.rotation), 1.f);
  EXPECT_LT(right.mirroredProbability, 0.01f);
}

TEST_F(BackgroundMatching, EmptyModelGivesAFlatUninformativeDensity)
{
  const BackgroundModel empty = emptyBackgroundModel(wall);
  const Pose2f pose(0.3f, 1.f, 1.f);
  const View view = see(wall, background, pose, pose);
  const OrientationPDF pdf = matchBackground(empty, wall, view.tiles, view.histograms, parameters);
  EXPECT_TRUE(pdf.isValid);
  for(const float p : pdf.density)
    ASSERT_FLOAT_EQ(p, 1.f / 360.f);
  EXPECT_NEAR(pdf.informativeness, 0.f, 1e-5f);
  EXPECT_NEAR(pdf.mirroredProbability, 0.5f, 1e-4f);
}

TEST_F(BackgroundMatching, UnlearnedTilesCarryNoEvidence)
{
  // Only the tiles the robot sees at its true heading are learned; the mirrored side is
  // unlearned. The learned match still decides, and forgetting everything the robot does
  // not see changes nothing where it does.
  const Pose2f pose(degToRad(75.f), -1.f, 0.5f);
  const View view = see(wall, background, pose, pose);
  BackgroundModel partial = emptyBackgroundModel(wall);
  for(const VisibleTile& tile : view.tiles.tiles)
    partial.tiles[static_cast<std::size_t>(tile.index)] = model.tiles[static_cast<std::size_t>(tile.index)];
  const OrientationPDF pdf = matchBackground(partial, wall, view.tiles, view.histograms, parameters);
  EXPECT_LE(degreesBetween(pdf.peak, pose.rotation), 1.f);
  EXPECT_LT(pdf.mirroredProbability, 0.01f);
}

TEST_F(BackgroundMatching, TooFewTilesGiveNoDensity)
{
  parameters.minTiles = 30; // more than the 24 in view
  const Pose2f pose;
  const OrientationPDF pdf = match(see(wall, background, pose, pose));
  EXPECT_FALSE(pdf.isValid);
  EXPECT_EQ(pdf.informativeness, 0.f);
  EXPECT_FLOAT_EQ(pdf.density[123], 1.f / 360.f);
}

TEST_F(BackgroundMatching, HierarchicalMatchingFindsTheSamePeak)
{
  const Eigen::Vector2f position(-0.7f, 1.1f);
  const Pose2f estimate(degToRad(-150.f), position);
  for(const float errorDeg : {0.f, 14.f, -33.f, 180.f})
  {
    SCOPED_TRACE("heading error " + std::to_string(errorDeg));
    const View view = see(wall, background, estimate, Pose2f(estimate.rotation + degToRad(errorDeg), position));
    const OrientationPDF flat = match(view);
    parameters.hierarchical = true;
    const OrientationPDF hierarchical = match(view);
    parameters.hierarchical = false;
    EXPECT_LE(degreesBetween(hierarchical.peak, flat.peak), 1.f);
  }
}

TEST_F(BackgroundMatching, RejectsTilesOfAnotherWall)
{
  const Pose2f pose;
  View view = see(wall, background, pose, pose);
  view.tiles.tiles[2].column = columns + 3;
  EXPECT_THROW(match(view), std::invalid_argument);
  const BackgroundModel other = emptyBackgroundModel(circularWall(64));
  EXPECT_THROW(matchBackground(other, wall, view.tiles, view.histograms, parameters), std::invalid_argument);
}
