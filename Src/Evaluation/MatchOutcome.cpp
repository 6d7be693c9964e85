#include "Evaluation/MatchOutcome.h"

#include "Framework/Config.h"

#include <algorithm>
#include <limits>

namespace tessera
{
void nullsToNaN(nlohmann::json& j)
{
  if(j.is_null())
    j = std::numeric_limits<double>::quiet_NaN();
  else if(j.is_structured())
    for(nlohmann::json& value : j)
      nullsToNaN(value);
}

MatchOutcome matchOutcome(const MatchResult& match, const StatisticsParameters& parameters)
{
  MatchOutcome o;
  o.seed = match.seed;
  o.scene = match.scene.name;
  o.scenario = match.scenario;
  o.robotConfig = match.robotConfig;
  o.location = match.location;
  o.rules = match.scene.match;
  o.simulatedTime = match.simulatedTime;
  o.score = {match.score[0], match.score[1]};
  o.ownGoals = {match.ownGoals[0], match.ownGoals[1]};
  o.teamCommunication.assign(match.teamCommunication.begin(), match.teamCommunication.end());
  o.teamNetwork = match.teamNetwork;
  // Own goals by a robot that believed in the wrong playing direction, per team against.
  // (A defender's deflection of a shot on target counts for the attackers but is no own goal.)
  int ownGoalsWhileFlipped[2] = {0, 0};
  for(const RefereeEvent& e : match.events)
    if(e.type == RefereeEventType::goal && e.what == RefereeDetail::ownGoal && e.robot >= 0)
    {
      const MatchRobot& toucher = match.robots[static_cast<std::size_t>(e.robot)];
      if(flippedAt(toucher.track, e.time, parameters.metresPerRadian))
        ++ownGoalsWhileFlipped[toucher.team - 1];
    }
  std::vector<RobotTrack> all, team[2];
  for(const MatchRobot& r : match.robots)
  {
    o.robots.push_back({r.team, r.number, static_cast<int>(r.track.disturbances.size()),
                        computeStatistics(std::span<const RobotTrack>(&r.track, 1), parameters)});
    all.push_back(r.track);
    team[r.team - 1].push_back(r.track);
  }
  for(int t = 1; t <= 2; ++t)
  {
    TeamOutcome entry;
    entry.team = t;
    entry.goals = match.score[t - 1];
    entry.ownGoals = match.ownGoals[t - 1];
    entry.ownGoalsWhileFlipped = ownGoalsWhileFlipped[t - 1];
    entry.conceded = match.score[2 - t];
    for(const RobotTrack& track : team[t - 1])
      entry.disturbances += static_cast<int>(track.disturbances.size());
    entry.statistics = computeStatistics(team[t - 1], parameters);
    o.teams.push_back(entry);
  }
  o.all.goals = match.score[0] + match.score[1];
  o.all.ownGoals = match.ownGoals[0] + match.ownGoals[1];
  o.all.ownGoalsWhileFlipped = ownGoalsWhileFlipped[0] + ownGoalsWhileFlipped[1];
  o.all.disturbances = o.teams[0].disturbances + o.teams[1].disturbances;
  o.all.statistics = computeStatistics(all, parameters);
  o.events = match.events;
  if(o.rules.ambiguity.enabled)
  {
    for(int t = 1; t <= 2; ++t)
      o.ambiguity.teams.push_back(ambiguityStatistics(team[t - 1], o.teams[t - 1].statistics, parameters));
    o.ambiguity.all = ambiguityStatistics(all, o.all.statistics, parameters);
  }
  return o;
}

void to_json(nlohmann::json& j, const MatchOutcome& o)
{
  j = {{"seed", o.seed},
       {"scene", o.scene},
       {"scenario", o.scenario},
       {"robotConfig", o.robotConfig},
       {"location", o.location},
       {"rules", o.rules},
       {"simulatedTime", o.simulatedTime},
       {"score", o.score},
       {"ownGoals", o.ownGoals},
       {"robots", o.robots},
       {"teams", o.teams},
       {"all", o.all},
       {"events", o.events}};
  j["rules"] = rulesJson(o.rules);
  if(o.rules.ambiguity.enabled)
    j["ambiguity"] = o.ambiguity;
  if(std::any_of(o.teamCommunication.begin(), o.teamCommunication.end(),
                 [](const TeamBudgetCount& c) { return c.sent > 0; }))
    j["teamCommunication"] = {{"network", o.teamNetwork}, {"teams", o.teamCommunication}};
}

nlohmann::json rulesJson(const MatchRules& rules)
{
  nlohmann::json j = rules;
  if(!rules.ambiguity.enabled)
    j.erase("ambiguity");
  return j;
}

void from_json(const nlohmann::json& j, MatchOutcome& o)
{
  o = MatchOutcome();
  auto read = [&](const char* key, auto& value)
  {
    if(j.contains(key))
      j.at(key).get_to(value);
  };
  read("seed", o.seed);
  read("scene", o.scene);
  read("scenario", o.scenario);
  read("robotConfig", o.robotConfig);
  read("location", o.location);
  read("rules", o.rules);
  read("simulatedTime", o.simulatedTime);
  read("score", o.score);
  read("ownGoals", o.ownGoals);
  read("robots", o.robots);
  read("teams", o.teams);
  read("all", o.all);
  read("events", o.events);
  read("ambiguity", o.ambiguity);
  if(j.contains("teamCommunication"))
  {
    const nlohmann::json& c = j.at("teamCommunication");
    c.at("network").get_to(o.teamNetwork);
    c.at("teams").get_to(o.teamCommunication);
  }
}

MatchOutcome readMatchOutcome(const std::filesystem::path& file)
{
  nlohmann::json j = readJsonFile(file);
  nullsToNaN(j);
  return j.get<MatchOutcome>();
}

MatchTiming matchTiming(const MatchResult& match)
{
  MatchTiming t;
  t.seed = match.seed;
  for(const Cycle::ModuleTime& m : match.moduleTimes)
    t.moduleTimes.push_back({m.module, m.runs > 0 ? 1e3 * m.seconds / static_cast<double>(m.runs) : 0.0});
  t.wallTime = match.wallTime;
  t.simulatedTime = match.simulatedTime;
  t.realTimeFactor = match.wallTime > 0.0 ? match.simulatedTime / match.wallTime : 0.0;
  t.robots = static_cast<int>(match.robots.size());
  t.frames = match.frames;
  t.cyclesPerSecond = match.wallTime > 0.0 ? static_cast<double>(match.frames) / match.wallTime : 0.0;
  t.cpuTime = match.cpuTime;
  t.realTimeFactorPerCpuSecond = match.cpuTime > 0.0 ? match.simulatedTime / match.cpuTime : 0.0;
  t.threads = match.threads;
  t.robotsWallTime = match.robotsTime;
  t.wallTimeIn = {match.renderTime, match.cycleTime, match.physicsTime};
  return t;
}

double meanRealTimeFactor(const std::vector<MatchTiming>& matches)
{
  if(matches.empty())
    return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for(const MatchTiming& m : matches)
    sum += m.realTimeFactor;
  return sum / static_cast<double>(matches.size());
}
} // namespace tessera
