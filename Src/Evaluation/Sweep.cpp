#include "Evaluation/Sweep.h"

#include "Evaluation/MatchReport.h"
#include "Framework/AtomicFile.h"
#include "Framework/Config.h"
#include "Framework/ParameterChanges.h"
#include "Framework/Representation.h"

namespace tessera
{
TESSERA_SERIALIZE(SweepDescription, name, parameters, scenes, scenarios, firstSeed, seeds, duration, players, ambiguity,
                  metric, better, matchesPerTask, cpusPerTask, sbatch)
TESSERA_SERIALIZE(SweepPoint, index, setting, scene, folder, arguments)
TESSERA_SERIALIZE(SweepTask, point, shard, shards)
TESSERA_SERIALIZE(SweepPlan, sweep, out, points, tasks)

namespace
{
void require(bool ok, const std::string& origin, const std::string& key, const std::string& what)
{
  if(!ok)
    throw ConfigError(origin + ": key '" + key + "' " + what);
}

/** "--set" text of one parameter's value: Module.key=<JSON>. */
std::string setting(const std::string& name, const nlohmann::json& value)
{
  return name + "=" + value.dump();
}
} // namespace

void SweepDescription::validate(const std::string& origin) const
{
  require(!name.empty() && name.find('/') == std::string::npos, origin, "name", "must be a non-empty name without '/'");
  require(parameters.is_object(), origin, "parameters", "must be an object of \"Module.key\": [values]");
  for(const auto& [key, values] : parameters.items())
  {
    require(key.find('.') != std::string::npos, origin, "parameters." + key, "must be named Module.key");
    require(values.is_array() && !values.empty(), origin, "parameters." + key, "must be a non-empty array of values");
  }
  require(!scenes.empty(), origin, "scenes", "must name at least one scene");
  require(!scenarios.empty(), origin, "scenarios", "must name at least one scenario");
  require(seeds >= 1, origin, "seeds", "must be at least 1");
  require(duration > 0.f && duration <= 3600.f, origin, "duration", "must be in (0, 3600] s");
  require(players >= 0, origin, "players", "must be at least 0 (0: all)");
  require(better == "higher" || better == "lower", origin, "better", "must be \"higher\" or \"lower\"");
  require(matchesPerTask >= 1, origin, "matchesPerTask", "must be at least 1");
  require(cpusPerTask >= 1, origin, "cpusPerTask", "must be at least 1");
  const std::size_t dot = metric.find('.');
  bool known = false;
  std::vector<std::string> names;
  for(const SummaryGroup& g : summaryGroups())
    for(const Headline& h : headlines())
    {
      names.push_back(std::string(g.key) + "." + h.key);
      known = known || names.back() == metric;
    }
  require(dot != std::string::npos && known, origin, "metric",
          "must be <group>.<headline> of report.json's summary, e.g. all.correctShare (did you mean '" +
              closestName(metric, names) + "'?)");
}

SweepDescription readSweep(const std::filesystem::path& file)
{
  const nlohmann::json given = readJsonFile(file);
  nlohmann::json defaults = SweepDescription();
  // "parameters" is keyed by the sweep's own names: checked by validate() and planSweep(), not against the defaults.
  nlohmann::json parameters = given.is_object() && given.contains("parameters") ? given.at("parameters") : nullptr;
  nlohmann::json rest = given;
  if(rest.is_object())
    rest.erase("parameters");
  nlohmann::json merged = mergeStrict(defaults, rest, file.string());
  if(!parameters.is_null())
    merged["parameters"] = parameters;
  SweepDescription sweep;
  try
  {
    sweep = merged.get<SweepDescription>();
  }
  catch(const std::exception& e)
  {
    throw ConfigError(file.string() + ": " + e.what());
  }
  sweep.validate(file.string());
  return sweep;
}

SweepPlan planSweep(const SweepDescription& sweep, const std::filesystem::path& out)
{
  SweepPlan plan;
  plan.sweep = sweep;
  plan.out = out;
  // The grid: every combination of the parameters' values, the last parameter fastest.
  std::vector<std::map<std::string, nlohmann::json>> settings = {{}};
  for(const auto& [name, values] : sweep.parameters.items())
  {
    std::vector<std::map<std::string, nlohmann::json>> next;
    for(const auto& s : settings)
      for(const nlohmann::json& value : values)
      {
        auto grown = s;
        grown[name] = value;
        next.push_back(grown);
      }
    settings = next;
  }
  const int perPoint = sweep.seeds * static_cast<int>(sweep.scenarios.size());
  const int shards = (perPoint + sweep.matchesPerTask - 1) / sweep.matchesPerTask;
  for(const auto& s : settings)
  {
    ParameterChanges changes;
    for(const auto& [name, value] : s)
      addSetting(changes, setting(name, value));
    checkChanges(changes); // a bad value fails the plan, not a task on the cluster
    for(const std::string& scene : sweep.scenes)
    {
      SweepPoint point;
      point.index = static_cast<int>(plan.points.size());
      point.setting = s;
      point.scene = scene;
      point.folder = out / "points" / std::to_string(point.index);
      std::vector<std::string>& a = point.arguments;
      a = {"--scene",    scene,
           "--duration", nlohmann::json(sweep.duration).dump(),
           "--seed",     std::to_string(sweep.firstSeed),
           "--matches",  std::to_string(sweep.seeds)};
      if(sweep.players > 0)
        a.insert(a.end(), {"--players", std::to_string(sweep.players)});
      if(sweep.ambiguity)
        a.push_back("--ambiguity");
      if(sweep.scenarios.size() == 1)
        a.insert(a.end(), {"--scenario", sweep.scenarios.front()});
      else
      {
        std::string list;
        for(const std::string& scenario : sweep.scenarios)
          list += (list.empty() ? "" : ",") + scenario;
        a.insert(a.end(), {"--compare", list});
      }
      for(const auto& [name, value] : s)
        a.insert(a.end(), {"--set", setting(name, value)});
      for(int shard = 0; shard < shards; ++shard)
        plan.tasks.push_back({point.index, shard, shards});
      plan.points.push_back(point);
    }
  }
  return plan;
}

std::vector<std::string> taskArguments(const SweepPlan& plan, int task)
{
  if(task < 0 || task >= static_cast<int>(plan.tasks.size()))
    throw std::invalid_argument("task " + std::to_string(task) + ": the plan has tasks 0 to " +
                                std::to_string(static_cast<int>(plan.tasks.size()) - 1));
  const SweepTask& t = plan.tasks[static_cast<std::size_t>(task)];
  const SweepPoint& point = plan.points[static_cast<std::size_t>(t.point)];
  std::vector<std::string> a = point.arguments;
  // --resume: a task the scheduler runs again (requeued, or the array resubmitted) keeps what it has done.
  a.insert(a.end(), {"--shard", std::to_string(t.shard) + "/" + std::to_string(t.shards), "--out",
                     point.folder.string(), "--resume"});
  return a;
}

void writePlan(const SweepPlan& plan)
{
  writeFileAtomically(plan.out / "plan.json", nlohmann::json(plan).dump(2) + "\n");
}

SweepPlan readPlan(const std::filesystem::path& out)
{
  const std::filesystem::path file = out / "plan.json";
  if(!std::filesystem::exists(file))
    throw ConfigError(file.string() + ": no such file (make it with simsweep plan SWEEP.json --out " + out.string() +
                      ")");
  try
  {
    return readJsonFile(file).get<SweepPlan>();
  }
  catch(const ConfigError&)
  {
    throw;
  }
  catch(const std::exception& e)
  {
    throw ConfigError(file.string() + ": " + e.what());
  }
}
} // namespace tessera
