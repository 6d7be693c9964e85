#include "Platform/Log/LogReplay.h"
#include "Platform/Log/Logger.h"

#include <algorithm>

namespace tessera
{
namespace
{
bool contains(const std::vector<std::string>& list, const std::string& item)
{
  return std::find(list.begin(), list.end(), item) != list.end();
}
} // namespace

ModulesConfig feedFromLog(ModulesConfig modules, const std::vector<std::string>& logged,
                          const std::vector<std::string>& feed, const std::string& logName)
{
  for(const std::string& platform : modules.platform)
    if(!contains(logged, platform))
      throw LogError(logName + ": does not hold " + platform + ", which the platform provides in " + modules.source +
                     "; replay it in a scenario whose platform it holds (--scenario), e.g. Replay: the compass"
                     " on the logged images and pose");
  for(const std::string& name : feed)
  {
    std::vector<std::string> representations;
    if(modules.providers.count(name))
      representations = {name};
    for(const auto& [representation, module] : modules.providers)
      if(module == name)
        representations.push_back(representation);
    if(representations.empty())
    {
      std::vector<std::string> candidates;
      for(const auto& [representation, module] : modules.providers)
      {
        candidates.push_back(representation);
        candidates.push_back(module);
      }
      throw LogError("--feed " + name + ": neither a module nor a representation of " + modules.source +
                     " (did you mean " + closestName(name, candidates) + "?)");
    }
    for(const std::string& representation : representations)
    {
      if(!contains(logged, representation))
        throw LogError(logName + ": does not hold " + representation + ", so it cannot replace " + name);
      modules.providers.erase(representation);
      modules.platform.push_back(representation);
    }
  }
  modules.source += " (with " + logName + " as the platform)";
  return modules;
}

Config replayConfig(const LogHeader& header, const std::vector<std::string>& options, std::string* note)
{
  const auto configWith = [&](const std::string& scenario)
  {
    std::vector<std::string> selection;
    for(const char* key : {"robot", "location", "scenario"})
      if(header.settings.contains(key) && header.settings[key].is_string())
        selection.insert(selection.end(), {std::string("--") + key, header.settings[key].get<std::string>()});
    if(!scenario.empty())
      selection.insert(selection.end(), {"--scenario", scenario});
    selection.insert(selection.end(), options.begin(), options.end());
    return Config::fromCommandLine(selection);
  };
  Config config = configWith("");
  const bool scenarioGiven = std::find(options.begin(), options.end(), "--scenario") != options.end();
  const nlohmann::json& fallback = header.settings.value("replayScenario", nlohmann::json());
  if(scenarioGiven || !fallback.is_string() || fallback.get<std::string>() == config.selection().scenario)
    return config;
  for(const std::string& platform : ModulesConfig::load(config).platform)
    if(!contains(header.representations, platform))
    {
      if(note)
        *note = "the log does not hold " + platform + ", which scenario " + config.selection().scenario +
                " (recorded in) takes from its platform; replaying in scenario " + fallback.get<std::string>() +
                ", as the log's header says";
      return configWith(fallback);
    }
  return config;
}

LogReplay::LogReplay(const std::filesystem::path& log, Config config, const std::vector<std::string>& feed)
    : reader(log)
{
  const ModulesConfig modules =
      feedFromLog(ModulesConfig::load(config), reader.header().representations, feed, log.string());
  cycle_ = std::make_unique<Cycle>(std::move(config), modules);
  // What no module reads has no type on the blackboard and is not needed: it is not fed.
  for(const std::string& name : modules.platform)
    if(cycle_->blackboard().contains(name))
      fed_.push_back(name);
    else
      unread_.push_back(name);
}

void LogReplay::seek(std::size_t index)
{
  if(index > reader.frameCount())
    throw LogError("seek to frame " + std::to_string(index) + ": the log has " + std::to_string(reader.frameCount()));
  next = index;
}

bool LogReplay::step()
{
  if(next >= reader.frameCount())
    return false;
  current = reader.frame(next++);
  applyLogFrame(current, fed_, cycle_->blackboard(), "log");
  cycle_->run();
  return true;
}
} // namespace tessera
