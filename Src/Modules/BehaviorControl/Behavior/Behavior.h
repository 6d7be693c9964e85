// Provides the MotionRequest (and a BehaviorStatus saying why) from RobotPose, BallModel,
// GameState and FieldDimensions: a simple soccer behaviour with roles by player number.
//   striker:   gets behind the ball on the line from the goal it believes is the opponent's
//              (going around the ball if it stands in front of it, the same way round until
//              it is behind, and the other way where that way would leave the field), and
//              kicks when the ball lies in front of its feet and the kick points between the
//              posts; where the goal opens too narrowly for a shot it kicks from afar at the
//              goal's centre and, near the goal at a steep angle, dribbles the ball to the
//              front of it; a ball near the own goal is cleared, away from the goal's centre;
//   keeper:    stands in front of the goal it believes is its own, on the line to the ball,
//              steps into the path of a ball rolling at the goal (its body stops the ball),
//              and clears a ball lying in its penalty area;
//   defender:  on the line between the ball and the own goal, further out than the keeper;
//   supporter: behind the ball, to the side away from it.
// Every target stays on the field and, but for the keeper's, off the own penalty area, where
// the rules would penalize the robot. No own goals: on the own half a robot near the ball
// never walks into it towards its own goal line (it slows down within nearBallDistance and
// stops that part of its walk within ballClearance, walking round the ball instead), and it
// never kicks or dribbles along a line that, scattered, would enter its own goal.
// READY: walk to a kick-off position on the own half. INITIAL, SET, FINISHED, penalized:
// stand. A field player that does not know where the ball is turns on the spot, unless it
// lost it near its feet, where the upper camera cannot see it: then it steps back first.
// Everything is in the robot's belief (RobotPose): with a mirrored pose it plays towards its
// own goal, which is the failure the background compass exists to prevent.
#pragma once

#include "Framework/Module.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/MotionControl/MotionRequest.h"

#include <vector>

namespace tessera
{
struct BehaviorParameters
{
  // Role of player number 1, 2, ...; numbers beyond the list are supporters.
  std::vector<Role> roles = {Role::keeper, Role::striker, Role::defender, Role::supporter, Role::supporter};

  // What is asked of the walk (the NAO's walk reaches about these).
  float maxForward = 0.25f;        // m/s
  float maxBackward = 0.1f;        // m/s
  float maxSideways = 0.15f;       // m/s
  float maxTurn = 1.f;             // rad/s
  float translationGain = 1.2f;    // 1/s: speed per metre still to go, near the target
  float rotationGain = 1.5f;       // 1/s: turn speed per radian still to turn
  float farDistance = 0.5f;        // m: beyond this, face the way to walk and walk forward
  float positionTolerance = 0.08f; // m: a position counts as reached (then the robot stands)
  float angleTolerance = 0.1f;     // rad: a heading counts as reached
  float searchTurnSpeed = 0.6f;    // rad/s, turning on the spot without ball or pose
  float backOffDistance = 0.6f;    // m: a ball lost nearer than this lies below the upper camera's view ...
  float backOffTime = 4.f;         // s: ... so for this long after it was lost the robot steps back

  // Getting behind the ball and kicking it.
  float kickOffset = 0.19f; // m, hip centre behind the ball centre when kicking (toes stay off the ball)
  float kickMinX = 0.12f;   // the ball in the robot frame where a kick hits it (m)
  float kickMaxX = 0.26f;
  float kickMaxY = 0.05f;
  float kickPostMargin = 0.1f; // m inside each post the ball must pass (its radius, and some)
  float kickScatter = 0.1f;    // rad the kick's direction may scatter (the simulated kick: 0.08 std dev)
  float kickMinOpening = 0.3f; // rad the goal, less those margins, must open as seen from the ball for a shot
  float kickMaxAngle = 0.1f;   // rad off the goal's centre within which a long kick (no shot, from afar) is aimed
  float dribbleDistance = 2.f; // m before the goal line within which a ball that is no shot is dribbled
  float passDistance = 1.2f;   // m in front of the goal's centre: where the ball is dribbled to
  float dribbleMaxX = 0.6f;    // the ball in the robot frame while dribbling (m)
  float dribbleMaxY = 0.1f;
  float dribbleMaxAngle = 0.3f;  // rad off the dribble's direction
  float kickMaxBallSpeed = 0.3f; // m/s: a faster ball would have rolled away when the foot arrives
  float orbitRadius = 0.4f;      // m, circle around the ball on which a robot in front of it gets behind it
  float orbitStep = 0.8f;        // rad ahead on that circle the robot walks to
  float behindAngle = 0.5f;      // rad off the line behind the ball within which it walks straight to the kick pose
  float behindHysteresis = 0.4f; // rad more before it gives up that and goes around again

  // No own goals.
  float nearBallDistance = 0.6f; // m: nearer, walking into the ball towards the own goal line slows down ...
  float nearBallSpeed = 0.1f;    // m/s, to this at most at nearBallDistance, falling to nothing at ...
  float ballClearance = 0.3f;    // m (ball centre to hip; the body touches it at ~0.15 m)
  float ownGoalMargin = 0.2f;    // m beside each own post a kick's or dribble's line must pass
  float clearDistance = 1.f;     // m from the own goal's centre within which the ball is cleared away from it
  float clearMaxAngle = 0.4f;    // rad off the clearing direction within which the clearing kick is aimed
  float blockMinSpeed = 0.3f;    // m/s: a ball rolling at least this fast at the own goal is blocked by the keeper

  // Positions.
  float kickOffDistance = 0.55f; // m the kicking-off striker stands behind the ball in READY (where it still sees it)
  float keeperDistance = 0.35f;  // m, keeper in front of the own goal line's centre, towards the ball
  float defenderDistance = 1.2f; // m from the own goal's centre, towards the ball
  float defenderBallDistance = 0.6f; // m at least between defender and ball on that line
  float supporterBack = 1.2f;        // m behind the ball (towards the own goal)
  float supporterSide = 1.2f;        // m to the side away from the ball
  float playBallDistance = 0.5f;     // m: a defender or supporter this close to the ball on the own half plays it
  float beyondLines = 0.05f;         // m a target may lie beyond the field lines (the rules penalize 0.15 m)
  float penaltyAreaMargin = 0.2f;    // m a field player's target keeps off its own penalty area (illegal defender)
  float clearMargin = 0.2f;          // m beyond the own penalty area within which the keeper still clears the ball

  /** Each number is a distance, speed, gain, angle or time: none is negative. */
  void validate() const;
};
TESSERA_SERIALIZE(BehaviorParameters, roles, maxForward, maxBackward, maxSideways, maxTurn, translationGain,
                  rotationGain, farDistance, positionTolerance, angleTolerance, searchTurnSpeed, backOffDistance,
                  backOffTime, kickOffset, kickMinX, kickMaxX, kickMaxY, kickPostMargin, kickScatter, kickMinOpening,
                  kickMaxAngle, dribbleDistance, passDistance, dribbleMaxX, dribbleMaxY, dribbleMaxAngle,
                  kickMaxBallSpeed, orbitRadius, orbitStep, behindAngle, behindHysteresis, nearBallDistance,
                  nearBallSpeed, ballClearance, ownGoalMargin, clearDistance, clearMaxAngle, blockMinSpeed,
                  kickOffDistance, keeperDistance, defenderDistance, defenderBallDistance, supporterBack, supporterSide,
                  playBallDistance, beyondLines, penaltyAreaMargin, clearMargin)

class Behavior : public Module
{
  Requires<RobotPose> robotPose{this};
  Requires<BallModel> ballModel{this};
  Requires<GameState> gameState{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Requires<FrameInfo> frameInfo{this};
  Provides<MotionRequest> motionRequest{this};
  Provides<BehaviorStatus> behaviorStatus{this};
  Parameters<BehaviorParameters> parameters{this};

public:
  void update() override;

  /** The role of a player number under `p`. */
  static Role roleOf(int number, const BehaviorParameters& p);

private:
  void play(Role role);
  void ready(Role role);
  void striker();
  void keeper();
  void defender();
  void supporter();

  /**
   * Walks to `target` (field frame): from afar facing the way it walks, near it turning to
   * the target's heading. With `standWhenReached` it stands within the tolerances.
   */
  void walkTo(const Pose2f& target, Activity activity, bool standWhenReached = true);
  void turnOnSpot(Activity activity, float direction);
  /** Without a ball: step back from one just lost at the feet, else turn towards the side it was last seen on. */
  void searchBall();
  void stand();

  Eigen::Vector2f ballOnField() const { return robotPose->pose * ballModel->position; }
  /** `target` moved onto the field and, for field players, out of the own penalty area. */
  Eigen::Vector2f legal(const Eigen::Vector2f& target) const;
  /** Whether a ball sent from `from` (field) at `direction`, scattered by kickScatter, could enter the own goal. */
  bool intoOwnGoal(const Eigen::Vector2f& from, float direction) const;
  /** `speed` (robot frame) less what of it would push the ball, near it on the own half, at the own goal line. */
  Pose2f offBall(const Pose2f& speed) const;

  Role role = Role::none;      // this frame's
  bool behindBall = false;     // the striker's side of the behindAngle hysteresis
  float orbitSide = 0.f;       // +1 anticlockwise, -1 clockwise round the ball; 0: not going around
  float searchDirection = 1.f; // +1 left, -1 right: the side the ball was last known on
  double lostAt = -1.0;        // FrameInfo time the ball became unknown; negative: it is known
  bool atTarget = false;       // walkTo's: reached, standing until the target moves off by twice the tolerance
};
} // namespace tessera
