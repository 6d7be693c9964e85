// Behavior and HeadControl in the simulator (Scenes/Lab2012.json, one striker alone on the
// field, the runner loop of simrecord: world steps of 10 ms, a cycle a frame at 30 Hz), with
// the referee putting a ball that left the field back in as the rules say (no penalties).
// Pose and ball are oracles from ground truth, so only the behaviour is under test:
//   - with the true pose it scores on the opponent goal (the ball's centre crosses that
//     goal line between the posts) within 60 simulated seconds;
//   - with the mirrored pose (what the symmetric field allows the SelfLocator to believe)
//     it scores an own goal instead: the failure the background compass exists to prevent;
//   - chasing a ball that rolls towards its own goal (an opponent's kick), with the true pose,
//     it never puts it into its own goal, and scores on the opponent goal.
// The camera image is not used; it is rendered tiny to keep the test fast.
#include "Framework/Cycle.h"
#include "Platform/Sim/SimulatedRobot.h"
#include "Representations/Infrastructure/GameState.h"
#include "Representations/Infrastructure/GroundTruthBall.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Simulator/Referee.h"
#include "Simulator/Scene.h"

#include <gtest/gtest.h>

#include <iostream>

using namespace tessera;

namespace
{
enum class Goal
{
  none,
  opponent, // the goal at +x of the striker's team (team 1: the global +x)
  own
};

struct Match
{
  Goal goal = Goal::none;
  double time = 0.0; // s simulated until the goal
  int kicks = 0;     // frames in which a kick was started
};

/**
 * One striker (team 1, number 2) from `start` against the ball at `ball`, rolling at
 * `ballVelocity` (global frame); the pose it is given is the truth or its mirror. `seed`, if
 * not 0, replaces the scene's (the walk's and the kick's noise).
 */
Match play(bool mirrored, const Pose2f& start, const Eigen::Vector2f& ball, double seconds,
           const Eigen::Vector2f& ballVelocity = Eigen::Vector2f::Zero(), std::uint32_t seed = 0)
{
  Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  scene.robots = {SceneRobot{1, 2, start}};
  scene.ball = ball;
  if(seed != 0)
    scene.seed = seed;
  World world(scene);
  // Straight to PLAYING (the ball is centred on the way) without penalties or stumbles: the
  // referee only puts out balls back in, so that a kick wide of a goal does not end the game.
  MatchRules rules = scene.match;
  rules.duration = static_cast<float>(seconds) + 1.f;
  rules.startPositions = StartPositions::scene;
  rules.initialTime = rules.readyTime = rules.setTime = 0.f;
  rules.manualPlacement = false;
  rules.randomFallRate = 0.f;
  rules.penalties = {0.f, false, 0.f, false, 0.f};
  Referee referee(world, rules, scene.seed);
  while(referee.phase() != GamePhase::playing)
  {
    referee.prepareStep();
    world.step();
    referee.update();
  }
  world.setBall(ball, ballVelocity);
  Renderer renderer(scene);

  const ModulesConfig modules{
      {"Image", "CameraInfo", "JointAngles", "FrameInfo", "TorsoMatrix", "InertialData", "OdometryData",
       "GroundTruthRobotPose", "GroundTruthBall", "RobotPose", "BallModel", "GameState", "FieldDimensions",
       "RobotDimensions"},
      {{"MotionRequest", "Behavior"}, {"BehaviorStatus", "Behavior"}, {"HeadMotionRequest", "HeadControl"}}};
  Cycle cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config"), modules);
  Blackboard& board = cycle.blackboard();
  board.provide<FieldDimensions>() = scene.field;
  board.provide<RobotDimensions>() = world.dimensions();
  GameState& game = board.provide<GameState>();
  game.phase = GamePhase::playing;
  game.team = 1;
  game.number = 2;

  CameraIntrinsics tiny; // nothing looks at the image
  tiny.upper.width = 16;
  tiny.upper.height = 12;
  SimulatedRobot robot(world, renderer, 0, tiny);

  const FieldDimensions& field = scene.field;
  const float inside = field.halfLength() + field.ballRadius; // the whole ball behind the line
  Match match;
  bool kicking = false;
  for(int frame = 0; frame < static_cast<int>(seconds * 30.0); ++frame)
  {
    robot.applyRequests(board);
    while(world.time() < frame / 30.0 - 1e-9)
    {
      referee.prepareStep();
      world.step();
      const Eigen::Vector3f b = world.ball().position;
      if(std::abs(b.y()) < 0.5f * field.goalInnerWidth && std::abs(b.x()) > inside)
      {
        match.goal = b.x() > 0.f ? Goal::opponent : Goal::own;
        match.time = world.time();
        return match;
      }
      referee.update(); // after the goal check: it would restart the game with a kick-off
    }
    robot.writeFrame(board, CameraId::upper);

    // The oracles: the ball as a perfect BallModel would see it, the pose true or mirrored.
    const GroundTruthRobotPose& truth = board.get<GroundTruthRobotPose>();
    const GroundTruthBall& trueBall = board.get<GroundTruthBall>();
    BallModel& model = board.provide<BallModel>();
    model.position = trueBall.relative;
    model.velocity = Eigen::Rotation2Df(-truth.pose.rotation) * trueBall.velocity;
    model.lastSeen = trueBall.timestamp;
    model.isValid = true;
    RobotPose& pose = board.provide<RobotPose>();
    pose.pose = mirrored ? truth.pose.mirrored() : truth.pose;
    pose.isValid = true;
    pose.validity = 1.f;
    pose.timestamp = truth.timestamp;

    cycle.run();
    const bool kick = board.get<MotionRequest>().kick;
    match.kicks += kick && !kicking;
    kicking = kick;
  }
  match.time = world.time();
  return match;
}

const char* name(Goal goal)
{
  return goal == Goal::opponent ? "opponent goal" : goal == Goal::own ? "own goal" : "no goal";
}
} // namespace

TEST(BehaviorStrikerSim, WithTheTruePoseItScoresOnTheOpponentGoal)
{
  // Starting beside and in front of the ball, facing away from the goal it must score on.
  const Match match = play(false, Pose2f(2.5f, 0.6f, 0.9f), {0.2f, 0.3f}, 60.0);
  std::cout << "[ striker ] true pose: " << name(match.goal) << " after " << match.time << " s, " << match.kicks
            << " kicks\n";
  EXPECT_EQ(match.goal, Goal::opponent);
}

TEST(BehaviorStrikerSim, WithTheMirroredPoseItScoresAnOwnGoal)
{
  const Match match = play(true, Pose2f(2.5f, 0.6f, 0.9f), {0.2f, 0.3f}, 60.0);
  std::cout << "[ striker ] mirrored pose: " << name(match.goal) << " after " << match.time << " s, " << match.kicks
            << " kicks\n";
  EXPECT_EQ(match.goal, Goal::own);
}

struct Start
{
  Pose2f robot;
  Eigen::Vector2f ball;
};

// Harder starts: far away and facing away, the ball near a side line; the ball on the own
// half, as near the own penalty area as a field player may get behind it, with the robot
// between it and the opponent goal; the ball near the opponent goal's
// corner, where there is no shot (dribble first); and straight from behind the ball.
const Start starts[] = {{Pose2f(pi, -2.5f, 1.5f), {1.5f, -1.2f}},
                        {Pose2f(0.f, -1.f, 0.f), {-1.6f, 0.6f}},
                        {Pose2f(-2.f, 0.5f, -0.5f), {2.5f, 1.6f}},
                        {Pose2f(-0.2f, -1.f, -0.4f), {0.5f, -0.6f}}};

TEST(BehaviorStrikerSim, FromHarderStartsItScoresWithTheTruePoseAndOwnGoalsWithTheMirroredOne)
{
  for(const Start& start : starts)
    for(const bool mirrored : {false, true})
    {
      const Match match = play(mirrored, start.robot, start.ball, 60.0);
      std::cout << "[ striker ] " << (mirrored ? "mirrored" : "true") << " pose from ("
                << start.robot.translation.transpose() << "), ball (" << start.ball.transpose()
                << "): " << name(match.goal) << " after " << match.time << " s, " << match.kicks << " kicks\n";
      EXPECT_EQ(match.goal, mirrored ? Goal::own : Goal::opponent);
    }
}

// Balls rolling towards the own goal (global -x for team 1) from around the centre, as an
// opponent's kick sends them, with the striker behind them, facing them. At the simulated
// ball's ~0.75 m/s^2 of rolling friction they stop 0.7 .. 1.3 m further on, before the own
// penalty area, where the striker must get round them from the goal's side.
const Start chases[] = {{Pose2f(pi, 0.5f, 0.2f), {-0.3f, 0.1f}},
                        {Pose2f(pi, 0.8f, -0.5f), {-0.5f, -0.4f}},
                        {Pose2f(2.8f, 0.3f, 0.8f), {-0.8f, 0.6f}},
                        {Pose2f(pi, 0.f, 0.f), {-1.f, 0.f}},
                        {Pose2f(-2.9f, 0.2f, -1.f), {-0.6f, -0.9f}}};
const Eigen::Vector2f chaseVelocities[] = {{-1.2f, 0.f}, {-1.3f, 0.1f}, {-1.1f, -0.3f}, {-1.f, 0.f}, {-1.4f, 0.4f}};

TEST(BehaviorStrikerSim, ChasingABallRollingAtItsOwnGoalItNeverScoresThereAndScoresOnTheOpponentGoal)
{
  for(std::size_t i = 0; i < std::size(chases); ++i)
  {
    const Start& start = chases[i];
    const Match match =
        play(false, start.robot, start.ball, 90.0, chaseVelocities[i], static_cast<std::uint32_t>(i + 1));
    std::cout << "[ striker ] chasing from (" << start.robot.translation.transpose() << "), ball ("
              << start.ball.transpose() << ") rolling at (" << chaseVelocities[i].transpose() << "), seed " << i + 1
              << ": " << name(match.goal) << " after " << match.time << " s, " << match.kicks << " kicks\n";
    EXPECT_NE(match.goal, Goal::own);
    EXPECT_EQ(match.goal, Goal::opponent);
  }
}
