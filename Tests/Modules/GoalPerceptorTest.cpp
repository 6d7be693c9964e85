// GoalPerceptor on painted images seen by the horizontal test camera (f = 500 px, 0.5 m
// high): a 2012 post (radius 5 cm, 0.9 m to its top) whose axis stands 3 m ahead has its
// front 2.95 m ahead, which row 240 + 250 / 2.95 = 324.7 sees; it is 500 * 0.1 / 3 = 16.7
// px wide and its top is at row 240 - 500 * 0.4 / 3 = 173.3. The carpet ends 3.7 m ahead,
// at row 240 + 250 / 3.7 = 307.6.
#include "PerceptionTestImage.h"

#include "Representations/Perception/GoalPercept.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tessera
{
using namespace perceptiontest;

namespace
{
/** The carpet up to 3.7 m and a post at columns x0..x0 + 15 with its front at row 324 (foot row 325). */
Painter postScene(int x0)
{
  Painter paint;
  paint.rect(0, 308, 639, 479, green);
  paint.rect(x0, 173, x0 + 15, 324, yellow);
  return paint;
}

const GoalPercept& perceive(PerceptionCycle& cycle, const Painter& paint)
{
  cycle.run(paint.image);
  return cycle.get<GoalPercept>();
}

PerceptionCycle goalCycle()
{
  return PerceptionCycle(Providers{{"FieldBoundary", "FieldBoundaryProvider"}, {"GoalPercept", "GoalPerceptor"}});
}
} // namespace

TEST(GoalPerceptor, PostFromItsFootPointWithTheCrossbarGivingItsSide)
{
  Painter paint = postScene(312);
  paint.rect(328, 173, 599, 189, yellow); // the crossbar, 17 rows thick, going right
  PerceptionCycle cycle = goalCycle();
  const GoalPercept& percept = perceive(cycle, paint);
  ASSERT_EQ(percept.posts.size(), 1u);
  const GoalPost& post = percept.posts[0];
  // Foot at row 325 (first row below the post), column centre (312 + 328) / 2 = 320:
  // ground 250 / 85 = 2.941 m ahead, plus the radius: 2.991 m, straight ahead.
  EXPECT_NEAR(post.positionInImage.x(), 320.f, 0.01f);
  EXPECT_NEAR(post.positionInImage.y(), 325.f, 0.01f);
  EXPECT_NEAR(post.distance, 250.f / 85.f + 0.05f, 1e-3f);
  EXPECT_NEAR(post.bearing, 0.f, 1e-4f);
  EXPECT_NEAR(post.position.x(), post.distance, 1e-4f);
  EXPECT_EQ(post.side, PostSide::left); // seen from the field, the crossbar leaves the left post to the right
}

TEST(GoalPerceptor, CrossbarToTheLeftMakesARightPostAndBearingFollowsTheColumn)
{
  Painter paint = postScene(412); // foot centre at column 420: 100 px right of the centre
  paint.rect(100, 173, 411, 189, yellow);
  PerceptionCycle cycle = goalCycle();
  const GoalPercept& percept = perceive(cycle, paint);
  ASSERT_EQ(percept.posts.size(), 1u);
  const GoalPost& post = percept.posts[0];
  // The foot pixel (420, 325) sees the ground 2.941 m ahead and 2.941 * 100 / 500 = 0.588 m
  // to the right; the axis is 5 cm farther along that ray.
  const Eigen::Vector2f front(250.f / 85.f, -250.f / 85.f * 100.f / 500.f);
  EXPECT_NEAR(post.distance, front.norm() + 0.05f, 1e-3f);
  EXPECT_NEAR(post.bearing, std::atan2(-100.f, 500.f), 1e-4f);
  EXPECT_EQ(post.side, PostSide::right);
}

TEST(GoalPerceptor, TwoPostsAGoalApartAreItsLeftAndRightPost)
{
  // Posts at (3, 0.8) and (3, -0.8): columns 320 -/+ 500 * 0.8 / 3 = 133.3, and no crossbar in view.
  Painter paint;
  paint.rect(0, 308, 639, 479, green);
  paint.rect(178, 173, 193, 324, yellow);
  paint.rect(446, 173, 461, 324, yellow);
  PerceptionCycle cycle = goalCycle();
  const GoalPercept& percept = perceive(cycle, paint);
  ASSERT_EQ(percept.posts.size(), 2u);
  EXPECT_LT(percept.posts[0].positionInImage.x(), percept.posts[1].positionInImage.x());
  EXPECT_EQ(percept.posts[0].side, PostSide::left);
  EXPECT_EQ(percept.posts[1].side, PostSide::right);
  EXPECT_GT(percept.posts[0].bearing, 0.f);
  EXPECT_NEAR((percept.posts[0].position - percept.posts[1].position).norm(), 1.6f, 0.1f);
}

TEST(GoalPerceptor, BackdropAndMisshapenBlobsAreNoPosts)
{
  Painter paint;
  paint.rect(0, 308, 639, 479, green);
  // Yellow of the backdrop, ending at the carpet's edge: no carpet behind it.
  paint.rect(100, 150, 115, 307, yellow);
  // Standing on the carpet but 70 px wide where a post would be 500 * 0.1 / 2.8 = 18.
  paint.rect(450, 250, 519, 330, yellow);
  // Post-wide and on the carpet, but only 0.2 m tall (rows 296..324 of the 152 a post has).
  paint.rect(312, 296, 327, 324, yellow);
  PerceptionCycle cycle = goalCycle();
  EXPECT_TRUE(perceive(cycle, paint).posts.empty());
}

TEST(GoalPerceptor, UnknownGoalColourIsAnErrorWhenTheFieldIsLoaded)
{
  try
  {
    PerceptionCycle cycle(Providers{{"FieldBoundary", "FieldBoundaryProvider"}, {"GoalPercept", "GoalPerceptor"}},
                          {{"fieldDimensions", {{"goalColour", "blue"}}}});
    FAIL() << "expected a ConfigError";
  }
  catch(const ConfigError& e)
  {
    EXPECT_THAT(e.what(), testing::HasSubstr("override of fieldDimensions.json: key 'goalColour': expected one of "
                                             "\"yellow\", \"white\", got \"blue\""));
  }
}
} // namespace tessera
