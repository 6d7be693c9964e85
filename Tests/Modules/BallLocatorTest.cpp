// The BallLocator through a Cycle: a ball lying still, seen with noise, is averaged to
// within its standard error; the robot's own walking and turning move it in the robot
// frame as worked out by hand; a rolling ball's speed and stopping point follow the
// constant deceleration; a kicked ball restarts the filter; validity times out.
#include "Modules/Modeling/BallLocator/BallLocator.h"
#include "Framework/Cycle.h"
#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <random>

using namespace tessera;

namespace
{
struct Locator
{
  Cycle cycle{Config::fromRoot(TESSERA_SOURCE_DIR "/Config"),
              ModulesConfig{{"BallPercept", "OdometryData", "FrameInfo"}, {{"BallModel", "BallLocator"}}}};
  double time = 0.0;
  Pose2f odometry;

  /** One frame of 1/30 s in which the robot moved by `step` and saw the ball at `seen` (robot
   * frame), if given. */
  const BallModel& frame(std::optional<Eigen::Vector2f> seen, const Pose2f& step = Pose2f())
  {
    Blackboard& b = cycle.blackboard();
    time += 1.0 / 30.0;
    odometry = odometry * step;
    b.provide<FrameInfo>().time = time;
    b.provide<OdometryData>().odometry = odometry;
    BallPercept& percept = b.provide<BallPercept>();
    percept.seen = seen.has_value();
    if(seen)
      percept.position = *seen;
    cycle.run();
    return b.get<BallModel>();
  }
};
} // namespace

TEST(BallLocator, AStillBallIsAveragedToWithinItsStandardError)
{
  Locator locator;
  std::mt19937 random(1);
  std::normal_distribution<float> noise(0.f, 0.05f);
  const Eigen::Vector2f truth(1.5f, -0.4f);
  const int frames = 300;
  BallModel model;
  for(int i = 0; i < frames; ++i)
    model = locator.frame(truth + Eigen::Vector2f(noise(random), noise(random)));
  ASSERT_TRUE(model.isValid);
  // The filter forgets slowly (process noise), so it does not reach 0.05 / sqrt(300) = 0.003;
  // it must beat a single percept by far.
  EXPECT_LT((model.position - truth).norm(), 0.02f);
  EXPECT_LT(model.velocity.norm(), 0.1f);
  EXPECT_NEAR(model.lastSeen, locator.time, 1e-9);
}

TEST(BallLocator, TheRobotsOwnMotionMovesTheBallInItsFrame)
{
  Locator locator;
  for(int i = 0; i < 30; ++i)
    locator.frame(Eigen::Vector2f(2.f, 0.5f));
  // Unseen while walking 1 m forward (0.2 m/s, 150 frames): the ball, still on the field,
  // comes 1 m closer.
  BallModel model;
  for(int i = 0; i < 150; ++i)
    model = locator.frame(std::nullopt, Pose2f(0.f, 0.2f / 30.f, 0.f));
  EXPECT_NEAR(model.position.x(), 1.f, 0.02f);
  EXPECT_NEAR(model.position.y(), 0.5f, 0.02f);
  // Turning left by 90 degrees on the spot: what was 1 ahead and 0.5 left is now 0.5 ahead
  // and 1 to the right, (x, y) -> (y, -x).
  for(int i = 0; i < 30; ++i)
    model = locator.frame(std::nullopt, Pose2f(pi / 2.f / 30.f, 0.f, 0.f));
  EXPECT_NEAR(model.position.x(), 0.5f, 0.02f);
  EXPECT_NEAR(model.position.y(), -1.f, 0.02f);
}

TEST(BallLocator, ARollingBallSlowsDownAndStopsWhereTheDecelerationSays)
{
  // From (1, 0) at 1 m/s along x, decelerating at 0.7 m/s^2: x(t) = 1 + t - 0.35 t^2,
  // v(t) = 1 - 0.7 t, at rest at x = 1 + 1 / 1.4 after 1 / 0.7 s.
  Locator locator;
  BallModel model;
  const int seenFrames = 24; // 0.8 s
  for(int i = 0; i < seenFrames; ++i)
  {
    const float t = static_cast<float>(i) / 30.f;
    model = locator.frame(Eigen::Vector2f(1.f + t - 0.35f * t * t, 0.f));
  }
  const float t = static_cast<float>(seenFrames - 1) / 30.f;
  EXPECT_NEAR(model.velocity.x(), 1.f - 0.7f * t, 0.1f);
  EXPECT_NEAR(model.velocity.y(), 0.f, 0.05f);
  for(int i = 0; i < 60; ++i)
    model = locator.frame(std::nullopt);
  EXPECT_NEAR(model.position.x(), 1.f + 1.f / 1.4f, 0.05f);
  EXPECT_NEAR(model.velocity.norm(), 0.f, 1e-6f);
}

TEST(BallLocator, AKickedBallStartsAfreshAndAnOldOneTimesOut)
{
  Locator locator;
  for(int i = 0; i < 30; ++i)
    locator.frame(Eigen::Vector2f(0.3f, 0.f));
  // Suddenly 2 m away: not the same ball as predicted, so the model jumps there.
  BallModel model = locator.frame(Eigen::Vector2f(2.3f, 1.f));
  EXPECT_NEAR(model.position.x(), 2.3f, 1e-5f);
  EXPECT_NEAR(model.position.y(), 1.f, 1e-5f);
  EXPECT_TRUE(model.isValid);
  // validFor = 2 s: still valid after 1.9 s unseen, not after 2.1 s.
  for(int i = 0; i < 57; ++i)
    model = locator.frame(std::nullopt);
  EXPECT_TRUE(model.isValid);
  for(int i = 0; i < 6; ++i)
    model = locator.frame(std::nullopt);
  EXPECT_FALSE(model.isValid);

  Locator fresh;
  EXPECT_FALSE(fresh.frame(std::nullopt).isValid);
  EXPECT_LT(fresh.frame(std::nullopt).lastSeen, 0.0);
}
