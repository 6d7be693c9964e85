#include "Evaluation/ShardedRun.h"

#include "Evaluation/MatchSetReport.h"
#include "Framework/CpuAllocation.h"
#include "Framework/EffectiveParameters.h"
#include "Framework/ModuleGraph.h"

#include <set>

namespace tessera
{
std::map<std::string, nlohmann::json> scenarioParameters(const MatchSet& set, const ParameterChanges& changes)
{
  std::map<std::string, nlohmann::json> parameters;
  std::set<std::string> used;
  for(const std::string& scenario : set.scenarios)
  {
    Config config = Config::fromRoot(set.configRoot, {set.robot, set.location, scenario});
    applyChanges(changes, config);
    parameters[scenario] = effectiveParameters(config);
    for(const auto& [representation, module] : ModulesConfig::load(config).providers)
      used.insert(module);
  }
  for(const auto& [module, entry] : changes)
    if(!used.count(module))
      throw ConfigError(entry.origin() + ": module '" + module + "' does not run in scenario(s) of this run (see " +
                        "their modules.json)");
  return parameters;
}

void checkResumable(const RunFile& run, const std::filesystem::path& folder)
{
  if(!std::filesystem::exists(folder / "run.json"))
    return;
  const RunFile existing = readRunFile(folder);
  const std::string file = (folder / "run.json").string();
  if(const std::string difference = setDifference(run.set, existing.set); !difference.empty())
    throw ConfigError("--resume: " + file + " is of another match set (" + difference +
                      "); resume with the same options, or use another --out");
  if(existing.shard.index != run.shard.index || existing.shard.count != run.shard.count)
    throw ConfigError("--resume: " + file + " is of shard " + std::to_string(existing.shard.index) + "/" +
                      std::to_string(existing.shard.count));
}

void mergeRuns(const std::vector<std::filesystem::path>& runs, const std::filesystem::path& out, std::ostream& summary)
{
  if(runs.empty())
    throw std::invalid_argument("--merge: name the run folders to merge (e.g. DIR/shard-*)");
  const RunFile first = readRunFile(runs.front());
  for(std::size_t i = 1; i < runs.size(); ++i)
    if(const std::string difference = setDifference(first.set, readRunFile(runs[i]).set); !difference.empty())
      throw ConfigError("--merge: " + (runs[i] / "run.json").string() + " is of another match set than " +
                        (runs.front() / "run.json").string() + " (" + difference + ")");
  const std::vector<CollectedMatch> collected = collectMatches(first.set, runs);
  SetTiming timing;
  timing.jobs = 0; // the runs' own timing.json say how they ran
  timing.threadsPerMatch = 0;
  timing.cores = processCpus();
  writeSetReports(first.set, collected, out, timing, summary);
  writeRunFile({first.set, Shard()}, out);
}
} // namespace tessera
