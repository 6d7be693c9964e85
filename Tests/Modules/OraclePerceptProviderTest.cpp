// The OraclePerceptProvider through a Cycle, with a pinhole camera whose numbers work out
// by hand (640 x 480, both focal lengths 320 px, 0.5 m over the ground): posts' bearing,
// distance and pixel without noise; "in view" as in the image (sideways, too close, the
// crossbar above the image); the noise and miss rates it is configured with; line points,
// segments and the centre circle; the ball; nothing while fallen; determinism.
#include "Modules/Perception/OraclePerceptProvider/OraclePerceptProvider.h"
#include "Framework/Cycle.h"
#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tessera;

namespace
{
constexpr float height = 0.5f;

CameraInfo simpleCamera()
{
  CameraInfo info;
  info.openingAngleWidth = 2.f * std::atan(1.f);
  info.openingAngleHeight = 2.f * std::atan(0.75f);
  return info;
}

/** Level, or pitched down by `pitch` (rad). */
CameraMatrix camera(float pitch = 0.f)
{
  CameraMatrix m;
  m.pose = Eigen::Translation3f(0.f, 0.f, height) * Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY());
  m.isValid = true;
  return m;
}

const nlohmann::json noiseless = {{"postBearingDeviation", 0},  {"postDistanceDeviation", 0}, {"postMissRate", 0},
                                  {"lineDeviation", 0},         {"lineDeviationPerMetre", 0}, {"lineMissRate", 0},
                                  {"circleMissRate", 0},        {"circleDeviation", 0},       {"ballDeviation", 0},
                                  {"ballDeviationPerMetre", 0}, {"ballMissRate", 0},          {"maxLinePoints", 1000}};

struct Oracle
{
  explicit Oracle(const nlohmann::json& parameters = noiseless)
      : cycle(
            [&]
            {
              Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
              config.setOverride("oraclePerceptProvider", parameters);
              return config;
            }(),
            ModulesConfig{{"GroundTruthRobotPose", "GroundTruthBall", "FieldDimensions", "CameraMatrix", "CameraInfo",
                           "FrameInfo"},
                          {{"GoalPercept", "OraclePerceptProvider"},
                           {"LinePercept", "OraclePerceptProvider"},
                           {"BallPercept", "OraclePerceptProvider"}}})
  {
    Blackboard& b = cycle.blackboard();
    b.provide<FieldDimensions>() = FieldDimensions{};
    b.provide<CameraInfo>() = simpleCamera();
    b.provide<CameraMatrix>() = camera();
  }

  void see(const Pose2f& pose, const Eigen::Vector2f& ballOnField = {10.f, 10.f})
  {
    Blackboard& b = cycle.blackboard();
    b.provide<FrameInfo>().time += 1.0 / 30.0;
    b.provide<GroundTruthRobotPose>().pose = pose;
    b.provide<GroundTruthBall>().position = ballOnField;
    b.provide<GroundTruthBall>().relative = pose.inverse() * ballOnField;
    cycle.run();
  }

  const GoalPercept& goals() const { return cycle.blackboard().get<GoalPercept>(); }
  const LinePercept& lines() const { return cycle.blackboard().get<LinePercept>(); }
  const BallPercept& ball() const { return cycle.blackboard().get<BallPercept>(); }

  Cycle cycle;
};

const GoalPost* postAt(const GoalPercept& percept, float bearing)
{
  for(const GoalPost& post : percept.posts)
    if(std::abs(post.bearing - bearing) < 0.01f)
      return &post;
  return nullptr;
}
} // namespace

TEST(OraclePerceptProvider, PostsWithoutNoiseAreWhereTheyStand)
{
  // From the centre facing +x: the opponent posts at (3, +-0.75) are sqrt(9.5625) m away
  // at +-atan(0.25); their feet at u = 320 -+ 320 * 0.75 / 3, v = 240 + 320 * 0.5 / 3.
  // The own goal is behind the camera.
  Oracle oracle;
  oracle.see(Pose2f());
  const GoalPercept& percept = oracle.goals();
  ASSERT_EQ(percept.posts.size(), 2u);
  for(const float sign : {1.f, -1.f})
  {
    const GoalPost* post = postAt(percept, sign * std::atan(0.25f));
    ASSERT_NE(post, nullptr);
    EXPECT_NEAR(post->distance, std::sqrt(9.5625f), 1e-5f);
    EXPECT_NEAR(post->position.x(), 3.f, 1e-5f);
    EXPECT_NEAR(post->position.y(), sign * 0.75f, 1e-5f);
    EXPECT_NEAR(post->positionInImage.x(), 320.f - sign * 80.f, 1e-3f);
    EXPECT_NEAR(post->positionInImage.y(), 240.f + 160.f / 3.f, 1e-3f);
    // The crossbar next to each post is in the image: its side is known.
    EXPECT_EQ(post->side, sign > 0.f ? PostSide::left : PostSide::right);
  }
  // Turned around, the own goal's posts: its left post (seen from the field) at (-3, -0.75).
  oracle.see(Pose2f(pi, 0.f, 0.f));
  ASSERT_EQ(oracle.goals().posts.size(), 2u);
  const GoalPost* left = postAt(oracle.goals(), std::atan(0.25f));
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->side, PostSide::left);
}

TEST(OraclePerceptProvider, InViewMeansInTheImage)
{
  Oracle oracle;
  // Turned left by 0.9 rad at (1, 0): the left post at atan(0.75 / 2) - 0.9 = -0.54 rad is
  // inside the 45 degrees either side, the right one at -1.26 rad is not.
  oracle.see(Pose2f(0.9f, 1.f, 0.f));
  ASSERT_EQ(oracle.goals().posts.size(), 1u);
  EXPECT_NEAR(oracle.goals().posts[0].bearing, std::atan(0.375f) - 0.9f, 1e-5f);
  // At (2.5, -0.6) facing the goal: the right post 0.5 m ahead lies below the image
  // (v = 240 + 320 * 0.5 / 0.5 = 560), the left one at atan(1.35 / 0.5) beside it.
  oracle.see(Pose2f(0.f, 2.5f, -0.6f));
  EXPECT_TRUE(oracle.goals().posts.empty());
}

TEST(OraclePerceptProvider, APostsSideIsKnownOnlyWhenTheCrossbarBesideItIsInTheImage)
{
  // At (2, 0.4) facing +x: the left post (3, 0.75) 1 m ahead, the crossbar's quarter point
  // (3, 0.4, 0.85) straight ahead. The right post is out of the image (u = 320 + 368).
  Oracle level;
  level.see(Pose2f(0.f, 2.f, 0.4f));
  ASSERT_EQ(level.goals().posts.size(), 1u);
  // Level camera: the crossbar point at v = 240 - 320 * 0.35 = 128, inside.
  EXPECT_EQ(level.goals().posts[0].side, PostSide::left);

  // Pitched down 0.5 rad: the foot at depth cos 0.5 + 0.5 sin 0.5 = 1.117 and height
  // sin 0.5 - 0.5 cos 0.5 = 0.041 (v = 228) is in the image; the crossbar point at depth
  // cos 0.5 - 0.35 sin 0.5 = 0.710 and height sin 0.5 + 0.35 cos 0.5 = 0.787
  // (v = 240 - 320 * 1.108 < 0) is above it.
  Oracle pitched;
  pitched.cycle.blackboard().provide<CameraMatrix>() = camera(0.5f);
  pitched.see(Pose2f(0.f, 2.f, 0.4f));
  ASSERT_EQ(pitched.goals().posts.size(), 1u);
  const float depth = std::cos(0.5f) + 0.5f * std::sin(0.5f), up = std::sin(0.5f) - 0.5f * std::cos(0.5f);
  EXPECT_NEAR(pitched.goals().posts[0].positionInImage.y(), 240.f - 320.f * up / depth, 1e-2f);
  EXPECT_EQ(pitched.goals().posts[0].side, PostSide::unknown);

  nlohmann::json noSides = noiseless;
  noSides["sideFromCrossbar"] = false;
  Oracle blind(noSides);
  blind.see(Pose2f(0.f, 2.f, 0.4f));
  ASSERT_EQ(blind.goals().posts.size(), 1u);
  EXPECT_EQ(blind.goals().posts[0].side, PostSide::unknown);
}

TEST(OraclePerceptProvider, NoiseAndMissesAreWhatIsConfigured)
{
  nlohmann::json parameters = noiseless;
  parameters["postDistanceDeviation"] = 0.1;
  parameters["postBearingDeviation"] = 0.05;
  parameters["postMissRate"] = 0.3;
  Oracle oracle(parameters);
  const int frames = 3000;
  int seen = 0;
  double sumRatio = 0.0, sumRatio2 = 0.0, sumBearing = 0.0, sumBearing2 = 0.0;
  const float trueDistance = std::sqrt(9.5625f), trueBearing = std::atan(0.25f);
  for(int i = 0; i < frames; ++i)
  {
    oracle.see(Pose2f());
    for(const GoalPost& post : oracle.goals().posts)
    {
      ++seen;
      const double ratio = post.distance / trueDistance;
      const double bearingError = std::abs(post.bearing) - trueBearing; // either post
      sumRatio += ratio;
      sumRatio2 += ratio * ratio;
      sumBearing += bearingError;
      sumBearing2 += bearingError * bearingError;
      EXPECT_NEAR(std::atan2(post.position.y(), post.position.x()), post.bearing, 1e-5f);
    }
  }
  // Reported fraction 0.7, its standard error sqrt(0.21 / 6000) = 0.006.
  EXPECT_NEAR(static_cast<double>(seen) / (2.0 * frames), 0.7, 0.025);
  const double n = seen, meanRatio = sumRatio / n, meanBearing = sumBearing / n;
  EXPECT_NEAR(meanRatio, 1.0, 0.01);
  EXPECT_NEAR(std::sqrt(sumRatio2 / n - meanRatio * meanRatio), 0.1, 0.01);
  EXPECT_NEAR(meanBearing, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sumBearing2 / n - meanBearing * meanBearing), 0.05, 0.005);
}

TEST(OraclePerceptProvider, LinePointsLieOnTheMarkingsInTheImage)
{
  Oracle oracle;
  // At (-1.5, 0) facing +x: the centre circle 0.9 .. 2.1 m ahead, its centre 1.5 m ahead.
  oracle.see(Pose2f(0.f, -1.5f, 0.f));
  const LinePercept& lines = oracle.lines();
  const FieldModel field{FieldDimensions{}};
  ASSERT_GT(lines.points.size(), 20u);
  for(const Eigen::Vector2f& point : lines.points)
  {
    // Level pinhole: a ground point x ahead, y left is at u = 320 - 320 y / x, v = 240 + 160 / x.
    const float u = 320.f - 320.f * point.y() / point.x(), v = 240.f + 160.f / point.x();
    EXPECT_GE(u, 0.f);
    EXPECT_LT(u, 640.f);
    EXPECT_LT(v, 480.f);
    EXPECT_LE(point.norm(), 3.f + 1e-4f); // maxLineDistance
    EXPECT_LT(field.distanceToMarkings(point + Eigen::Vector2f(-1.5f, 0.f)), 1e-4f);
  }
  ASSERT_FALSE(lines.segments.empty());
  for(const LineSegment& segment : lines.segments)
    for(const float t : {0.f, 0.5f, 1.f})
      EXPECT_LT(field.distanceToMarkings(segment.from + t * (segment.to - segment.from) + Eigen::Vector2f(-1.5f, 0.f)),
                1e-4f);
  ASSERT_TRUE(lines.centreCircleSeen);
  EXPECT_NEAR(lines.centreCircle.x(), 1.5f, 1e-5f);
  EXPECT_NEAR(lines.centreCircle.y(), 0.f, 1e-5f);

  // At most maxLinePoints, a subset of the same points.
  nlohmann::json few = noiseless;
  few["maxLinePoints"] = 10;
  Oracle limited(few);
  limited.see(Pose2f(0.f, -1.5f, 0.f));
  EXPECT_EQ(limited.lines().points.size(), 10u);
  for(const Eigen::Vector2f& point : limited.lines().points)
    EXPECT_LT(field.distanceToMarkings(point + Eigen::Vector2f(-1.5f, 0.f)), 1e-4f);
}

TEST(OraclePerceptProvider, TheBallWhereItLiesWhenInView)
{
  Oracle oracle;
  // Robot at the origin facing +x, ball at (2, 0.5): its centre (0.0325 up) at u = 320 - 80,
  // v = 240 + 320 * (0.5 - 0.0325) / 2, radius 320 * 0.0325 / |(2, 0.5, -0.4675)|.
  oracle.see(Pose2f(), {2.f, 0.5f});
  const BallPercept& ball = oracle.ball();
  ASSERT_TRUE(ball.seen);
  EXPECT_NEAR(ball.position.x(), 2.f, 1e-5f);
  EXPECT_NEAR(ball.position.y(), 0.5f, 1e-5f);
  EXPECT_NEAR(ball.positionInImage.x(), 240.f, 1e-3f);
  EXPECT_NEAR(ball.positionInImage.y(), 240.f + 160.f * 0.935f / 2.f, 1e-3f);
  EXPECT_NEAR(ball.radiusInImage, 320.f * 0.0325f / std::sqrt(4.f + 0.25f + 0.4675f * 0.4675f), 1e-3f);
  oracle.see(Pose2f(), {-2.f, 0.5f}); // behind
  EXPECT_FALSE(oracle.ball().seen);
  oracle.see(Pose2f(), {2.7f, 0.f});
  EXPECT_TRUE(oracle.ball().seen);
  nlohmann::json near = noiseless;
  near["maxBallDistance"] = 2.5;
  Oracle shortSighted(near);
  shortSighted.see(Pose2f(), {2.7f, 0.f});
  EXPECT_FALSE(shortSighted.ball().seen);
}

TEST(OraclePerceptProvider, AFallenRobotSeesNothing)
{
  Oracle oracle;
  oracle.cycle.blackboard().provide<GroundTruthRobotPose>().upright = false;
  oracle.see(Pose2f(), {2.f, 0.f});
  EXPECT_TRUE(oracle.goals().posts.empty());
  EXPECT_TRUE(oracle.lines().points.empty());
  EXPECT_FALSE(oracle.ball().seen);
  oracle.cycle.blackboard().provide<GroundTruthRobotPose>().upright = true;
  oracle.cycle.blackboard().provide<CameraMatrix>().isValid = false;
  oracle.see(Pose2f(), {2.f, 0.f});
  EXPECT_TRUE(oracle.goals().posts.empty());
}

TEST(OraclePerceptProvider, SameSeedSamePerceptsOtherSeedOtherPercepts)
{
  auto trace = [](int seed)
  {
    nlohmann::json parameters = nlohmann::json::object();
    parameters["seed"] = seed;
    parameters["falsePostRate"] = 0.3;
    Oracle oracle(parameters);
    std::vector<float> values;
    for(int i = 0; i < 20; ++i)
    {
      oracle.see(Pose2f(0.1f * static_cast<float>(i), -1.f, 0.f), {0.5f, 0.f});
      for(const GoalPost& post : oracle.goals().posts)
        values.push_back(post.distance);
      for(const Eigen::Vector2f& point : oracle.lines().points)
        values.push_back(point.x());
      values.push_back(oracle.ball().position.x());
    }
    return values;
  };
  EXPECT_EQ(trace(3), trace(3));
  EXPECT_NE(trace(3), trace(4));
}
