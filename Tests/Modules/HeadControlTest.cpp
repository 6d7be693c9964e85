// HeadControl through a Cycle at 30 Hz: without a ball the head sweeps a triangle wave
// (numbers by hand: 0 rad going left at 1.5 rad/s, +-1.5 rad at the ends, pitch 0.2 rad,
// every other pass 0.5 rad);
// with a ball the sweep pauses on it for 1 s each time it passes it after 2 s of sweeping,
// and the look puts the upper camera's optical axis through the ball, checked with the
// camera chain the CameraMatrixProvider uses (an independent computation of the same
// geometry); a near ball clips the pitch to the NAO's limit; a lost ball ends the pause, the
// head looks at its estimate for a while, then sweeps.
#include "Modules/BehaviorControl/HeadControl/HeadControl.h"
#include "Framework/Cycle.h"
#include "Tools/Geometry/CameraChain.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
class HeadControlTest : public ::testing::Test
{
protected:
  HeadControlTest()
      : cycle(config(), ModulesConfig{{"BallModel", "FrameInfo", "TorsoMatrix", "RobotDimensions", "FieldDimensions"},
                                      {{"HeadMotionRequest", "HeadControl"}}})
  {
    cycle.blackboard().provide<TorsoMatrix>().pose = Eigen::Translation3f(0.f, 0.f, hipHeight);
  }

  const HeadMotionRequest& run(int frame, const std::optional<Eigen::Vector2f>& ball)
  {
    cycle.blackboard().provide<FrameInfo>() = FrameInfo{frame / 30.0, frame};
    BallModel& model = cycle.blackboard().provide<BallModel>();
    model.isValid = ball.has_value();
    if(ball)
    {
      model.position = *ball;
      model.lastSeen = frame / 30.0;
    }
    cycle.run();
    return cycle.blackboard().get<HeadMotionRequest>();
  }

  /** Angle between the upper camera's optical axis at these head angles and the ray to `target`. */
  float aimError(const HeadMotionRequest& head, const Eigen::Vector3f& target) const
  {
    const Eigen::Isometry3f camera =
        cameraPoseInRobot(Eigen::Isometry3f(Eigen::Translation3f(0.f, 0.f, hipHeight)), head.yaw, head.pitch,
                          RobotDimensions{}, CameraCalibration{}, CameraId::upper);
    const Eigen::Vector3f axis = camera.linear().col(0);
    const Eigen::Vector3f ray = (target - camera.translation()).normalized();
    return std::atan2(axis.cross(ray).norm(), axis.dot(ray)); // precise also for tiny angles, unlike acos
  }

  /** The shipped parameters, but 1.51 s of looking at a lost ball's estimate: off the frame times. */
  static Config config()
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    nlohmann::json parameters = readJsonFile(TESSERA_SOURCE_DIR "/Config/Scenarios/Default/headControl.json");
    parameters["lostBallLookTime"] = 1.51;
    config.setOverride("headControl", parameters);
    return config;
  }

  static constexpr float hipHeight = 0.235f; // the simulated NAO's, standing
  Cycle cycle;
};
} // namespace

TEST_F(HeadControlTest, WithoutABallTheHeadSweepsATriangleWave)
{
  float minYaw = 10.f, maxYaw = -10.f;
  for(int f = 0; f <= 30 * 8; ++f)
  {
    const HeadMotionRequest& head = run(f, std::nullopt);
    const float t = f / 30.f;
    // 0 at t = 0, +1.5 at 1 s, 0 at 2 s, -1.5 at 3 s, 0 at 4 s, period 4 s.
    const float phase = std::fmod(t, 4.f);
    const float expected = phase < 1.f   ? 1.5f * phase
                           : phase < 3.f ? 1.5f - 1.5f * (phase - 1.f)
                                         : -1.5f + 1.5f * (phase - 3.f);
    ASSERT_NEAR(head.yaw, expected, 1e-4f) << "t = " << t;
    // Passes from one end to the other: [0, 1) s, [1, 3) s, [3, 5) s, ...; every other one,
    // from the first turn on, low, to find a ball near the feet.
    const bool low = static_cast<int>(std::floor((t + 1.f) / 2.f)) % 2 == 1;
    if(std::abs(std::fmod(t + 1.f, 2.f)) > 1e-3f && std::abs(std::fmod(t + 1.f, 2.f) - 2.f) > 1e-3f) // not at a turn
    {
      EXPECT_FLOAT_EQ(head.pitch, low ? 0.5f : 0.2f) << "t = " << t;
    }
    minYaw = std::min(minYaw, head.yaw);
    maxYaw = std::max(maxYaw, head.yaw);
  }
  EXPECT_NEAR(maxYaw, 1.5f, 1e-4f);
  EXPECT_NEAR(minYaw, -1.5f, 1e-4f);
}

TEST_F(HeadControlTest, TheSweepPausesOnAKnownBallAndTheCameraLooksAtIt)
{
  // Ball 2 m ahead, 0.5 m left: at a yaw of atan2(0.5, 2) = 0.245 rad from the neck. The
  // sweep passes it at 0.16 s and 1.84 s (less than 2 s swept: no pause), then, rising
  // from -1.5, at 3 + (0.245 + 1.5) / 1.5 = 4.163 s: the first pause starts in the frame
  // after that moment.
  const Eigen::Vector2f ball(2.f, 0.5f);
  const Eigen::Vector3f ballCentre(ball.x(), ball.y(), FieldDimensions{}.ballRadius);
  std::vector<std::pair<int, int>> looks; // first and last frame of each pause
  for(int f = 0; f <= 30 * 20; ++f)
  {
    const HeadMotionRequest& head = run(f, ball);
    const bool looking = std::abs(head.yaw - std::atan2(0.5f, 2.f)) < 1e-4f && head.pitch != 0.2f;
    if(looking)
    {
      EXPECT_LT(aimError(head, ballCentre), 1e-3f) << "yaw " << head.yaw << " pitch " << head.pitch;
      if(looks.empty() || looks.back().second != f - 1)
        looks.emplace_back(f, f);
      else
        looks.back().second = f;
    }
  }
  ASSERT_GE(looks.size(), 3u);
  EXPECT_GE(looks.front().first / 30.f, 4.163f);
  EXPECT_LT(looks.front().first / 30.f, 4.163f + 1.f / 30.f);
  for(std::size_t i = 0; i < looks.size(); ++i)
  {
    EXPECT_NEAR((looks[i].second - looks[i].first + 1) / 30.f, 1.f, 1.5f / 30.f) << "pause " << i;
    if(i > 0)
    {
      EXPECT_GE((looks[i].first - looks[i - 1].second) / 30.f, 2.f) << "sweep before pause " << i;
    }
  }
}

TEST_F(HeadControlTest, LookAtMatchesTheCameraChainForNearAndFarTargets)
{
  for(const Eigen::Vector3f& target : {Eigen::Vector3f(3.f, -1.f, 0.03f), Eigen::Vector3f(0.8f, 0.2f, 0.f),
                                       Eigen::Vector3f(1.f, 1.f, 0.8f), Eigen::Vector3f(6.f, 0.f, 0.1f)})
  {
    const Eigen::Vector2f angles =
        HeadControl::lookAt(target, Eigen::Isometry3f(Eigen::Translation3f(0.f, 0.f, hipHeight)), RobotDimensions{});
    HeadMotionRequest head;
    head.yaw = angles.x();
    head.pitch = angles.y();
    EXPECT_LT(aimError(head, target), 1e-4f) << target.transpose();
  }
}

TEST_F(HeadControlTest, ANearBallClipsThePitchAndALostBallIsLookedForAtItsEstimateFirst)
{
  // At 0.3 m the camera would have to look ~1 rad down; the head stops at 0.5149. The ball's
  // yaw is atan2(-0.03, 0.3) = -0.0997 rad; with 2 s swept, the sweep going right crosses it
  // at 2 + 0.0997 / 1.5 = 2.066 s: the pause starts at frame 62 (2.067 s).
  const Eigen::Vector2f ball(0.3f, -0.03f);
  for(int f = 0; f < 62; ++f)
    EXPECT_FLOAT_EQ(run(f, ball).pitch, 0.2f) << f;
  const HeadMotionRequest& head = run(62, ball);
  EXPECT_FLOAT_EQ(head.pitch, 0.5149f);
  EXPECT_NEAR(head.yaw, std::atan2(-0.03f, 0.3f), 1e-5f);
  // Lost during the pause: the head stays on the estimate for 1.51 s (frames 63 .. 108), then
  // the sweep goes on from where it paused (2.067 s swept, -0.1 rad), 1/30 s further:
  // 1.5 - 1.5 (2.1 - 1) = -0.15 rad, in the second pass, a low one now.
  for(int f = 63; f <= 108; ++f)
  {
    const HeadMotionRequest& lookingThere = run(f, std::nullopt);
    EXPECT_FLOAT_EQ(lookingThere.pitch, 0.5149f) << f;
    EXPECT_NEAR(lookingThere.yaw, std::atan2(-0.03f, 0.3f), 1e-5f) << f;
  }
  const HeadMotionRequest& lost = run(109, std::nullopt);
  EXPECT_FLOAT_EQ(lost.pitch, 0.5f);
  EXPECT_NEAR(lost.yaw, -0.15f, 1e-4f);
}
