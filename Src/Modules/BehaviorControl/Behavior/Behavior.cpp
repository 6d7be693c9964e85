#include "Modules/BehaviorControl/Behavior/Behavior.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
void BehaviorParameters::validate() const
{
  checkNumbersNonNegative(nlohmann::json(*this));
}

namespace
{
float angleOf(const Eigen::Vector2f& v)
{
  return std::atan2(v.y(), v.x());
}

/** The pose at `position` that faces `lookAt`. */
Pose2f facing(const Eigen::Vector2f& position, const Eigen::Vector2f& lookAt)
{
  return Pose2f(angleOf(lookAt - position), position);
}
} // namespace

Role Behavior::roleOf(int number, const BehaviorParameters& p)
{
  if(number >= 1 && number <= static_cast<int>(p.roles.size()))
    return p.roles[static_cast<std::size_t>(number - 1)];
  return Role::supporter;
}

void Behavior::update()
{
  role = roleOf(gameState->number, *parameters);
  if(ballModel->isValid)
  {
    // A lost ball is searched for towards the side it was last seen on, the shorter way round;
    // decided while it is known, as the stale estimate would swing from side to side with the turn.
    searchDirection = ballModel->position.y() < 0.f ? -1.f : 1.f;
    lostAt = -1.0;
  }
  *behaviorStatus = BehaviorStatus{};
  behaviorStatus->role = role;
  motionRequest->kick = false;

  if(gameState->penalized)
    stand();
  else if(gameState->phase == GamePhase::ready)
    ready(role);
  else if(gameState->phase == GamePhase::playing)
    play(role);
  else
    stand(); // INITIAL, SET, FINISHED: the rules forbid walking
}

void Behavior::ready(Role role)
{
  if(!robotPose->isValid)
    return turnOnSpot(Activity::localizing, 1.f);
  // Kick-off positions on the own half, scaled with the field. Only the team that kicks off
  // may have a player inside the centre circle.
  const FieldDimensions& f = *fieldDimensions;
  Eigen::Vector2f position;
  switch(role)
  {
  case Role::keeper:
    position = {-f.halfLength() + parameters->keeperDistance, 0.f};
    break;
  case Role::striker:
    position = gameState->ownKickOff ? Eigen::Vector2f(-parameters->kickOffDistance, 0.f)
                                     : Eigen::Vector2f(-f.centreCircleRadius - 0.25f, 0.f);
    break;
  case Role::defender:
    position = {-0.5f * f.halfLength(), 0.25f * f.halfWidth()};
    break;
  default:
    position = {-0.3f * f.halfLength(), -0.5f * f.halfWidth()};
    break;
  }
  walkTo(Pose2f(0.f, position), Activity::walkingToPosition);
}

void Behavior::play(Role role)
{
  if(!robotPose->isValid)
    return turnOnSpot(Activity::localizing, 1.f);
  switch(role)
  {
  case Role::keeper:
    return keeper();
  case Role::striker:
    return striker();
  case Role::defender:
    return defender();
  default:
    return supporter();
  }
}

void Behavior::striker()
{
  const BehaviorParameters& p = *parameters;
  const BallModel& ball = *ballModel;
  if(!ball.isValid)
  {
    behindBall = false;
    return searchBall();
  }

  const Pose2f& pose = robotPose->pose;
  const Eigen::Vector2f ballField = ballOnField();
  const Eigen::Vector2f goal(fieldDimensions->halfLength(), 0.f); // the goal the robot believes is the opponent's
  const Eigen::Vector2f ownGoal(-fieldDimensions->halfLength(), 0.f);
  // The goal's mouth as seen from the ball, less a margin inside each post. A shot goes at
  // its middle, where it opens wide enough for the kick's scatter. Where it does not, a long
  // kick at the goal's centre from afar still brings the ball closer; near the goal line, at
  // a steep angle, the fixed-strength kick would send the ball along the line or across the
  // field, so the robot dribbles it to the front of the goal instead.
  const float postY = 0.5f * fieldDimensions->goalInnerWidth - p.kickPostMargin;
  const float leftPost = angleOf(Eigen::Vector2f(goal.x(), postY) - ballField);
  const float rightPost = angleOf(Eigen::Vector2f(goal.x(), -postY) - ballField);
  const float opening = normalizeAngle(leftPost - rightPost);
  // Near the own goal the ball is cleared instead, away from the goal's centre: the robot then
  // gets behind it from the goal's side, and no way round it leads behind the goal line.
  const bool clear = (ballField - ownGoal).norm() < p.clearDistance;
  const bool shoot = !clear && ballField.x() < goal.x() && opening > p.kickMinOpening;
  const bool dribble = !clear && !shoot && goal.x() - ballField.x() < p.dribbleDistance;
  const float kickDirection = clear     ? angleOf(ballField - ownGoal)
                              : shoot   ? normalizeAngle(rightPost + 0.5f * opening)
                              : dribble ? angleOf(Eigen::Vector2f(goal.x() - p.passDistance, 0.f) - ballField)
                                        : angleOf(goal - ballField);
  const Eigen::Vector2f along(std::cos(kickDirection), std::sin(kickDirection));

  // The robot in the kick frame: origin at the ball, x along the kick. Directly behind the
  // ball is the angle pi.
  const Eigen::Vector2f offset = Eigen::Rotation2Df(-kickDirection) * (pose.translation - ballField);
  const float around = angleOf(offset);
  const float offBehind = pi - std::abs(around);
  behindBall = offBehind < p.behindAngle + (behindBall ? p.behindHysteresis : 0.f);

  if(!behindBall)
  {
    // On the circle around the ball, a step further round towards the side behind it, facing
    // the ball. The same way round until behind it: turning back and forth in front of the
    // ball would walk into it. The shorter way, unless more of it lies off the field or in the
    // own penalty area than of the other (the targets there are moved, cutting across the circle).
    const auto onCircle = [&](float angle)
    {
      return Eigen::Vector2f(ballField + p.orbitRadius * Eigen::Vector2f(std::cos(kickDirection + angle),
                                                                         std::sin(kickDirection + angle)));
    };
    if(orbitSide == 0.f)
    {
      const auto blockedOnTheWay = [&](float side)
      {
        int blocked = 0;
        for(float a = around; side * a < pi; a += side * 0.1f)
          blocked += (legal(onCircle(a)) - onCircle(a)).norm() > p.positionTolerance ? 1 : 0;
        return blocked;
      };
      const float shorter = around >= 0.f ? 1.f : -1.f;
      orbitSide = blockedOnTheWay(-shorter) < blockedOnTheWay(shorter) ? -shorter : shorter;
    }
    const float next = orbitSide > 0.f ? std::min(pi, around + p.orbitStep) : std::max(-pi, around - p.orbitStep);
    return walkTo(facing(onCircle(next), ballField), Activity::goingAroundBall, false);
  }
  orbitSide = 0.f;

  const Eigen::Vector2f& b = ball.position;
  const float headingError = normalizeAngle(kickDirection - pose.rotation);
  if(dribble)
  {
    // Walking into the ball pushes it ahead; the sideways step keeps it in front of the body's centre.
    if(b.x() > 0.f && b.x() < p.dribbleMaxX && std::abs(b.y()) < p.dribbleMaxY &&
       std::abs(headingError) < p.dribbleMaxAngle && !intoOwnGoal(ballField, pose.rotation))
    {
      behaviorStatus->activity = Activity::dribbling;
      behaviorStatus->hasTarget = true;
      behaviorStatus->target = Pose2f(kickDirection, goal.x() - p.passDistance, 0.f);
      motionRequest->walkSpeed = Pose2f(std::clamp(p.rotationGain * headingError, -p.maxTurn, p.maxTurn), p.maxForward,
                                        std::clamp(p.translationGain * b.y(), -p.maxSideways, p.maxSideways));
      return;
    }
  }
  else
  {
    // A shot is aimed when the kick's scatter stays inside the opening; a long kick when it
    // points at the goal's centre closely enough; a clearing kick roughly away from the own
    // goal. None whose line, scattered, could enter the own goal.
    const float tolerance = clear ? p.clearMaxAngle : shoot ? 0.5f * opening - p.kickScatter : p.kickMaxAngle;
    const bool aimed = std::abs(headingError) < tolerance && !intoOwnGoal(ballField, pose.rotation);
    if(aimed && b.x() > p.kickMinX && b.x() < p.kickMaxX && std::abs(b.y()) < p.kickMaxY &&
       ball.velocity.norm() < p.kickMaxBallSpeed)
    {
      behaviorStatus->activity = Activity::kicking;
      motionRequest->walkSpeed = Pose2f();
      motionRequest->kick = true;
      return;
    }
  }
  walkTo(Pose2f(kickDirection, ballField - p.kickOffset * along), Activity::approachingBall, false);
}

void Behavior::keeper()
{
  const BehaviorParameters& p = *parameters;
  const FieldDimensions& f = *fieldDimensions;
  const Eigen::Vector2f goal(-f.halfLength(), 0.f); // the goal it believes is its own
  const Eigen::Vector2f home = goal + Eigen::Vector2f(p.keeperDistance, 0.f);
  if(!ballModel->isValid)
    // A keeper turning away from the field would leave the goal open; the head sweep covers the field ahead.
    return walkTo(Pose2f(0.f, home), Activity::walkingToPosition);

  const Eigen::Vector2f ballField = ballOnField();
  // A ball rolling at the goal: into its path on the keeper's line, facing it. The body stops
  // the ball; going for it to clear it would meet it from the side and deflect it in.
  const Eigen::Vector2f velocity = Eigen::Rotation2Df(robotPose->pose.rotation) * ballModel->velocity;
  const float mouth = 0.5f * f.goalInnerWidth;
  if(velocity.x() < -p.blockMinSpeed && ballField.x() > goal.x() &&
     std::abs(ballField.y() + velocity.y() * (goal.x() - ballField.x()) / velocity.x()) < mouth + p.ownGoalMargin)
  {
    const float x = std::min(home.x(), ballField.x()); // where the ball passes that line (or is, if past it)
    const float y = ballField.y() + velocity.y() * (x - ballField.x()) / velocity.x();
    return walkTo(facing(Eigen::Vector2f(x, std::clamp(y, -mouth, mouth)), ballField), Activity::blocking);
  }
  const bool inPenaltyArea = ballField.x() < goal.x() + f.penaltyAreaLength + p.clearMargin &&
                             std::abs(ballField.y()) < 0.5f * f.penaltyAreaWidth + p.clearMargin;
  if(inPenaltyArea && ballField.x() > goal.x())
    return striker();

  // On the line from the goal centre to the ball; never turned so far that it would stand beside the goal.
  Eigen::Vector2f towards = ballField - goal;
  towards.x() = std::max({towards.x(), 0.3f * std::abs(towards.y()), 0.01f});
  const Eigen::Vector2f guard = goal + p.keeperDistance * towards.normalized();
  walkTo(facing(guard, ballField), Activity::guardingGoal);
}

void Behavior::defender()
{
  const BehaviorParameters& p = *parameters;
  if(!ballModel->isValid)
    return searchBall();
  const Eigen::Vector2f ballField = ballOnField();
  if(ballField.x() < 0.f && ballModel->position.norm() < p.playBallDistance)
    return striker();
  const Eigen::Vector2f goal(-fieldDimensions->halfLength(), 0.f);
  const Eigen::Vector2f towards =
      ballField.x() > goal.x() + 0.01f ? Eigen::Vector2f(ballField - goal) : Eigen::Vector2f(1.f, 0.f);
  const float distance =
      std::clamp(towards.norm() - p.defenderBallDistance, p.keeperDistance + 0.5f, p.defenderDistance);
  const Eigen::Vector2f position = goal + distance * towards.normalized();
  walkTo(facing(position, ballField), Activity::walkingToPosition);
}

void Behavior::supporter()
{
  const BehaviorParameters& p = *parameters;
  if(!ballModel->isValid)
    return searchBall();
  const Eigen::Vector2f ballField = ballOnField();
  if(ballField.x() < 0.f && ballModel->position.norm() < p.playBallDistance)
    return striker();
  const FieldDimensions& f = *fieldDimensions;
  const float side = ballField.y() > 0.f ? -1.f : 1.f;
  const Eigen::Vector2f position(
      std::clamp(ballField.x() - p.supporterBack, -f.halfLength() + 1.f, f.halfLength() - 1.f),
      std::clamp(ballField.y() + side * p.supporterSide, -f.halfWidth() + 0.3f, f.halfWidth() - 0.3f));
  walkTo(facing(position, ballField), Activity::walkingToPosition);
}

Eigen::Vector2f Behavior::legal(const Eigen::Vector2f& target) const
{
  const FieldDimensions& f = *fieldDimensions;
  const BehaviorParameters& p = *parameters;
  Eigen::Vector2f t(std::clamp(target.x(), -f.halfLength() - p.beyondLines, f.halfLength() + p.beyondLines),
                    std::clamp(target.y(), -f.halfWidth() - p.beyondLines, f.halfWidth() + p.beyondLines));
  if(role == Role::keeper)
    return t;
  const float front = -f.halfLength() + f.penaltyAreaLength + p.penaltyAreaMargin;
  const float side = 0.5f * f.penaltyAreaWidth + p.penaltyAreaMargin;
  if(t.x() < front && std::abs(t.y()) < side)
  {
    // To the nearest edge of the area (with the margin): its front or one of its sides.
    if(front - t.x() < side - std::abs(t.y()))
      t.x() = front;
    else
      t.y() = std::copysign(side, t.y());
  }
  return t;
}

void Behavior::walkTo(const Pose2f& target, Activity activity, bool standWhenReached)
{
  const BehaviorParameters& p = *parameters;
  behaviorStatus->hasTarget = true;
  behaviorStatus->target = Pose2f(target.rotation, legal(target.translation));
  behaviorStatus->activity = activity;

  const Pose2f relative = robotPose->pose.inverse() * behaviorStatus->target; // the target in the robot frame
  const float distance = relative.translation.norm();
  const float turn = relative.rotation;
  if(!standWhenReached)
    atTarget = false;
  else
  {
    const float slack = atTarget ? 2.f : 1.f;
    atTarget = distance < slack * p.positionTolerance && std::abs(turn) < slack * p.angleTolerance;
    if(atTarget)
    {
      motionRequest->walkSpeed = Pose2f();
      return;
    }
  }

  Pose2f& speed = motionRequest->walkSpeed;
  if(distance > p.farDistance)
  {
    // Walking forward is the NAO's fastest and surest; turn first where the target lies far to the side.
    const float direction = angleOf(relative.translation);
    speed.rotation = std::clamp(p.rotationGain * direction, -p.maxTurn, p.maxTurn);
    speed.translation = {p.maxForward * std::clamp(1.f - std::abs(direction) / (pi / 3.f), 0.f, 1.f), 0.f};
  }
  else
  {
    Eigen::Vector2f v = p.translationGain * relative.translation;
    // Scaled as a whole, so that the robot keeps walking straight at the target.
    const float scale = std::max({1.f, v.x() / p.maxForward, -v.x() / p.maxBackward, std::abs(v.y()) / p.maxSideways});
    speed.translation = v / scale;
    speed.rotation = std::clamp(p.rotationGain * turn, -p.maxTurn, p.maxTurn);
  }
  speed = offBall(speed);
}

bool Behavior::intoOwnGoal(const Eigen::Vector2f& from, float direction) const
{
  const float line = -fieldDimensions->halfLength();
  if(from.x() <= line)
    return false; // behind the line: out of play already
  // The mouth, widened by the margin, spans an angle as seen from `from`; the kick's scatter
  // widens its direction by as much.
  const float reach = 0.5f * fieldDimensions->goalInnerWidth + parameters->ownGoalMargin;
  const float right = angleOf(Eigen::Vector2f(line, -reach) - from),
              left = angleOf(Eigen::Vector2f(line, reach) - from);
  const float span = normalizeAngle(left - right);
  const float middle = normalizeAngle(right + 0.5f * span);
  return std::abs(normalizeAngle(direction - middle)) < 0.5f * std::abs(span) + parameters->kickScatter;
}

Pose2f Behavior::offBall(const Pose2f& speed) const
{
  const BehaviorParameters& p = *parameters;
  const Eigen::Vector2f& ball = ballModel->position;
  const float distance = ball.norm();
  if(!ballModel->isValid || distance >= p.nearBallDistance || distance < 1e-3f || ballOnField().x() >= 0.f)
    return speed;
  // The way from the robot to the ball: walking along it pushes the ball that way, here
  // towards the own goal line. That part of the walk is slowed down near the ball and stopped
  // within ballClearance; the rest (round the ball) stays.
  const Eigen::Vector2f towards = ball / distance;
  if((Eigen::Rotation2Df(robotPose->pose.rotation) * towards).x() >= 0.f)
    return speed;
  const float allowed =
      p.nearBallSpeed * std::clamp((distance - p.ballClearance) / (p.nearBallDistance - p.ballClearance), 0.f, 1.f);
  const float along = speed.translation.dot(towards);
  Pose2f result = speed;
  if(along > allowed)
    result.translation -= (along - allowed) * towards;
  return result;
}

void Behavior::turnOnSpot(Activity activity, float direction)
{
  behaviorStatus->activity = activity;
  atTarget = false;
  motionRequest->walkSpeed = Pose2f(direction * parameters->searchTurnSpeed, 0.f, 0.f);
}

void Behavior::searchBall()
{
  const BallModel& ball = *ballModel;
  if(lostAt < 0.0)
    lostAt = frameInfo->time;
  if(ball.lastSeen >= 0.0 && frameInfo->time - lostAt < parameters->backOffTime &&
     ball.position.norm() < parameters->backOffDistance)
  {
    // Turning would keep the ball circling below the camera's view; stepping back brings it in.
    behaviorStatus->activity = Activity::searchingBall;
    atTarget = false;
    motionRequest->walkSpeed = Pose2f(0.f, -parameters->maxBackward, 0.f);
    return;
  }
  turnOnSpot(Activity::searchingBall, searchDirection);
}

void Behavior::stand()
{
  behaviorStatus->activity = Activity::standing;
  atTarget = false;
  motionRequest->walkSpeed = Pose2f();
}

MAKE_MODULE(Behavior)
} // namespace tessera
