// What a simmatch run plays, written as run.json into its folder: the scene, scenarios, seeds,
// duration, players, rules and parameters that decide the matches' results (nothing about how
// they run), and which shard of them this run plays. A shard I/N plays the matches of the set
// whose index (scenario-major, then seed) is I modulo N, so the N shards are disjoint and
// together are the set. --merge and --resume compare run.json's set, so matches of different
// parameters or code are never mixed.
#pragma once

#include "Evaluation/Match.h"
#include "Evaluation/MatchStatistics.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
struct MatchSet
{
  std::string sceneFile, sceneName;
  std::vector<std::string> scenarios;
  bool compare = false;   // the scenarios' matches in <scenario>/ folders, and compare.json
  float duration = 0.f;   // simulated s of each match
  int players = 0;        // --players: robots a team asked for (0: all)
  int playersPerTeam = 0; // robots a team as played
  bool ambiguity = false;
  TeamNetworkParameters teamNetwork;          // --team-loss, --team-delay
  std::vector<std::array<int, 2>> emptyModel; // --empty-model: (team, number) starting without a learned background
  std::uint32_t firstSeed = 1;
  int matches = 1; // seeds firstSeed .. firstSeed + matches - 1, for each scenario
  std::string configRoot = "Config", robot = "Default", location;
  double snapshot = -1.0;
  StatisticsParameters statistics;
  nlohmann::json changes = nlohmann::json::object(); // --set / --set-file, by module
  std::map<std::string, nlohmann::json> parameters;  // scenario -> effective non-defaults
  std::string revision;                              // the code's (App.h)
};
TESSERA_SERIALIZE(MatchSet, sceneFile, sceneName, scenarios, compare, duration, players, playersPerTeam, ambiguity,
                  teamNetwork, emptyModel, firstSeed, matches, configRoot, robot, location, snapshot, statistics,
                  changes, parameters, revision)

/** Which part of a set a run plays. */
struct Shard
{
  int index = 0, count = 1;

  /** Is the match with this index (plannedMatches) in the shard? */
  bool has(std::size_t matchIndex) const
  {
    return static_cast<int>(matchIndex % static_cast<std::size_t>(count)) == index;
  }
  /** "shard-I-of-N": the folder a shard writes into, below the run's --out. */
  std::string folderName() const;
};
TESSERA_SERIALIZE(Shard, index, count)

/** "I/N" with 0 <= I < N; anything else is an error naming --shard. */
Shard parseShard(const std::string& text);

/** A match of the set. */
struct PlannedMatch
{
  std::size_t index = 0; // in the set
  std::string scenario;
  std::uint32_t seed = 1;
  std::filesystem::path folder; // relative to a run's folder: match-<seed>, or <scenario>/match-<seed>
};

/** Every match of the set, in index order (scenario by scenario, each in seed order). */
std::vector<PlannedMatch> plannedMatches(const MatchSet& set);

/** How to play `match` of `set` (its threads and parameter changes are the caller's to give). */
MatchSetup matchSetup(const MatchSet& set, const PlannedMatch& match);

/** run.json of a run's folder. */
struct RunFile
{
  MatchSet set;
  Shard shard;
};
TESSERA_SERIALIZE(RunFile, set, shard)

/** Writes `folder`/run.json atomically (a temporary file renamed over it). */
void writeRunFile(const RunFile& run, const std::filesystem::path& folder);
/** Reads `folder`/run.json; a missing or malformed one is an error naming it. */
RunFile readRunFile(const std::filesystem::path& folder);

/** "" if the sets are the same, else what differs first ("key 'duration': 20 here, 10 in there"). */
std::string setDifference(const MatchSet& a, const MatchSet& b);
} // namespace tessera
