// Referee: the ambiguity events (MatchRules::ambiguity, definitions in Referee.h): mirror
// kidnaps, restarts and turned get-ups, all drawn from the referee's seeded generator.
#include "Simulator/Referee.h"

#include "Libs/Math/Angle.h"

#include <cmath>

namespace tessera
{
void Referee::ambiguityEvents()
{
  const AmbiguityRules& a = rules_.ambiguity;
  const double perStep = World::stepSize / 60.0;
  const double kidnap = a.kidnapRate * perStep, restartOrKidnap = kidnap + a.restartRate * perStep;
  const double any = restartOrKidnap + a.turnedGetUpRate * perStep;
  if(!a.enabled || any <= 0.0)
    return;
  for(std::size_t i = 0; i < robots.size(); ++i)
  {
    RobotState& r = robots[i];
    if(r.penalizedUntil >= 0.0 || world.robots()[i].posture != NaoPosture::upright ||
       now() - r.lastAmbiguity < a.minInterval - 1e-9)
      continue;
    // One draw says whether an event happens in this step and which.
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(random);
    if(u >= any)
      continue;
    r.lastAmbiguity = now();
    if(u < kidnap)
      mirrorKidnap(i);
    else if(u < restartOrKidnap)
      restart(i);
    else
    {
      knockDown(i, RefereeDetail::pushed);
      r.turnFall = r.openFall;
    }
  }
}

void Referee::mirrorKidnap(std::size_t index)
{
  const SimulatedNao& robot = world.robots()[index];
  if(lastTouch_ == static_cast<int>(index))
    lastTouch_ = -1;
  world.placeRobot(static_cast<int>(index), robot.pose.mirrored());
  events_.push_back({RefereeEventType::mirrorKidnap, now(), now(), static_cast<int>(index), robot.team, robot.number,
                     RefereeDetail::mirrorImage});
}

void Referee::restart(std::size_t index)
{
  const FieldDimensions& f = world.scene().field;
  const SimulatedNao& robot = world.robots()[index];
  const float x = std::uniform_real_distribution<float>(-f.halfLength(), f.halfLength())(random);
  const float y = std::uniform_real_distribution<float>(-f.halfWidth(), f.halfWidth())(random);
  const float rotation = std::uniform_real_distribution<float>(-pi, pi)(random);
  if(lastTouch_ == static_cast<int>(index))
    lastTouch_ = -1;
  world.placeRobot(static_cast<int>(index), Pose2f(normalizeAngle(rotation), x, y));
  events_.push_back({RefereeEventType::restart, now(), now(), static_cast<int>(index), robot.team, robot.number,
                     RefereeDetail::crash});
}

void Referee::getUp(std::size_t index)
{
  RobotState& r = robots[index];
  if(r.turnFall < 0 || r.turnFall != r.openFall)
    return;
  r.turnFall = -1;
  const AmbiguityRules& a = rules_.ambiguity;
  const float size = std::uniform_real_distribution<float>(a.minTurn, a.maxTurn)(random);
  const float angle = std::uniform_int_distribution<int>(0, 1)(random) == 1 ? size : -size;
  world.turnRobot(static_cast<int>(index), angle);
  const SimulatedNao& robot = world.robots()[index];
  RefereeEvent event{RefereeEventType::turnedGetUp, now(), now(), static_cast<int>(index), robot.team, robot.number,
                     RefereeDetail::turned};
  event.turnDegrees = static_cast<int>(std::lround(angle * 180.f / pi));
  events_.push_back(event);
}
} // namespace tessera
