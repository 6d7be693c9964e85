#include "Simulator/Referee.h"

#include "Framework/Validation.h"
#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
namespace
{
/** +1 if `team` attacks towards +x of the global frame, else -1. */
float attackSign(int team)
{
  return team == 1 ? 1.f : -1.f;
}

/** A phase event's detail: the phase entered. */
RefereeDetail entered(GamePhase phase)
{
  switch(phase)
  {
  case GamePhase::initial:
    return RefereeDetail::initial;
  case GamePhase::ready:
    return RefereeDetail::ready;
  case GamePhase::set:
    return RefereeDetail::set;
  case GamePhase::playing:
    return RefereeDetail::playing;
  default:
    return RefereeDetail::finished;
  }
}

constexpr std::string_view turnedBy = "turned by ", degrees = " degrees";
} // namespace

std::string detailText(const RefereeEvent& event)
{
  if(event.what == RefereeDetail::turned)
    return std::string(turnedBy) + std::to_string(event.turnDegrees) + std::string(degrees);
  return enumName(event.what);
}

void to_json(nlohmann::json& j, const RefereeEvent& e)
{
  j = {{"type", e.type},        {"time", e.time},          {"end", e.end},
       {"robot", e.robot},      {"team", e.team},          {"number", e.number},
       {"what", detailText(e)}, {"credited", e.credited},  {"touched", e.touched},
       {"kicked", e.kicked},    {"deflected", e.deflected}};
}

void from_json(const nlohmann::json& j, RefereeEvent& e)
{
  const RefereeEvent defaults;
  readKey(j, "type", e.type, defaults.type);
  readKey(j, "time", e.time, defaults.time);
  readKey(j, "end", e.end, defaults.end);
  readKey(j, "robot", e.robot, defaults.robot);
  readKey(j, "team", e.team, defaults.team);
  readKey(j, "number", e.number, defaults.number);
  readKey(j, "credited", e.credited, defaults.credited);
  readKey(j, "touched", e.touched, defaults.touched);
  readKey(j, "kicked", e.kicked, defaults.kicked);
  readKey(j, "deflected", e.deflected, defaults.deflected);
  e.what = defaults.what;
  e.turnDegrees = 0;
  const auto what = j.find("what");
  if(what == j.end())
    return;
  const std::string* text = what->get_ptr<const std::string*>();
  if(text && text->starts_with(turnedBy) && text->ends_with(degrees))
  {
    const std::string number = text->substr(turnedBy.size(), text->size() - turnedBy.size() - degrees.size());
    std::size_t used = 0;
    try
    {
      e.turnDegrees = std::stoi(number, &used);
    }
    catch(const std::exception&)
    {
      used = 0;
    }
    if(used == 0 || used != number.size())
      throw ValueError("what", "expected \"turned by <integer> degrees\", got " + what->dump());
    e.what = RefereeDetail::turned;
    return;
  }
  readKey(j, "what", e.what, defaults.what);
}

Referee::Referee(World& world, std::uint32_t seed) : Referee(world, world.scene().match, seed) {}

Referee::Referee(World& world, const MatchRules& rules, std::uint32_t seed)
    : world(world), rules_(rules), random(seed ^ 0x5eedu), kickOffTeam_(rules.kickOffTeam),
      robots(world.robots().size())
{
  validateLoaded(rules_, "match rules", "match");
  for(std::size_t i = 0; i < robots.size(); ++i)
  {
    robots[i].falls = world.robots()[i].falls;
    if(rules_.startPositions == StartPositions::sideLines)
      world.placeRobot(static_cast<int>(i), sideLinePose(static_cast<int>(i)));
  }
  events_.push_back({RefereeEventType::phase, now(), now(), -1, 0, 0, entered(phase_)});
}

GameState Referee::gameState(int index) const
{
  const SimulatedNao& robot = world.robots().at(static_cast<std::size_t>(index));
  GameState state;
  state.phase = phase_;
  state.team = robot.team;
  state.number = robot.number;
  state.ownKickOff = kickOffTeam_ == robot.team;
  state.penalized = penalized(index);
  state.secondsRemaining = std::max(0.0, static_cast<double>(rules_.duration) - now());
  state.ownScore = score(robot.team);
  state.opponentScore = score(3 - robot.team);
  return state;
}

bool headingIntoGoal(const BallState& ball, int team, const FieldDimensions& field, float deceleration)
{
  // The goal line's outer edge plus a radius: where checkGoal() counts the ball in.
  const float side = team == 2 ? 1.f : -1.f, goalLine = side * (field.halfLength() + field.ballRadius);
  const Eigen::Vector2f position = ball.position.head<2>(), velocity = ball.velocity.head<2>();
  const float towards = side * velocity.x(), speed = velocity.norm();
  if(towards <= 0.f)
    return false;
  const float dx = goalLine - position.x();
  if(side * dx < 0.f)
    return false;
  // Straight on (rolling friction acts along the path) until it stops after v^2 / (2 a);
  // without friction (a scene may say 0) it never stops.
  const float pathToLine = std::abs(dx) * speed / towards;
  const float y = position.y() + velocity.y() * dx / velocity.x();
  const bool reaches = deceleration <= 0.f || 2.f * deceleration * pathToLine <= speed * speed;
  return reaches && std::abs(y) < 0.5f * field.goalInnerWidth;
}

void Referee::prepareStep()
{
  ballBeforeStep = world.ball();
  const bool mayWalk = phase_ == GamePhase::ready || phase_ == GamePhase::playing;
  for(std::size_t i = 0; i < robots.size(); ++i)
    if(!mayWalk || robots[i].penalizedUntil >= 0.0)
    {
      NaoCommand& command = world.robots()[i].command;
      command.walkSpeed = Pose2f();
      command.kick = false;
    }
}

void Referee::update()
{
  if(phase_ == GamePhase::finished)
    return;
  trackFalls();
  returnPenalized();
  if(now() >= rules_.duration - 1e-9)
  {
    setPhase(GamePhase::finished);
    return;
  }
  const double inPhase = now() - phaseStart;
  switch(phase_)
  {
  case GamePhase::initial:
    if(inPhase >= rules_.initialTime - 1e-9)
      setPhase(GamePhase::ready);
    break;
  case GamePhase::ready:
    callPenalties();
    if(inPhase >= rules_.readyTime - 1e-9 || allSettled())
      setPhase(GamePhase::set);
    break;
  case GamePhase::set:
    if(inPhase >= rules_.setTime - 1e-9)
      setPhase(GamePhase::playing);
    break;
  case GamePhase::playing:
    trackTouch();
    if(!checkGoal())
    {
      checkBallOut();
      callPenalties();
      stumble();
      ambiguityEvents();
    }
    break;
  default:
    break;
  }
}

void Referee::setPhase(GamePhase phase)
{
  phase_ = phase;
  phaseStart = now();
  events_.push_back({RefereeEventType::phase, now(), now(), -1, 0, 0, entered(phase)});
  if(phase == GamePhase::ready)
  {
    centreBall();
    for(RobotState& r : robots)
      r.settledSince = -1.0;
  }
  else if(phase == GamePhase::set)
  {
    if(rules_.manualPlacement)
      placeForKickOff();
    centreBall();
  }
  else if(phase == GamePhase::finished)
  {
    // Whatever is still running ends with the game.
    for(RobotState& r : robots)
    {
      if(r.openFall >= 0)
        events_[static_cast<std::size_t>(r.openFall)].end = now();
      if(r.openPenalty >= 0)
        events_[static_cast<std::size_t>(r.openPenalty)].end = now();
      r.openFall = r.openPenalty = -1;
    }
  }
}

void Referee::trackFalls()
{
  for(std::size_t i = 0; i < robots.size(); ++i)
  {
    const SimulatedNao& robot = world.robots()[i];
    RobotState& r = robots[i];
    if(robot.falls > r.falls)
    {
      r.falls = robot.falls;
      if(r.openFall < 0)
      {
        r.openFall = static_cast<int>(events_.size());
        events_.push_back({RefereeEventType::fall, now(), -1.0, static_cast<int>(i), robot.team, robot.number,
                           RefereeDetail::collision});
      }
    }
    if(r.openFall >= 0 && robot.posture == NaoPosture::upright)
    {
      events_[static_cast<std::size_t>(r.openFall)].end = now();
      getUp(i);
      r.openFall = -1;
    }
  }
}

void Referee::trackTouch()
{
  const int toucher = world.ballToucher();
  if(toucher < 0 || robots[static_cast<std::size_t>(toucher)].penalizedUntil >= 0.0)
    return;
  // A contact lasts some steps; where the ball was going is what its first step met.
  const bool continued = toucher == lastTouch_ && now() - lastTouchTime < 1.5 * World::stepSize;
  lastTouch_ = toucher;
  lastTouchTime = now();
  lastTouchKicked = world.ballKicker() == toucher;
  if(lastTouchKicked)
    lastTouchDeflected = false;
  else if(!continued)
    lastTouchDeflected = headingIntoGoal(ballBeforeStep, world.robots()[static_cast<std::size_t>(toucher)].team,
                                         world.scene().field, world.scene().ballDeceleration);
}

bool Referee::checkGoal()
{
  const FieldDimensions& f = world.scene().field;
  const BallState ball = world.ball();
  const float behind = std::abs(ball.position.x()) - (f.halfLength() + f.ballRadius);
  if(behind <= 0.f || std::abs(ball.position.y()) >= 0.5f * f.goalInnerWidth || ball.position.z() >= f.goalHeight)
    return false;
  // The goal at +x is team 2's; team 1 attacks it.
  const int defending = ball.position.x() > 0.f ? 2 : 1, credited = 3 - defending;
  const bool byDefender = lastTouch_ >= 0 && world.robots()[static_cast<std::size_t>(lastTouch_)].team == defending;
  const bool deflected = byDefender && lastTouchDeflected, own = byDefender && !deflected;
  score_[credited - 1]++;
  if(own)
    ownGoals_[defending - 1]++;
  const SimulatedNao* toucher = lastTouch_ >= 0 ? &world.robots()[static_cast<std::size_t>(lastTouch_)] : nullptr;
  events_.push_back({RefereeEventType::goal, now(), now(), lastTouch_, toucher ? toucher->team : 0,
                     toucher ? toucher->number : 0, own ? RefereeDetail::ownGoal : RefereeDetail::goal, credited,
                     toucher ? lastTouchTime : -1.0, toucher && lastTouchKicked, deflected});
  lastTouch_ = -1;
  kickOffTeam_ = defending;
  setPhase(GamePhase::ready);
  return true;
}

void Referee::checkBallOut()
{
  const FieldDimensions& f = world.scene().field;
  const Eigen::Vector2f ball = world.ball().position.head<2>();
  const bool overSide = std::abs(ball.y()) > f.halfWidth() + f.ballRadius;
  const bool overGoalLine = std::abs(ball.x()) > f.halfLength() + f.ballRadius;
  if(!overSide && !overGoalLine)
    return;
  float x = ball.x();
  int toucherTeam = 0;
  if(lastTouch_ >= 0)
  {
    toucherTeam = world.robots()[static_cast<std::size_t>(lastTouch_)].team;
    x -= attackSign(toucherTeam) * rules_.ballOutBack;
  }
  const float xLimit = f.halfLength() - rules_.ballOutInset;
  x = std::clamp(x, -xLimit, xLimit);
  const float y = (ball.y() >= 0.f ? 1.f : -1.f) * (f.halfWidth() - rules_.ballOutInset);
  world.setBall({x, y});
  events_.push_back({RefereeEventType::ballOut, now(), now(), lastTouch_, toucherTeam, 0,
                     overSide ? RefereeDetail::sideLine : RefereeDetail::goalLine, 0,
                     lastTouch_ >= 0 ? lastTouchTime : -1.0, lastTouch_ >= 0 && lastTouchKicked});
  lastTouch_ = -1;
}

void Referee::callPenalties()
{
  const FieldDimensions& f = world.scene().field;
  const PenaltyRules& p = rules_.penalties;
  const double dt = World::stepSize;
  for(std::size_t i = 0; i < robots.size(); ++i)
  {
    if(robots[i].penalizedUntil >= 0.0)
      continue;
    const SimulatedNao& robot = world.robots()[i];
    const Pose2f pose = toTeam(robot.team, robot.pose);
    const float x = pose.translation.x(), y = pose.translation.y();
    if(p.leavingTheField &&
       (std::abs(x) > f.halfLength() + p.leavingMargin || std::abs(y) > f.halfWidth() + p.leavingMargin))
      penalize(static_cast<int>(i), RefereeDetail::leavingTheField);
    else if(phase_ != GamePhase::playing)
      continue;
    else if(p.illegalDefender && robot.number > 1 && x < -f.halfLength() + f.penaltyAreaLength &&
            std::abs(y) < 0.5f * f.penaltyAreaWidth)
      penalize(static_cast<int>(i), RefereeDetail::illegalDefender);
    else if(p.illegalRate > 0.f && std::uniform_real_distribution<double>(0.0, 1.0)(random) < p.illegalRate / 60.0 * dt)
      penalize(static_cast<int>(i), RefereeDetail::illegalRandom);
  }
}

void Referee::penalize(int index, RefereeDetail reason)
{
  RobotState& r = robots.at(static_cast<std::size_t>(index));
  if(r.penalizedUntil >= 0.0)
    return;
  const SimulatedNao& robot = world.robots()[static_cast<std::size_t>(index)];
  r.penalizedUntil = now() + rules_.penalties.removalTime;
  r.settledSince = -1.0;
  r.openPenalty = static_cast<int>(events_.size());
  events_.push_back({RefereeEventType::penalty, now(), -1.0, index, robot.team, robot.number, reason});
  if(r.openFall >= 0) // picked up: the fall is over
  {
    events_[static_cast<std::size_t>(r.openFall)].end = now();
    r.openFall = -1;
  }
  if(lastTouch_ == index)
    lastTouch_ = -1;
  world.placeRobot(index, benchPose(index));
}

void Referee::returnPenalized()
{
  for(std::size_t i = 0; i < robots.size(); ++i)
  {
    RobotState& r = robots[i];
    if(r.penalizedUntil < 0.0 || now() < r.penalizedUntil - 1e-9)
      continue;
    r.penalizedUntil = -1.0;
    world.placeRobot(static_cast<int>(i), returnPose(static_cast<int>(i)));
    if(r.openPenalty >= 0)
      events_[static_cast<std::size_t>(r.openPenalty)].end = now();
    r.openPenalty = -1;
  }
}

void Referee::stumble()
{
  if(rules_.randomFallRate <= 0.f)
    return;
  for(std::size_t i = 0; i < robots.size(); ++i)
  {
    const SimulatedNao& robot = world.robots()[i];
    if(robots[i].penalizedUntil >= 0.0 || robot.posture != NaoPosture::upright)
      continue;
    if(std::uniform_real_distribution<double>(0.0, 1.0)(random) >= rules_.randomFallRate / 60.0 * World::stepSize)
      continue;
    knockDown(i, RefereeDetail::stumble);
  }
}

void Referee::knockDown(std::size_t index, RefereeDetail cause)
{
  SimulatedNao& robot = world.robots()[index];
  RobotState& r = robots[index];
  // As World falls a robot: down for the fall model's times, with a heading change when
  // it is up again. Forwards or backwards, as stumbling NAOs mostly do.
  const bool forwards = std::uniform_int_distribution<int>(0, 1)(random) == 1;
  robot.posture = NaoPosture::lying;
  robot.postureTime = 0.0;
  robot.kickTime = -1.0;
  robot.walkedSpeed = Pose2f();
  robot.fallPitch = forwards ? 0.5f * pi : -0.5f * pi;
  robot.fallRoll = 0.f;
  robot.falls++;
  r.falls = robot.falls;
  if(r.openFall < 0)
  {
    r.openFall = static_cast<int>(events_.size());
    events_.push_back({RefereeEventType::fall, now(), -1.0, static_cast<int>(index), robot.team, robot.number, cause});
  }
}

bool Referee::legalKickOffPosition(int team, const Pose2f& teamPose) const
{
  const FieldDimensions& f = world.scene().field;
  const Eigen::Vector2f& p = teamPose.translation;
  if(std::abs(p.x()) > f.halfLength() || std::abs(p.y()) > f.halfWidth() || p.x() > 0.f)
    return false;
  return team == kickOffTeam_ || p.norm() >= f.centreCircleRadius;
}

bool Referee::allSettled()
{
  bool all = true;
  for(std::size_t i = 0; i < robots.size(); ++i)
  {
    RobotState& r = robots[i];
    if(r.penalizedUntil >= 0.0)
      continue;
    const SimulatedNao& robot = world.robots()[i];
    const bool still = robot.posture == NaoPosture::upright && robot.walkedSpeed.translation.norm() < 0.005f &&
                       std::abs(robot.walkedSpeed.rotation) < 0.02f &&
                       legalKickOffPosition(robot.team, toTeam(robot.team, robot.pose));
    if(!still)
      r.settledSince = -1.0;
    else if(r.settledSince < 0.0)
      r.settledSince = now();
    all = all && still && now() - r.settledSince >= rules_.settledTime - 1e-9;
  }
  return all;
}

void Referee::placeForKickOff()
{
  const FieldDimensions& f = world.scene().field;
  for(std::size_t i = 0; i < robots.size(); ++i)
  {
    if(robots[i].penalizedUntil >= 0.0)
      continue;
    const SimulatedNao& robot = world.robots()[i];
    if(legalKickOffPosition(robot.team, toTeam(robot.team, robot.pose)))
      continue;
    const auto& table = robot.team == kickOffTeam_ ? rules_.kickOffPlacement : rules_.defendingPlacement;
    const auto& p = table[static_cast<std::size_t>(std::clamp(robot.number, 1, static_cast<int>(table.size())) - 1)];
    const Pose2f teamPose(normalizeAngle(p[2]), p[0] * f.halfLength(), p[1] * f.halfWidth());
    world.placeRobot(static_cast<int>(i), toTeam(robot.team, teamPose)); // mirroring is its own inverse
    if(robots[i].openFall >= 0)
    {
      events_[static_cast<std::size_t>(robots[i].openFall)].end = now();
      robots[i].openFall = -1;
    }
    events_.push_back({RefereeEventType::placement, now(), now(), static_cast<int>(i), robot.team, robot.number,
                       RefereeDetail::illegalPosition});
  }
}

void Referee::centreBall()
{
  world.setBall(Eigen::Vector2f::Zero());
  lastTouch_ = -1;
}

Pose2f Referee::benchPose(int index) const
{
  // Beside the carpet, on the team's own side of the field, one place a player number.
  const FieldDimensions& f = world.scene().field;
  const SimulatedNao& robot = world.robots()[static_cast<std::size_t>(index)];
  const float x = -f.halfLength() + 0.45f * static_cast<float>(robot.number);
  const Pose2f teamPose(-0.5f * pi, x, f.carpetHalfWidth() + 0.35f);
  return toTeam(robot.team, teamPose);
}

Pose2f Referee::sideLinePose(int index) const
{
  const FieldDimensions& f = world.scene().field;
  const SimulatedNao& robot = world.robots()[static_cast<std::size_t>(index)];
  const int pair = (std::clamp(robot.number, 1, 6) + 1) / 2; // 1, 2, 3
  const float side = robot.number % 2 == 1 ? 1.f : -1.f;     // odd numbers on the left
  const Pose2f teamPose(-side * 0.5f * pi, -f.halfLength() + 0.25f * static_cast<float>(pair) * f.halfLength(),
                        side * f.halfWidth());
  return toTeam(robot.team, teamPose);
}

Pose2f Referee::returnPose(int index) const
{
  const FieldDimensions& f = world.scene().field;
  const SimulatedNao& robot = world.robots()[static_cast<std::size_t>(index)];
  const Eigen::Vector2f ball = toTeam(robot.team, Pose2f(0.f, world.ball().position.head<2>())).translation;
  const float side = ball.y() >= 0.f ? -1.f : 1.f; // away from the ball
  Pose2f teamPose(-side * 0.5f * pi, -f.halfLength() + f.penaltyMarkDistance, side * f.halfWidth());
  // If someone stands there, further towards the own goal line along the side line.
  for(int attempt = 0; attempt < 8; ++attempt)
  {
    bool free = true;
    for(std::size_t j = 0; j < world.robots().size(); ++j)
      if(static_cast<int>(j) != index && robots[j].penalizedUntil < 0.0 &&
         (toTeam(robot.team, world.robots()[j].pose).translation - teamPose.translation).norm() <
             2.5f * World::footprintRadius)
        free = false;
    if(free)
      break;
    teamPose.translation.x() -= 2.5f * World::footprintRadius;
  }
  return toTeam(robot.team, teamPose);
}
} // namespace tessera
