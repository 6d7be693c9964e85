#include "Simulator/SimulatedGameController.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
namespace
{
gc::State stateOf(GamePhase phase)
{
  switch(phase)
  {
  case GamePhase::ready:
    return gc::State::ready;
  case GamePhase::set:
    return gc::State::set;
  case GamePhase::playing:
    return gc::State::playing;
  case GamePhase::finished:
    return gc::State::finished;
  default:
    return gc::State::initial;
  }
}

gc::Penalty penaltyOf(RefereeDetail reason)
{
  if(reason == RefereeDetail::leavingTheField)
    return gc::Penalty::leavingTheField;
  if(reason == RefereeDetail::illegalDefender)
    return gc::Penalty::illegalPosition;
  return gc::Penalty::playerPushing; // the random calls: the referee's judgement
}

// The GameController rounds its clocks up to whole seconds.
int secondsUp(double seconds, int most)
{
  return std::clamp(static_cast<int>(std::ceil(seconds - 1e-9)), 0, most);
}
} // namespace

SimulatedGameController::SimulatedGameController(const Referee& referee, const World& world)
    : referee(referee), world(world)
{
  const int budget = static_cast<int>(std::ceil(referee.rules().duration));
  for(int team = 1; team <= 2; ++team)
  {
    TeamBudgetCount& c = count(team);
    c.team = team;
    c.budget = c.left = budget;
  }
}

gc::GameControlData SimulatedGameController::data() const
{
  const double now = world.time();
  const MatchRules& rules = referee.rules();
  gc::GameControlData d;
  d.packetNumber = packetNumber;
  int players = 1;
  for(int team = 1; team <= 2; ++team)
    players =
        std::max<int>(players, static_cast<int>(std::count_if(world.robots().begin(), world.robots().end(),
                                                              [&](const SimulatedNao& r) { return r.team == team; })));
  d.playersPerTeam = static_cast<std::uint8_t>(std::min(players, gc::maxPlayers));
  d.state = stateOf(referee.phase());
  d.firstHalf = false;
  d.kickingTeam = static_cast<std::uint8_t>(referee.kickOffTeam());
  d.secsRemaining = static_cast<std::int16_t>(secondsUp(rules.duration - now, 3600));
  double phaseSince = 0.0;
  for(const RefereeEvent& e : referee.events())
    if(e.type == RefereeEventType::phase)
      phaseSince = e.time;
  if(referee.phase() == GamePhase::ready)
    d.secondaryTime = static_cast<std::int16_t>(secondsUp(rules.readyTime - (now - phaseSince), 3600));
  else if(referee.phase() == GamePhase::set)
    d.secondaryTime = static_cast<std::int16_t>(secondsUp(rules.setTime - (now - phaseSince), 3600));
  for(int team = 1; team <= 2; ++team)
  {
    gc::TeamInfo& t = d.teams[static_cast<std::size_t>(team - 1)];
    t.teamNumber = static_cast<std::uint8_t>(team);
    t.fieldPlayerColour = t.goalkeeperColour = static_cast<std::uint8_t>(team == 1 ? 0 : 1); // blue, red
    t.goalkeeper = 1;
    t.score = static_cast<std::uint8_t>(std::clamp(referee.score(team), 0, 255));
    t.messageBudget = static_cast<std::uint16_t>(std::max(0, count(team).left));
    for(gc::RobotInfo& player : t.players) // those the match has are set below
      player.penalty = gc::Penalty::substitute;
  }
  for(std::size_t i = 0; i < world.robots().size(); ++i)
  {
    const SimulatedNao& robot = world.robots()[i];
    if(robot.number < 1 || robot.number > gc::maxPlayers)
      continue;
    gc::RobotInfo& info =
        d.teams[static_cast<std::size_t>(robot.team - 1)].players[static_cast<std::size_t>(robot.number - 1)];
    info = gc::RobotInfo{};
    if(!referee.penalized(static_cast<int>(i)))
      continue;
    // The penalty still running: the robot's latest penalty event.
    for(auto e = referee.events().rbegin(); e != referee.events().rend(); ++e)
      if(e->type == RefereeEventType::penalty && e->robot == static_cast<int>(i))
      {
        info.penalty = penaltyOf(e->what);
        info.secsTillUnpenalised =
            static_cast<std::uint8_t>(secondsUp(e->time + rules.penalties.removalTime - now, 255));
        break;
      }
    if(info.penalty == gc::Penalty::none)
      info.penalty = gc::Penalty::manual;
  }
  return d;
}

std::vector<std::uint8_t> SimulatedGameController::packet()
{
  std::vector<std::uint8_t> bytes = gc::encode(data());
  ++packetNumber;
  return bytes;
}

void SimulatedGameController::teamMessageSent(int team, std::size_t bytes)
{
  TeamBudgetCount& c = count(team);
  ++c.sent;
  c.largest = std::max(c.largest, static_cast<int>(bytes));
  if(bytes > gc::teamMessageMaxSize)
    ++c.oversize;
  if(c.left > 0)
    --c.left;
  else
    ++c.overBudget;
}
} // namespace tessera
