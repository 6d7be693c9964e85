#include "Framework/Cycle.h"

#include <algorithm>
#include <stdexcept>

namespace tessera
{
Cycle::Cycle(Config config) : Cycle(config, ModulesConfig::load(config)) {}

Cycle::Cycle(Config config, const ModulesConfig& modules)
    : config_(std::move(config)), graph_(ModuleGraph::build(modules))
{
  for(ModuleGraph::Node& node : graph_.nodes())
  {
    Module& module = *node.module;
    for(const Dependency& dependency : module.dependencies())
    {
      const bool selected =
          std::find(node.provides.begin(), node.provides.end(), dependency.type.name) != node.provides.end();
      if(dependency.kind == DependencyKind::provides && !selected)
      {
        unselectedOutputs.push_back(dependency.type.make());
        dependency.bind(*unselectedOutputs.back());
      }
      else
        dependency.bind(blackboard_.add(dependency.type));
    }
    module.config_ = &config_;
    if(const auto& slot = module.parameterSlot())
    {
      std::string source;
      const nlohmann::json values = config_.load(lowerCamel(node.name), slot->defaults, &source);
      try
      {
        slot->assign(values);
      }
      catch(const std::exception& e)
      {
        throw ConfigError(source + ": " + e.what());
      }
      parameterSources_[node.name] = source;
    }
  }
  for(ModuleGraph::Node& node : graph_.nodes())
  {
    try
    {
      node.module->initialize();
    }
    catch(const ConfigError&)
    {
      throw;
    }
    catch(const std::exception& e)
    {
      throw std::runtime_error(node.name + ".initialize(): " + e.what());
    }
  }
}

void Cycle::run()
{
  for(ModuleGraph::Node& node : graph_.nodes())
  {
    try
    {
      node.module->update();
    }
    catch(const std::exception& e)
    {
      throw std::runtime_error(node.name + ".update(): " + e.what());
    }
  }
}
} // namespace tessera
