// The field model and its line distance map: distances to the markings of both fields at
// points worked out by hand, the goal posts' foot points, samples along the markings,
// and the precomputed map against the exact distance at random points (within the
// bilinear bound) and beyond its border (an upper bound).
#include "Tools/Field/FieldModel.h"
#include "Framework/Config.h"
#include "Tools/Field/LineDistanceMap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tessera;

namespace
{
FieldDimensions currentField()
{
  return readJsonFile(TESSERA_SOURCE_DIR "/Config/Locations/Hall2024/fieldDimensions.json").get<FieldDimensions>();
}
} // namespace

TEST(FieldModel, DistancesToTheMarkingsOfThe2012Field)
{
  const FieldModel field{FieldDimensions{}};
  // On the centre line and mark; on the centre circle (radius 0.6 to the line's centre).
  EXPECT_NEAR(field.distanceToMarkings({0.f, 0.f}), 0.f, 1e-6f);
  EXPECT_NEAR(field.distanceToMarkings({0.6f, 0.f}), 0.f, 1e-6f);
  // (0.3, 0.1): circle |0.316 - 0.6| = 0.284, centre line 0.3, centre mark bar (to 0.05, 0):
  // sqrt(0.25^2 + 0.1^2) = 0.269.
  EXPECT_NEAR(field.distanceToMarkings({0.3f, 0.1f}), std::hypot(0.25f, 0.1f), 1e-5f);
  // (1.5, 1): the penalty area's front line at x = 3 - 0.6 + 0.025 = 2.425 (|y| <= 1.075)
  // is 0.925 away; the side line (y = 1.975) 0.975, the circle 1.203, the mark 0.996.
  EXPECT_NEAR(field.distanceToMarkings({1.5f, 1.f}), 0.925f, 1e-5f);
  // (2, 0.5): that front line, 0.425; the penalty mark's bar end (1.25, 0), 0.901.
  EXPECT_NEAR(field.distanceToMarkings({2.f, 0.5f}), 0.425f, 1e-5f);
  // A goal line's centre at x = 2.975; a side line's at y = 1.975; symmetric on the other side.
  EXPECT_NEAR(field.distanceToMarkings({-2.9f, 1.5f}), 0.075f, 1e-5f);
  EXPECT_NEAR(field.distanceToMarkings({-0.5f, -1.9f}), 0.075f, 1e-5f);
  // Beyond the corner (2.975, 1.975): straight to it.
  EXPECT_NEAR(field.distanceToMarkings({3.275f, 2.375f}), 0.5f, 1e-5f);
}

TEST(FieldModel, TheNearestMarkingPointsOfThe2012Field)
{
  const FieldModel field{FieldDimensions{}};
  // The same points as above: the centre mark's bar end, the penalty area's front line, the
  // circle along the ray from its centre, the corner.
  EXPECT_TRUE(field.nearestMarkingPoint({0.3f, 0.1f}).isApprox(Eigen::Vector2f(0.05f, 0.f), 1e-5f));
  EXPECT_TRUE(field.nearestMarkingPoint({1.5f, 1.f}).isApprox(Eigen::Vector2f(2.425f, 1.f), 1e-5f));
  EXPECT_TRUE(field.nearestMarkingPoint({0.f, 0.8f}).isApprox(Eigen::Vector2f(0.f, 0.8f), 1e-5f)); // centre line
  EXPECT_TRUE(field.nearestMarkingPoint({0.4f, 0.6f})
                  .isApprox(Eigen::Vector2f(0.4f, 0.6f) * (0.6f / std::hypot(0.4f, 0.6f)), 1e-5f));
  EXPECT_TRUE(field.nearestMarkingPoint({3.275f, 2.375f}).isApprox(Eigen::Vector2f(2.975f, 1.975f), 1e-5f));
  // Always at the distance the model gives.
  for(const Eigen::Vector2f& p :
      {Eigen::Vector2f(-1.2f, 0.4f), Eigen::Vector2f(2.1f, -1.3f), Eigen::Vector2f(0.f, 0.f)})
    EXPECT_NEAR((field.nearestMarkingPoint(p) - p).norm(), field.distanceToMarkings(p), 1e-6f);
}

TEST(FieldModel, DistancesToTheMarkingsOfTheCurrentField)
{
  const FieldModel field{currentField()};
  // (3.7, 0.3): the goal area's front line at x = 4.5 - 0.6 + 0.025 = 3.925 (|y| <= 1.075)
  // is 0.225 away; the penalty area's at 2.875 is 0.825, the penalty mark's bar end
  // (3.25, 0) is 0.541, the goal line (4.475) 0.775.
  EXPECT_NEAR(field.distanceToMarkings({3.7f, 0.3f}), 0.225f, 1e-5f);
  // (2.5, 1.5): the penalty area's front line at x = 2.875 reaches to |y| = 2 - 0.025,
  // 0.375 away; its side line's end (2.875, 1.975) is 0.605 away.
  EXPECT_NEAR(field.distanceToMarkings({2.5f, 1.5f}), 0.375f, 1e-5f);
  // (1, 0): the centre circle, radius 0.75, 0.25 away; the centre mark's bar end 0.95.
  EXPECT_NEAR(field.distanceToMarkings({1.f, 0.f}), 0.25f, 1e-5f);
}

TEST(FieldModel, GoalPostsStandOnTheGoalLinesAsSeenFromTheField)
{
  const FieldModel field{FieldDimensions{}};
  // Centres at x = 3 - 0.05 + 0.05, y = 1.4 / 2 + 0.05.
  const std::array<Eigen::Vector2f, 4> expected = {Eigen::Vector2f(3.f, 0.75f), Eigen::Vector2f(3.f, -0.75f),
                                                   Eigen::Vector2f(-3.f, -0.75f), Eigen::Vector2f(-3.f, 0.75f)};
  const std::array<PostSide, 4> sides = {PostSide::left, PostSide::right, PostSide::left, PostSide::right};
  for(std::size_t i = 0; i < 4; ++i)
  {
    EXPECT_NEAR((field.posts[i].position - expected[i]).norm(), 0.f, 1e-6f) << i;
    EXPECT_EQ(field.posts[i].side, sides[i]) << i;
    EXPECT_EQ(field.posts[i].opponentGoal, i < 2) << i;
  }
  const FieldModel current{currentField()};
  EXPECT_NEAR(current.posts[0].position.x(), 4.5f, 1e-6f);
  EXPECT_NEAR(current.posts[0].position.y(), 0.8f, 1e-6f);
}

TEST(FieldModel, SamplesLieOnTheMarkingsAndCoverThem)
{
  const FieldModel field{currentField()};
  const std::vector<FieldModel::Sample> samples = field.sample(0.1f);
  std::vector<int> perLine(field.lines.size(), 0);
  int onCircle = 0;
  for(const FieldModel::Sample& sample : samples)
  {
    EXPECT_LT(field.distanceToMarkings(sample.point), 1e-5f);
    if(sample.line >= 0)
    {
      ++perLine[static_cast<std::size_t>(sample.line)];
      const FieldLine& line = field.lines[static_cast<std::size_t>(sample.line)];
      EXPECT_LT(distanceToSegment(sample.point, line.from, line.to), 1e-5f);
    }
    else
    {
      ++onCircle;
      EXPECT_NEAR(sample.point.norm(), 0.75f, 1e-5f);
    }
  }
  for(std::size_t i = 0; i < field.lines.size(); ++i)
  {
    const float length = (field.lines[i].to - field.lines[i].from).norm();
    EXPECT_GE(perLine[i], 2) << i;
    EXPECT_LE(length / static_cast<float>(perLine[i] - 1), 0.15f) << i; // about 0.1 apart
  }
  EXPECT_EQ(onCircle, static_cast<int>(std::lround(2.f * 3.14159265f * 0.75f / 0.1f)));
  // 5 outer/centre lines, 3 a penalty area, 3 a goal area, 2 bars a penalty mark, 1 more at the
  // centre.
  EXPECT_EQ(field.lines.size(), 5u + 2u * (3u + 3u + 2u) + 1u);
}

TEST(LineDistanceMap, AgreesWithTheExactDistanceWithinTheBilinearBound)
{
  for(const FieldDimensions& dimensions : {FieldDimensions{}, currentField()})
  {
    const FieldModel field{dimensions};
    const LineDistanceMap map(field, 0.02f, 0.5f);
    std::mt19937 random(3);
    std::uniform_real_distribution<float> x(-field.carpetHalfLength - 0.5f, field.carpetHalfLength + 0.5f);
    std::uniform_real_distribution<float> y(-field.carpetHalfWidth - 0.5f, field.carpetHalfWidth + 0.5f);
    float worst = 0.f;
    for(int i = 0; i < 5000; ++i)
    {
      const Eigen::Vector2f p(x(random), y(random));
      worst = std::max(worst, std::abs(map.distance(p) - field.distanceToMarkings(p)));
    }
    EXPECT_LE(worst, 0.02f / std::sqrt(2.f) + 1e-4f);
    // Beyond the map: the value at the border plus the way there, so never less than the
    // truth (triangle inequality) and never more than twice the way out on top.
    for(const Eigen::Vector2f& p : {Eigen::Vector2f(10.f, 0.f), Eigen::Vector2f(-7.f, 6.f), Eigen::Vector2f(0.f, -9.f)})
    {
      const float exact = field.distanceToMarkings(p);
      const float way = std::hypot(std::max(0.f, std::abs(p.x()) - field.carpetHalfLength - 0.5f),
                                   std::max(0.f, std::abs(p.y()) - field.carpetHalfWidth - 0.5f));
      EXPECT_GE(map.distance(p), exact - 0.015f);
      EXPECT_LE(map.distance(p), exact + 2.f * way + 0.05f);
    }
  }
}

TEST(LineDistanceMap, RejectsBadCells)
{
  const FieldModel field{FieldDimensions{}};
  EXPECT_THROW(LineDistanceMap(field, 0.f), std::invalid_argument);
  EXPECT_THROW(LineDistanceMap(field, 0.02f, -1.f), std::invalid_argument);
}
