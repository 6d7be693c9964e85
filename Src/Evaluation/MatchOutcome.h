// What one match says, as plain data: for each robot, each team and all robots together the
// playing-direction statistics, goals and own goals, and the referee's events. It is what a
// match process writes as match.json (deterministic: same seed, same file) and what the
// reports over matches are made of. Its wall-clock numbers are kept apart (timing.json):
// they differ from run to run.
#pragma once

#include "Evaluation/AmbiguityStatistics.h"
#include "Evaluation/Match.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tessera
{
struct RobotOutcome
{
  int team = 1;
  int number = 1;
  int disturbances = 0; // falls + penalties + placements
  DirectionStatistics statistics;
};
TESSERA_SERIALIZE(RobotOutcome, team, number, disturbances, statistics)

/** A team's or all robots' numbers in one match (statistics: their tracks pooled). */
struct GroupOutcome
{
  int goals = 0;
  int ownGoals = 0;
  int ownGoalsWhileFlipped = 0; // own goals by a robot that believed in the wrong playing direction
  int disturbances = 0;
  DirectionStatistics statistics;
};
TESSERA_SERIALIZE(GroupOutcome, goals, ownGoals, ownGoalsWhileFlipped, disturbances, statistics)

struct TeamOutcome : GroupOutcome
{
  int team = 1;
  int conceded = 0;
};
TESSERA_SERIALIZE(TeamOutcome, team, goals, ownGoals, ownGoalsWhileFlipped, conceded, disturbances, statistics)

/** A match's figures per kind of disturbance (AmbiguityStatistics.h), of matches with ambiguity events on. */
struct AmbiguityOutcome
{
  std::vector<AmbiguityStatistics> teams; // team 1, team 2
  AmbiguityStatistics all;
};
TESSERA_SERIALIZE(AmbiguityOutcome, teams, all)

struct MatchOutcome
{
  std::uint32_t seed = 1;
  std::string scene, scenario, robotConfig, location;
  MatchRules rules;
  double simulatedTime = 0.0;           // s
  std::array<int, 2> score = {0, 0};    // goals credited to team 1, team 2
  std::array<int, 2> ownGoals = {0, 0}; // own goals against team 1, team 2
  std::vector<RobotOutcome> robots;
  std::vector<TeamOutcome> teams; // team 1, team 2
  GroupOutcome all;
  std::vector<RefereeEvent> events;
  AmbiguityOutcome ambiguity; // only if rules.ambiguity.enabled
  // Team messages per team and the network they went over; written only if a robot sent one.
  std::vector<TeamBudgetCount> teamCommunication;
  TeamNetworkParameters teamNetwork;
};
/** Without ambiguity events, neither the rules' ambiguity section nor `ambiguity` is written, and
 * without team messages no `teamCommunication`: such a match's file is what it was before they existed. */
void to_json(nlohmann::json& j, const MatchOutcome& outcome);
/** The rules as JSON, without the ambiguity section if it is off. */
nlohmann::json rulesJson(const MatchRules& rules);
void from_json(const nlohmann::json& j, MatchOutcome& outcome);

/** The outcome of a played match. */
MatchOutcome matchOutcome(const MatchResult& match, const StatisticsParameters& parameters);
/**
 * The statistics say "no data" with NaN, which JSON has not: it is written as null, and
 * nlohmann reads null into no double. Every null of a match's (or report's) JSON is such a NaN.
 */
void nullsToNaN(nlohmann::json& j);
/** match.json read back; throws for a file that cannot be read or parsed. */
MatchOutcome readMatchOutcome(const std::filesystem::path& file);

struct ModuleTiming
{
  std::string module;
  double millisecondsPerFrame = 0.0; // wall time in the robot's thread
};
TESSERA_SERIALIZE(ModuleTiming, module, millisecondsPerFrame)

/** s of wall time, see MatchResult: rendering and cycles summed over the robots. */
struct WallTimeIn
{
  double rendering = 0.0;
  double cycles = 0.0;
  double physicsAndReferee = 0.0;
};
TESSERA_SERIALIZE(WallTimeIn, rendering, cycles, physicsAndReferee)

/** A match's wall-clock numbers (timing.json of its folder). */
struct MatchTiming
{
  std::uint32_t seed = 1;
  std::vector<ModuleTiming> moduleTimes; // in execution order
  double wallTime = 0.0;                 // s
  double simulatedTime = 0.0;            // s
  double realTimeFactor = 0.0;           // simulated s per wall-clock s
  int robots = 0;
  std::int64_t frames = 0;
  double cyclesPerSecond = 0.0;
  double cpuTime = 0.0; // s
  double realTimeFactorPerCpuSecond = 0.0;
  int threads = 1;
  double robotsWallTime = 0.0; // s
  WallTimeIn wallTimeIn;
};
TESSERA_SERIALIZE(MatchTiming, seed, moduleTimes, wallTime, simulatedTime, realTimeFactor, robots, frames,
                  cyclesPerSecond, cpuTime, realTimeFactorPerCpuSecond, threads, robotsWallTime, wallTimeIn)

MatchTiming matchTiming(const MatchResult& match);
/** Mean realTimeFactor of the matches; NaN without matches. */
double meanRealTimeFactor(const std::vector<MatchTiming>& matches);
} // namespace tessera
