// The referee of a simulated match: the SPL's human referees and GameController in one.
// After every World step it advances the game phases INITIAL -> READY -> SET -> PLAYING
// (-> READY after a goal) -> FINISHED, detects goals and own goals, puts a ball that left
// the field back, calls penalties (the robot is taken off to a bench beside the carpet for
// removalTime s and put back at the side line: a kidnap), places robots standing at
// illegal positions at SET, and counts falls. gameState() is what each robot's
// GameController packet says. Rules come from the scene (Scene::match, MatchRules.h).
//
// Definitions (also written into the match report):
// - Goal: the ball wholly behind a goal line (its centre more than a radius beyond the
//   line's outer edge), between the posts' inner faces and below the crossbar, while
//   PLAYING. It counts for the team attacking that goal, whoever touched the ball last.
// - Own goal: a goal whose last toucher plays for the team defending that goal, unless that
//   touch was a contact (not a kick) with a ball already on its way into that goal: as in
//   football's statistics, a shot on target that a defender deflects in is the attackers'
//   goal ("deflected"). On its way in: rolling on, slowed by the scene's ball deceleration,
//   it would have crossed the goal line between the posts. An own goal scores for the other
//   team and is counted against the toucher's team.
// - Last touch: at each step, the robot that touched the ball in it as World says
//   (World::ballToucher: a kick that hit it, else the deepest ODE contact between the ball and
//   a robot's shapes, upright or fallen), unless that robot is penalized. A ball rolling past
//   a robot without contact is no touch. No distance is needed: robots move the ball only
//   through ODE's contacts and kicks, so a dribble is a contact too.
// - Out: the ball wholly beyond a side line, or beyond a goal line outside the goal. It is
//   put back ballOutInset inside the side line on the side it left, ballOutBack metres
//   towards the goal of the team that touched it last (SPL 2012 throw-in), lying still.
// - Placement at the end of READY: a robot is legal on its own half, inside the field, and,
//   for the team not kicking off, outside the centre circle; others are put at the
//   placement position of their number.
// - Penalties: leaving the field (ground point beyond the lines by leavingMargin, READY or
//   PLAYING), illegal defender (a field player in its own penalty area while PLAYING),
//   and random "illegal" calls at a rate. Return: on the side line at the height of the
//   own penalty mark, on the side away from the ball, facing into the field.
// - Start: in INITIAL robots stand on the side lines of their own half facing the field,
//   players 1 and 2 a quarter of the half from the goal line, 3 and 4 half-way, 5 and 6
//   three quarters (odd numbers on the left), unless the rules keep the scene's poses.
// - Robots may not walk in INITIAL, SET and FINISHED, nor while penalized: the referee
//   holds them (a real robot would be penalized for it; here its walk is suppressed).
// - Ambiguity events (rules.ambiguity, off by default), each a robot's at a rate per minute
//   of PLAYING while it is upright and not penalized, at least minInterval s after its last:
//   a mirror kidnap puts it at the mirror image of its pose through the field centre
//   ((x, y, theta) -> (-x, -y, theta + pi)); a restart puts it at a pose drawn uniformly on
//   the field (inside the lines) and tells the match to restart its software (the event);
//   a turned get-up knocks it over, and when it is upright again turns its true pose by an
//   angle of a size uniform in [minTurn, maxTurn], either way. Odometry knows of none of it.
//   With the events off no random number is drawn for them.
#pragma once

#include "Representations/Infrastructure/GameState.h"
#include "Simulator/MatchRules.h"
#include "Simulator/World.h"

#include <random>
#include <string>
#include <vector>

namespace tessera
{
enum class RefereeEventType
{
  phase,     // the game phase changed (what: the phase entered)
  goal,      // what: goal or ownGoal; credited: the team it counts for; robot: the last toucher, if any (touched,
             // kicked: how)
  ballOut,   // the ball was put back; what: the line it crossed
  penalty,   // robot penalized at time, returned at end; what: the reason
  fall,      // robot fell at time, upright again at end; what: collision, stumble or pushed
  placement, // robot put at its placement position at SET; what: illegalPosition
  // Ambiguity events (MatchRules::ambiguity), all while PLAYING:
  mirrorKidnap, // robot set down at the mirror image of its pose, its software told nothing (what: mirrorImage)
  restart,      // robot's software restarted without a belief, the robot at a random pose (what: crash)
  turnedGetUp   // robot stood up from a fall (pushed or any other) turned (what: turned, by turnDegrees)
};
TESSERA_ENUM(RefereeEventType, {RefereeEventType::phase, "phase"}, {RefereeEventType::goal, "goal"},
             {RefereeEventType::ballOut, "ballOut"}, {RefereeEventType::penalty, "penalty"},
             {RefereeEventType::fall, "fall"}, {RefereeEventType::placement, "placement"},
             {RefereeEventType::mirrorKidnap, "mirrorKidnap"}, {RefereeEventType::restart, "restart"},
             {RefereeEventType::turnedGetUp, "turnedGetUp"})

/** What an event was, within its type. Its names are what the match report shows. */
enum class RefereeDetail
{
  // phase: the phase entered
  initial,
  ready,
  set,
  playing,
  finished,

  // goal
  goal,
  ownGoal,

  // ballOut: the line the ball crossed
  sideLine,
  goalLine,

  // penalty: the reason
  leavingTheField,
  illegalDefender,
  illegalRandom, // the referee's judgement ("pushing", "ball holding"), called at random

  // fall: the cause
  collision,
  stumble,
  pushed, // knocked over for a turned get-up

  // placement
  illegalPosition, // standing at an illegal position at SET

  // the ambiguity events
  mirrorImage, // mirrorKidnap
  crash,       // restart
  turned       // turnedGetUp; in JSON "turned by <turnDegrees> degrees"
};
TESSERA_ENUM(RefereeDetail, {RefereeDetail::initial, "initial"}, {RefereeDetail::ready, "ready"},
             {RefereeDetail::set, "set"}, {RefereeDetail::playing, "playing"}, {RefereeDetail::finished, "finished"},
             {RefereeDetail::goal, "goal"}, {RefereeDetail::ownGoal, "own goal"},
             {RefereeDetail::sideLine, "side line"}, {RefereeDetail::goalLine, "goal line"},
             {RefereeDetail::leavingTheField, "leaving the field"},
             {RefereeDetail::illegalDefender, "illegal defender"}, {RefereeDetail::illegalRandom, "illegal (random)"},
             {RefereeDetail::collision, "collision"}, {RefereeDetail::stumble, "stumble"},
             {RefereeDetail::pushed, "pushed"}, {RefereeDetail::illegalPosition, "illegal position at SET"},
             {RefereeDetail::mirrorImage, "mirror image"}, {RefereeDetail::crash, "crash"},
             {RefereeDetail::turned, "turned"})

struct RefereeEvent
{
  RefereeEventType type = RefereeEventType::phase;
  double time = 0.0; // s
  double end = -1.0; // s, for penalties and falls (negative: not over yet); else = time
  int robot = -1;    // index into World::robots(), -1: none
  int team = 0;      // the robot's team, or 0
  int number = 0;    // the robot's player number, or 0
  RefereeDetail what = RefereeDetail::initial;
  int credited = 0;       // goals: the team the goal counts for (of an own goal, not the robot's team); else 0
  double touched = -1.0;  // goals and balls out: s when the last toucher touched the ball last, negative: nobody
  bool kicked = false;    // ... and whether by its kick (else by a contact of its body)
  bool deflected = false; // goals: the last touch, a defender's contact, met a ball already on its way in
  int turnDegrees = 0;    // turned get-ups: by how much (degrees, signed), part of `what` in JSON
};
/** What the report shows of `what`: its name, or of a turned get-up "turned by N degrees". */
std::string detailText(const RefereeEvent& event);
// By hand, for the turn inside `what`; otherwise as TESSERA_SERIALIZE would (unknown details are errors).
void to_json(nlohmann::json& j, const RefereeEvent& event);
void from_json(const nlohmann::json& j, RefereeEvent& event);

/**
 * Whether a ball rolling on from `ball` (slowed by `deceleration` m/s^2 along its path)
 * crosses the goal line of `team`'s goal (team 1: at -x) between the posts' inner faces.
 */
bool headingIntoGoal(const BallState& ball, int team, const FieldDimensions& field, float deceleration);

class Referee
{
public:
  /** Referees `world` by its scene's rules; `seed` drives the random penalties and stumbles. */
  Referee(World& world, std::uint32_t seed);
  Referee(World& world, const MatchRules& rules, std::uint32_t seed);

  /** Before World::step(): holds robots that may not walk. */
  void prepareStep();
  /** After World::step(): falls, touches, goals, out balls, penalties, phases. */
  void update();

  GamePhase phase() const { return phase_; }
  bool finished() const { return phase_ == GamePhase::finished; }
  /** What robot `index`'s GameController packet says now. */
  GameState gameState(int index) const;
  bool penalized(int index) const { return robots[static_cast<std::size_t>(index)].penalizedUntil >= 0.0; }
  int score(int team) const { return score_[team - 1]; }
  int ownGoals(int team) const { return ownGoals_[team - 1]; }
  int kickOffTeam() const { return kickOffTeam_; }
  int lastTouch() const { return lastTouch_; }
  const std::vector<RefereeEvent>& events() const { return events_; }
  const MatchRules& rules() const { return rules_; }

  /** Calls a penalty on robot `index` now (takes it off the field); `reason` goes into the event. */
  void penalize(int index, RefereeDetail reason);

  /** Robot pose in its team's field frame <-> global frame (team 2 sees the field turned by pi). */
  static Pose2f toTeam(int team, const Pose2f& global) { return team == 2 ? global.mirrored() : global; }
  /** Whether a robot of `team` may stand at `teamPose` at kick-off (see the definitions above). */
  bool legalKickOffPosition(int team, const Pose2f& teamPose) const;

private:
  struct RobotState
  {
    double penalizedUntil = -1.0;        // s; negative: not penalized
    double settledSince = -1.0;          // s; standing still at a legal position since then (READY)
    int falls = 0;                       // World's fall count last seen
    int openFall = -1, openPenalty = -1; // events still running
    double lastAmbiguity = -1e9;         // s, its last ambiguity event
    int turnFall = -1;                   // the fall event after which it stands up turned
  };

  void setPhase(GamePhase phase);
  void trackFalls();
  void trackTouch();
  bool checkGoal();
  void checkBallOut();
  void callPenalties();
  void returnPenalized();
  void stumble();
  /** Falls robot `index` over as World falls a robot (forwards or backwards); `cause` goes into the event. */
  void knockDown(std::size_t index, RefereeDetail cause);
  void ambiguityEvents();
  void mirrorKidnap(std::size_t index);
  void restart(std::size_t index);
  /** A fall of robot `index` is over: turned if it was a turned get-up's. */
  void getUp(std::size_t index);
  bool allSettled();
  void placeForKickOff();
  void centreBall();
  Pose2f benchPose(int index) const;
  Pose2f sideLinePose(int index) const;
  Pose2f returnPose(int index) const;
  double now() const { return world.time(); }

  World& world;
  MatchRules rules_;
  std::mt19937 random;
  GamePhase phase_ = GamePhase::initial;
  double phaseStart = 0.0;
  int kickOffTeam_ = 1;
  int score_[2] = {0, 0};
  int ownGoals_[2] = {0, 0};
  int lastTouch_ = -1;
  double lastTouchTime = -1.0; // s
  bool lastTouchKicked = false;
  bool lastTouchDeflected = false; // a contact with a ball that was on its way into the toucher's own goal
  BallState ballBeforeStep;        // as prepareStep() found it: what a touch in the step met
  std::vector<RobotState> robots;
  std::vector<RefereeEvent> events_;
};
} // namespace tessera
