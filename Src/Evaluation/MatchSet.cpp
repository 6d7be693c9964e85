#include "Evaluation/MatchSet.h"

#include "Framework/AtomicFile.h"
#include "Framework/CommandLine.h"
#include "Framework/Config.h"

namespace tessera
{
std::string Shard::folderName() const
{
  return "shard-" + std::to_string(index) + "-of-" + std::to_string(count);
}

Shard parseShard(const std::string& text)
{
  const std::size_t slash = text.find('/');
  const std::string wanted = "--shard wants I/N with 0 <= I < N (e.g. 0/4), not '" + text + "'";
  if(slash == std::string::npos)
    throw CommandLineError(wanted);
  Shard shard;
  try
  {
    shard.index = toCount("--shard", text.substr(0, slash), 0);
    shard.count = toCount("--shard", text.substr(slash + 1), 1);
  }
  catch(const CommandLineError&)
  {
    throw CommandLineError(wanted);
  }
  if(shard.index >= shard.count)
    throw CommandLineError(wanted);
  return shard;
}

std::vector<PlannedMatch> plannedMatches(const MatchSet& set)
{
  std::vector<PlannedMatch> planned;
  for(const std::string& scenario : set.scenarios)
    for(int k = 0; k < set.matches; ++k)
    {
      PlannedMatch m;
      m.index = planned.size();
      m.scenario = scenario;
      m.seed = set.firstSeed + static_cast<std::uint32_t>(k);
      const std::string name = "match-" + std::to_string(m.seed);
      m.folder = set.compare ? std::filesystem::path(scenario) / name : std::filesystem::path(name);
      planned.push_back(m);
    }
  return planned;
}

MatchSetup matchSetup(const MatchSet& set, const PlannedMatch& match)
{
  MatchSetup setup;
  setup.scene = set.sceneFile;
  setup.configRoot = set.configRoot;
  setup.robot = set.robot;
  setup.location = set.location;
  setup.scenario = match.scenario;
  setup.duration = set.duration;
  setup.ambiguity = set.ambiguity;
  setup.teamNetwork = set.teamNetwork;
  setup.emptyModel = set.emptyModel;
  setup.seed = match.seed;
  setup.playersPerTeam = set.players;
  setup.statistics = set.statistics;
  setup.snapshotTime = set.snapshot;
  return setup;
}

void writeRunFile(const RunFile& run, const std::filesystem::path& folder)
{
  writeFileAtomically(folder / "run.json", nlohmann::json(run).dump(2) + "\n");
}

RunFile readRunFile(const std::filesystem::path& folder)
{
  const std::filesystem::path file = folder / "run.json";
  if(!std::filesystem::exists(file))
    throw ConfigError(file.string() + ": no such file (is " + folder.string() + " a simmatch run's folder?)");
  const nlohmann::json json = readJsonFile(file);
  try
  {
    return json.get<RunFile>();
  }
  catch(const std::exception& e)
  {
    throw ConfigError(file.string() + ": " + e.what());
  }
}

std::string setDifference(const MatchSet& a, const MatchSet& b)
{
  const nlohmann::json x = a, y = b;
  for(const auto& [key, value] : x.items())
    if(!y.contains(key) || y.at(key) != value)
      return "key '" + key + "': " + value.dump() + " against " + (y.contains(key) ? y.at(key).dump() : "nothing");
  return "";
}
} // namespace tessera
