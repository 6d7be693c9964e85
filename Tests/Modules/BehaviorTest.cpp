// Behavior through a Cycle with hand-made RobotPose, BallModel and GameState: the speeds
// it asks for in simple situations against numbers worked out by hand (ball ahead: full
// speed forward; ball behind: full turn; SET, INITIAL, FINISHED and penalized: zero), the
// kick only when the ball lies at the feet and the kick points between the posts (or, where
// the goal opens too narrowly, at the point in front of it), and, in
// closed loop with an ideal walk integrated here (no simulator), the striker getting
// behind a ball it stands in front of without touching it, the keeper staying at its goal
// and READY ending at the kick-off position. No own goals: a ball just before the own goal
// with the robot on its field side is gone round from the goal's side without being pushed
// towards the goal line (a plain push model), a defender walking into a ball towards its own
// goal slows down, the keeper steps into the path of a ball rolling at its goal, and a
// clearing kick whose line could enter the own goal is not made.
#include "Modules/BehaviorControl/Behavior/Behavior.h"
#include "Framework/Cycle.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
class BehaviorTest : public ::testing::Test
{
protected:
  BehaviorTest()
      : cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config"),
              ModulesConfig{{"RobotPose", "BallModel", "GameState", "FieldDimensions", "FrameInfo"},
                            {{"MotionRequest", "Behavior"}, {"BehaviorStatus", "Behavior"}}})
  {
    GameState& game = cycle.blackboard().provide<GameState>();
    game.phase = GamePhase::playing;
    game.number = 2; // the striker
  }

  /** One frame with the robot at `pose` (field) and the ball at `ball` (field), or unknown. */
  const MotionRequest& run(const Pose2f& pose, const std::optional<Eigen::Vector2f>& ball)
  {
    RobotPose& robotPose = cycle.blackboard().provide<RobotPose>();
    robotPose.pose = pose;
    robotPose.isValid = true;
    BallModel& ballModel = cycle.blackboard().provide<BallModel>();
    ballModel.isValid = ball.has_value();
    if(ball)
    {
      ballModel.position = pose.inverse() * *ball;
      ballModel.lastSeen = 0.0;
    }
    cycle.run();
    return cycle.blackboard().get<MotionRequest>();
  }

  /** An ideal walk: the requested speed, clipped to the NAO's limits, for `dt` s (a kick stands). */
  static Pose2f walk(const Pose2f& pose, const MotionRequest& request, float dt)
  {
    if(request.kick)
      return pose;
    const Pose2f& v = request.walkSpeed;
    const float vx = std::clamp(v.translation.x(), -0.1f, 0.25f), vy = std::clamp(v.translation.y(), -0.15f, 0.15f);
    const float omega = std::clamp(v.rotation, -1.f, 1.f);
    return pose * Pose2f(omega * dt, vx * dt, vy * dt);
  }

  /**
   * The ball as the robot's body would push it (World: a footprint of 0.11 m radius, the ball's
   * 0.0325 m): out of the footprint along the line from the hip. A plain model of walking into
   * the ball, independent of the behaviour.
   */
  static Eigen::Vector2f pushed(const Pose2f& robot, const Eigen::Vector2f& ball)
  {
    const float contact = 0.11f + 0.0325f;
    const Eigen::Vector2f d = ball - robot.translation;
    const float n = d.norm();
    return n < contact && n > 1e-6f ? Eigen::Vector2f(robot.translation + contact / n * d) : ball;
  }

  /** How a closed loop of behaviour, ideal walk and push model went, until the first kick or 40 s. */
  struct Approach
  {
    Pose2f pose;          // at the end
    Eigen::Vector2f ball; // at the end
    bool kicked = false;
    float closest = 10.f;       // m, hip to ball, the least
    float leastBallX = 10.f;    // m, the ball's x, the least (the nearest it came to the own goal line)
    bool inPenaltyArea = false; // the hip ever in the own penalty area
  };
  Approach approach(const Pose2f& pose, const Eigen::Vector2f& ball)
  {
    Approach a{pose, ball};
    for(int f = 0; f < 30 * 40; ++f)
    {
      const MotionRequest& request = run(a.pose, a.ball);
      if((a.kicked = request.kick))
        break;
      a.pose = walk(a.pose, request, frame);
      a.ball = pushed(a.pose, a.ball);
      a.closest = std::min(a.closest, (a.pose.translation - a.ball).norm());
      a.leastBallX = std::min(a.leastBallX, a.ball.x());
      a.inPenaltyArea = a.inPenaltyArea || (a.pose.translation.x() < -2.4f && std::abs(a.pose.translation.y()) < 1.1f);
    }
    return a;
  }

  GameState& game() { return cycle.blackboard().provide<GameState>(); }
  const BehaviorStatus& status() const { return cycle.blackboard().get<BehaviorStatus>(); }

  Cycle cycle;
  static constexpr float frame = 1.f / 30.f;
};

void expectStanding(const MotionRequest& request)
{
  EXPECT_EQ(request.walkSpeed.rotation, 0.f);
  EXPECT_EQ(request.walkSpeed.translation, Eigen::Vector2f::Zero());
  EXPECT_FALSE(request.kick);
}
} // namespace

TEST_F(BehaviorTest, StrikerWalksStraightAtABallAheadOnTheLineToTheGoal)
{
  // Robot at (-1, 0) facing the opponent goal, ball at (1, 0): already behind the ball; the
  // kick pose (1 - 0.19, 0) is 1.81 m straight ahead, beyond farDistance: full speed, no turn.
  const MotionRequest& request = run(Pose2f(0.f, -1.f, 0.f), Eigen::Vector2f(1.f, 0.f));
  EXPECT_FLOAT_EQ(request.walkSpeed.translation.x(), 0.25f);
  EXPECT_FLOAT_EQ(request.walkSpeed.translation.y(), 0.f);
  EXPECT_NEAR(request.walkSpeed.rotation, 0.f, 1e-6f);
  EXPECT_FALSE(request.kick);
  EXPECT_EQ(status().role, Role::striker);
  EXPECT_EQ(status().activity, Activity::approachingBall);
  EXPECT_NEAR(status().target.translation.x(), 0.81f, 1e-5f);
}

TEST_F(BehaviorTest, StrikerTurnsOnTheSpotForABallBehindIt)
{
  // Ball 1 m behind: the robot stands in front of it (the goal at +x is behind the ball
  // from the robot's side), so it walks to the circle point 0.8 rad round from its own
  // side: (-1, 0) + 0.4 (cos 0.8, sin 0.8) = (-0.721, 0.287), at a bearing of 2.76 rad,
  // which is more than 60 deg off: turn at the limit (1.5 * 2.76 > 1), no step forward.
  const MotionRequest& request = run(Pose2f(0.f, 0.f, 0.f), Eigen::Vector2f(-1.f, 0.f));
  EXPECT_FLOAT_EQ(request.walkSpeed.rotation, 1.f);
  EXPECT_FLOAT_EQ(request.walkSpeed.translation.x(), 0.f);
  EXPECT_EQ(status().activity, Activity::goingAroundBall);
  EXPECT_NEAR(status().target.translation.x(), -1.f + 0.4f * std::cos(0.8f), 1e-5f);
  EXPECT_NEAR(status().target.translation.y(), 0.4f * std::sin(0.8f), 1e-5f);
}

TEST_F(BehaviorTest, StrikerTurnsToSearchAnUnknownBall)
{
  const MotionRequest& request = run(Pose2f(0.3f, -1.f, 0.5f), std::nullopt);
  EXPECT_FLOAT_EQ(request.walkSpeed.rotation, 0.6f);
  EXPECT_EQ(request.walkSpeed.translation, Eigen::Vector2f::Zero());
  EXPECT_EQ(status().activity, Activity::searchingBall);
  // Last known on the right: it turns right.
  run(Pose2f(0.3f, -1.f, 0.5f), Pose2f(0.3f, -1.f, 0.5f) * Eigen::Vector2f(1.f, -0.5f));
  EXPECT_FLOAT_EQ(run(Pose2f(0.3f, -1.f, 0.5f), std::nullopt).walkSpeed.rotation, -0.6f);
}

TEST_F(BehaviorTest, StepsBackFromABallLostAtItsFeetForAWhileThenTurns)
{
  // Known 0.3 m ahead, a little to the right, at 10 s; unknown from 11 s on: below the
  // upper camera's view. Step back at the walk's backward limit until 4 s after it was lost,
  // then turn right, the side it was on, even when the stale estimate swings to the left.
  BallModel& ball = cycle.blackboard().provide<BallModel>();
  FrameInfo& frame = cycle.blackboard().provide<FrameInfo>();
  cycle.blackboard().provide<RobotPose>().isValid = true;
  const MotionRequest& request = cycle.blackboard().get<MotionRequest>();
  ball = BallModel{{0.3f, -0.05f}, {0.f, 0.f}, 10.0, true};
  frame.time = 10.0;
  cycle.run();
  ball.isValid = false;
  frame.time = 11.0;
  cycle.run();
  EXPECT_EQ(status().activity, Activity::searchingBall);
  EXPECT_FLOAT_EQ(request.walkSpeed.translation.x(), -0.1f);
  EXPECT_FLOAT_EQ(request.walkSpeed.rotation, 0.f);
  frame.time = 14.9;
  cycle.run();
  EXPECT_FLOAT_EQ(request.walkSpeed.translation.x(), -0.1f);
  frame.time = 15.0;
  ball.position = {0.3f, 0.05f};
  cycle.run();
  EXPECT_FLOAT_EQ(request.walkSpeed.translation.x(), 0.f);
  EXPECT_FLOAT_EQ(request.walkSpeed.rotation, -0.6f);

  // Lost further away (beyond 0.6 m), on the left: turn left at once.
  ball = BallModel{{0.8f, 0.1f}, {0.f, 0.f}, 20.0, true};
  frame.time = 20.0;
  cycle.run();
  ball.isValid = false;
  frame.time = 20.1;
  cycle.run();
  EXPECT_FLOAT_EQ(request.walkSpeed.translation.x(), 0.f);
  EXPECT_FLOAT_EQ(request.walkSpeed.rotation, 0.6f);
}

TEST_F(BehaviorTest, StandsInInitialSetAndFinishedAndWhilePenalized)
{
  for(const GamePhase phase : {GamePhase::initial, GamePhase::set, GamePhase::finished})
  {
    game().phase = phase;
    expectStanding(run(Pose2f(0.f, -1.f, 0.f), Eigen::Vector2f(-0.8f, 0.f))); // ball at the feet: still no kick
    EXPECT_EQ(status().activity, Activity::standing);
  }
  game().phase = GamePhase::playing;
  game().penalized = true;
  expectStanding(run(Pose2f(0.f, -1.f, 0.f), Eigen::Vector2f(-0.8f, 0.f)));
  game().penalized = false;
  EXPECT_TRUE(run(Pose2f(0.f, -1.f, 0.f), Eigen::Vector2f(-0.81f, 0.f)).kick);
}

TEST_F(BehaviorTest, KicksOnlyWhenTheBallIsAtTheFeetAndTheKickPointsBetweenThePosts)
{
  // Facing the goal centre, ball 0.19 m ahead: the mouth less 0.1 m inside each post opens
  // 2 atan(0.6 / 1.81) = 0.64 rad from the ball; a heading within 0.32 - 0.1 of its middle
  // is aimed. Kick, standing.
  const MotionRequest& aimed = run(Pose2f(0.f, 1.f, 0.f), Eigen::Vector2f(1.19f, 0.f));
  EXPECT_TRUE(aimed.kick);
  EXPECT_EQ(aimed.walkSpeed.translation, Eigen::Vector2f::Zero());
  EXPECT_EQ(status().activity, Activity::kicking);

  // Facing 0.3 rad left with the ball in front of the feet, at (1.182, 0.056): the posts less
  // the margins lie at atan2(0.544, 1.818) = 0.291 and atan2(-0.656, 1.818) = -0.346 rad,
  // the middle at -0.028, 0.328 rad off the heading, more than 0.318 - 0.1: no kick; it
  // turns right towards the middle instead (1.5 rad/s per rad).
  const Pose2f turned(0.3f, 1.f, 0.f);
  const MotionRequest& off = run(turned, turned * Eigen::Vector2f(0.19f, 0.f));
  EXPECT_FALSE(off.kick);
  EXPECT_NEAR(off.walkSpeed.rotation, -1.5f * 0.328f, 0.01f);
  EXPECT_EQ(status().activity, Activity::approachingBall);

  // 0.15 rad left: the middle at -0.014, 0.164 rad off, within 0.32 - 0.1: kick.
  const Pose2f slightly(0.15f, 1.f, 0.f);
  EXPECT_TRUE(run(slightly, slightly * Eigen::Vector2f(0.19f, 0.f)).kick);

  // From (2.6, 1.5) the mouth less its margins opens atan2(-0.9, 0.4) - atan2(-2.1, 0.4)
  // = 0.23 rad < 0.3, and the ball is 0.4 m before the goal line: no shot, no kick, a dribble
  // to (3 - 1.2, 0) in front of the goal, at atan2(-1.5, -0.8) = -2.061 rad: full speed ahead.
  const Eigen::Vector2f steep(2.6f, 1.5f);
  const float toFront = std::atan2(-1.5f, -0.8f);
  const Pose2f behindSteep(toFront, steep - 0.19f * Eigen::Vector2f(std::cos(toFront), std::sin(toFront)));
  const MotionRequest& dribble = run(behindSteep, steep);
  EXPECT_FALSE(dribble.kick);
  EXPECT_EQ(status().activity, Activity::dribbling);
  EXPECT_FLOAT_EQ(dribble.walkSpeed.translation.x(), 0.25f);
  EXPECT_NEAR(dribble.walkSpeed.rotation, 0.f, 1e-4f);
  EXPECT_NEAR(status().target.translation.x(), 1.8f, 1e-5f);
  // From 5 m straight in front of the goal it opens 2 atan(0.6 / 5) = 0.24 rad: no shot,
  // but, far from the goal line, a long kick at the goal's centre.
  EXPECT_TRUE(run(Pose2f(0.f, -2.19f, 0.f), Eigen::Vector2f(-2.f, 0.f)).kick);

  // Aimed, but the ball 8 cm to the side of the kicking line or rolling: no kick.
  EXPECT_FALSE(run(Pose2f(0.f, 1.f, 0.f), Eigen::Vector2f(1.19f, 0.08f)).kick);
  cycle.blackboard().provide<BallModel>().velocity = {0.5f, 0.f};
  EXPECT_FALSE(run(Pose2f(0.f, 1.f, 0.f), Eigen::Vector2f(1.19f, 0.f)).kick);
}

TEST_F(BehaviorTest, StrikerInFrontOfTheBallGoesAroundItWithoutTouchingItAndKicks)
{
  // Robot between ball and goal, facing its own goal. The ideal walk takes it round the
  // ball; it must never come closer than its kick offset less 4 cm (the simulated body
  // would push the ball away) and must end with a kick that is aimed.
  Pose2f pose(pi, 2.f, 0.3f);
  const Eigen::Vector2f ball(1.f, 0.5f);
  float closest = 10.f;
  int frames = 0;
  for(; frames < 30 * 40; ++frames)
  {
    const MotionRequest& request = run(pose, ball);
    closest = std::min(closest, (pose.translation - ball).norm());
    if(request.kick)
      break;
    pose = walk(pose, request, frame);
  }
  ASSERT_LT(frames, 30 * 40) << "no kick within 40 s";
  EXPECT_GT(closest, 0.15f);
  // The kick's line from the ball along the heading reaches the goal line between the posts.
  const Eigen::Vector2f local = pose.inverse() * ball;
  EXPECT_GT(local.x(), 0.12f);
  EXPECT_LT(std::abs(local.y()), 0.05f);
  // Even scattered by 0.1 rad either way the ball passes inside the posts (|y| < 0.7 at x = 3).
  for(const float scatter : {-0.1f, 0.f, 0.1f})
    EXPECT_LT(std::abs(ball.y() + std::tan(pose.rotation + scatter) * (3.f - ball.x())), 0.7f)
        << "heading " << pose.rotation << " scattered by " << scatter;
  // Around a 0.4 m circle and in, at 0.15 .. 0.25 m/s: some 10 to 25 s.
  EXPECT_GT(frames, 30 * 5);
}

TEST_F(BehaviorTest, FieldPlayersStayOnTheFieldAndOutOfTheirOwnPenaltyArea)
{
  // The ball deep in the own penalty area (which ends at x = -3 + 0.6, |y| = 1.1): the
  // striker's targets are held 0.2 m outside it, and it never enters it, while the ideal walk
  // takes it there for 20 s.
  Pose2f pose(pi, -1.5f, 0.f);
  const Eigen::Vector2f ball(-2.7f, 0.2f);
  for(int f = 0; f < 30 * 20; ++f)
  {
    pose = walk(pose, run(pose, ball), frame);
    const Eigen::Vector2f& t = status().target.translation;
    ASSERT_FALSE(t.x() < -2.2f - 1e-5f && std::abs(t.y()) < 1.3f - 1e-5f) << "target " << t.transpose();
    ASSERT_FALSE(pose.translation.x() < -2.4f && std::abs(pose.translation.y()) < 1.1f)
        << "at " << pose.translation.transpose();
  }
  // The keeper goes for it.
  game().number = 1;
  run(pose, ball);
  EXPECT_LT(status().target.translation.x(), -2.4f);

  // A ball on the side line: the way round it would lead off the field; the robot stays
  // within 0.05 m of the line (the referee penalizes 0.15 m).
  game().number = 2;
  pose = Pose2f(0.f, 0.5f, 1.5f);
  const Eigen::Vector2f onLine(0.f, 1.98f);
  float widest = 0.f;
  for(int f = 0; f < 30 * 20; ++f)
  {
    pose = walk(pose, run(pose, onLine), frame);
    widest = std::max(widest, std::abs(pose.translation.y()));
  }
  EXPECT_LT(widest, 2.05f + 0.01f);
}

TEST_F(BehaviorTest, KeeperStaysInFrontOfItsGoalOnTheLineToTheBall)
{
  game().number = 1;
  // The guard point: 0.35 m from the goal centre (-3, 0) towards the ball (0, 1):
  // (-3, 0) + 0.35 (3, 1) / sqrt(10) = (-2.668, 0.111), facing the ball.
  Pose2f pose(0.f, -2.65f, 0.f);
  const Eigen::Vector2f ball(0.f, 1.f);
  float furthest = 0.f;
  for(int f = 0; f < 30 * 10; ++f)
  {
    pose = walk(pose, run(pose, ball), frame);
    furthest = std::max(furthest, (pose.translation - Eigen::Vector2f(-3.f, 0.f)).norm());
  }
  EXPECT_EQ(status().role, Role::keeper);
  EXPECT_EQ(status().activity, Activity::guardingGoal);
  EXPECT_NEAR(pose.translation.x(), -3.f + 0.35f * 3.f / std::sqrt(10.f), 0.1f);
  EXPECT_NEAR(pose.translation.y(), 0.35f * 1.f / std::sqrt(10.f), 0.1f);
  EXPECT_NEAR(pose.rotation, std::atan2(1.f - 0.111f, 2.668f), 0.12f);
  EXPECT_LT(furthest, 0.5f);
  expectStanding(cycle.blackboard().get<MotionRequest>()); // arrived: it stands

  // Ball unknown: back to the middle in front of the goal, facing the field, not turning away.
  for(int f = 0; f < 30 * 10; ++f)
    pose = walk(pose, run(pose, std::nullopt), frame);
  EXPECT_NEAR(pose.translation.x(), -2.65f, 0.1f);
  EXPECT_NEAR(pose.translation.y(), 0.f, 0.1f);
  EXPECT_NEAR(pose.rotation, 0.f, 0.12f);

  // A ball in its penalty area (up to 0.2 m beyond it) is cleared: it goes for it like a
  // striker; this one lies in front of it on the line to the opponent goal.
  run(pose, Eigen::Vector2f(-2.3f, 0.05f));
  EXPECT_EQ(status().activity, Activity::approachingBall);
}

TEST_F(BehaviorTest, ReadyWalksToTheKickOffPositionOnTheOwnHalfAndStands)
{
  game().phase = GamePhase::ready;
  game().ownKickOff = false;
  // From the opponent half: the striker of the team not kicking off waits outside the centre
  // circle, at (-0.6 - 0.25, 0), facing the opponent goal.
  Pose2f pose(2.f, 1.f, 1.2f);
  for(int f = 0; f < 30 * 30; ++f)
    pose = walk(pose, run(pose, Eigen::Vector2f(0.f, 0.f)), frame);
  EXPECT_EQ(status().activity, Activity::walkingToPosition);
  EXPECT_NEAR(pose.translation.x(), -0.85f, 0.08f);
  EXPECT_NEAR(pose.translation.y(), 0.f, 0.08f);
  EXPECT_NEAR(pose.rotation, 0.f, 0.1f);
  expectStanding(cycle.blackboard().get<MotionRequest>());

  game().ownKickOff = true; // the kicking-off striker stands closer, inside the circle, still seeing the ball
  run(pose, Eigen::Vector2f(0.f, 0.f));
  EXPECT_NEAR(status().target.translation.x(), -0.55f, 1e-5f);
}

TEST_F(BehaviorTest, RolesByPlayerNumber)
{
  const BehaviorParameters p;
  EXPECT_EQ(Behavior::roleOf(1, p), Role::keeper);
  EXPECT_EQ(Behavior::roleOf(2, p), Role::striker);
  EXPECT_EQ(Behavior::roleOf(3, p), Role::defender);
  EXPECT_EQ(Behavior::roleOf(4, p), Role::supporter);
  EXPECT_EQ(Behavior::roleOf(9, p), Role::supporter);
  game().number = 3;
  run(Pose2f(0.f, -1.f, 0.f), Eigen::Vector2f(1.f, 0.f));
  EXPECT_EQ(status().role, Role::defender);
  // On the line from the own goal to the ball, 1.2 m out (the ball is 4 m away).
  EXPECT_NEAR(status().target.translation.x(), -1.8f, 1e-5f);
  EXPECT_NEAR(status().target.translation.y(), 0.f, 1e-5f);
}

TEST_F(BehaviorTest, WithoutAPoseEstimateItTurnsOnTheSpot)
{
  cycle.blackboard().provide<RobotPose>().isValid = false;
  cycle.blackboard().provide<BallModel>().isValid = true;
  cycle.run();
  EXPECT_EQ(status().activity, Activity::localizing);
  EXPECT_FALSE(cycle.blackboard().get<MotionRequest>().kick);
  EXPECT_FLOAT_EQ(cycle.blackboard().get<MotionRequest>().walkSpeed.rotation, 0.6f);
}

TEST_F(BehaviorTest, KeeperGoesRoundABallBeforeItsGoalFromTheGoalSideWithoutPushingItTowardsTheGoal)
{
  // The ball 0.5 m in front of the own goal's centre, the keeper 1 m further out, between the
  // ball and the halfway line. Within 1 m of the goal's centre the ball is cleared away from
  // it, here along +x: the robot stands in front of the ball, at around = atan2(0.1, 1) = 0.0997
  // rad in the kick's frame, so it goes round anticlockwise, to the circle point 0.8 rad on:
  // (-2.5, 0) + 0.4 (cos 0.8997, sin 0.8997) = (-2.2512, 0.3132).
  game().number = 1;
  const Pose2f pose(pi, -1.5f, 0.1f);
  const Eigen::Vector2f ball(-2.5f, 0.f);
  run(pose, ball);
  EXPECT_EQ(status().activity, Activity::goingAroundBall);
  EXPECT_NEAR(status().target.translation.x(), -2.2512f, 1e-3f);
  EXPECT_NEAR(status().target.translation.y(), 0.3132f, 1e-3f);
  // In closed loop with the push model the ball never comes closer to the goal line, and the
  // keeper clears it from behind, away from its goal.
  const Approach a = approach(pose, ball);
  ASSERT_TRUE(a.kicked) << "no clearing kick within 40 s";
  EXPECT_GE(a.leastBallX, -2.5f - 1e-5f) << "pushed towards the goal line";
  EXPECT_GT(a.closest, 0.15f); // never touched it
  EXPECT_LT(a.pose.translation.x(), a.ball.x());
  for(const float scatter : {-0.1f, 0.1f})
    EXPECT_GT(std::cos(a.pose.rotation + scatter), 0.f)
        << "a kick at " << a.pose.rotation << " heads for the goal line";
}

TEST_F(BehaviorTest, FieldPlayerGoesRoundABallBesideItsPenaltyAreaWithoutPushingItTowardsTheGoalLine)
{
  // The ball 0.5 m before the own goal line, beside the penalty area (|y| < 1.1, kept 0.2 m
  // off): the striker, between it and the halfway line, gets behind it for a long kick at the
  // opponent goal without touching it or entering the area.
  const Approach a = approach(Pose2f(pi, -1.5f, 1.5f), Eigen::Vector2f(-2.5f, 1.5f));
  ASSERT_TRUE(a.kicked) << "no kick within 40 s";
  EXPECT_GE(a.leastBallX, -2.5f - 1e-5f) << "pushed towards the goal line";
  EXPECT_GT(a.closest, 0.15f);
  EXPECT_FALSE(a.inPenaltyArea);
  // At the goal's centre (3, 0): atan2(-1.5, 5.5) = -0.266 rad, within 0.1 rad.
  EXPECT_NEAR(a.pose.rotation, std::atan2(-1.5f, 5.5f), 0.1f);
}

TEST_F(BehaviorTest, WalkingIntoTheBallTowardsTheOwnGoalLineSlowsDownNearIt)
{
  // The defender at (-0.95, 0) facing its own goal, the ball 0.55 m ahead at (-1.5, 0): too far
  // to play it (0.5 m); its position, 1.5 - 0.6 = 0.9 m out from the goal towards the ball, is
  // (-2.1, 0), beyond the ball, 1.15 m ahead: full speed forward (0.25 m/s), but that walks into
  // the ball towards the own goal line. Between 0.6 and 0.3 m from the ball it may approach at
  // 0.1 m/s (0.55 - 0.3) / (0.6 - 0.3) = 0.0833 m/s.
  game().number = 3;
  const MotionRequest& request = run(Pose2f(pi, -0.95f, 0.f), Eigen::Vector2f(-1.5f, 0.f));
  EXPECT_NEAR(status().target.translation.x(), -2.1f, 1e-5f);
  EXPECT_NEAR(request.walkSpeed.translation.x(), 0.1f * 0.25f / 0.3f, 1e-5f);
  EXPECT_NEAR(request.walkSpeed.translation.y(), 0.f, 1e-6f);
  // Mirrored onto the opponent half nothing slows it down: there the ball goes away from the own goal.
  game().number = 2;
  EXPECT_FLOAT_EQ(run(Pose2f(0.f, 0.95f, 0.f), Eigen::Vector2f(1.5f, 0.f)).walkSpeed.translation.x(), 0.25f);
}

TEST_F(BehaviorTest, KeeperStepsIntoThePathOfABallRollingAtItsGoal)
{
  // The keeper at home (-2.65, 0); the ball at (-1.5, 0.4) rolling at (-1, -0.2) m/s crosses the
  // goal line at y = 0.4 - 0.2 * 1.5 = 0.1, inside the mouth, and the keeper's line x = -2.65 at
  // y = 0.4 - 0.2 * 1.15 = 0.17: it goes there sideways (1.2 * 0.17 m/s, limited to 0.15),
  // turning to face the ball (atan2(0.23, 1.15) = 0.197 rad at 1.5 rad/s per rad).
  game().number = 1;
  const Pose2f home(0.f, -2.65f, 0.f);
  cycle.blackboard().provide<BallModel>().velocity = {-1.f, -0.2f};
  const MotionRequest& request = run(home, Eigen::Vector2f(-1.5f, 0.4f));
  EXPECT_EQ(status().activity, Activity::blocking);
  EXPECT_NEAR(status().target.translation.x(), -2.65f, 1e-5f);
  EXPECT_NEAR(status().target.translation.y(), 0.17f, 1e-5f);
  EXPECT_NEAR(request.walkSpeed.translation.x(), 0.f, 1e-5f);
  EXPECT_NEAR(request.walkSpeed.translation.y(), 0.15f, 1e-5f);
  EXPECT_NEAR(request.walkSpeed.rotation, 1.5f * std::atan2(0.23f, 1.15f), 1e-4f);
  // Rolling wide of the goal (crossing the line at y = 0.4 + 0.6 * 1.5 = 1.3) or slower than
  // 0.3 m/s: it guards the goal on the line to the ball as usual.
  cycle.blackboard().provide<BallModel>().velocity = {-1.f, 0.6f};
  run(home, Eigen::Vector2f(-1.5f, 0.4f));
  EXPECT_EQ(status().activity, Activity::guardingGoal);
  cycle.blackboard().provide<BallModel>().velocity = {-0.2f, 0.f};
  run(home, Eigen::Vector2f(-1.5f, 0.4f));
  EXPECT_EQ(status().activity, Activity::guardingGoal);
}

TEST_F(BehaviorTest, NoClearingKickWhoseLineCouldEnterTheOwnGoal)
{
  // The ball 5 cm before the own goal line at y = 0.3: it is cleared away from the goal's
  // centre, at atan2(0.3, 0.05) = 1.4056 rad, and a clearing kick is aimed within 0.4 rad of
  // that. The keeper behind the ball (0.19 m) with a heading 0.3 rad anticlockwise of it,
  // 1.7056 rad, is aimed, but that line reaches the goal line after 0.05 / 0.134 = 0.37 m at
  // y = 0.3 + 0.37 * 0.991 = 0.67, inside the post at 0.7: no kick. 0.3 rad clockwise, at
  // 1.1056 rad, the line leaves the goal behind: kick.
  game().number = 1;
  const Eigen::Vector2f ball(-2.95f, 0.3f);
  for(const float heading : {1.4056f + 0.3f, 1.4056f - 0.3f})
  {
    const Pose2f pose(heading, ball - 0.19f * Eigen::Vector2f(std::cos(heading), std::sin(heading)));
    const bool kick = run(pose, ball).kick;
    EXPECT_EQ(kick, heading < 1.4056f) << "heading " << heading;
  }
}
