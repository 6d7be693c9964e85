#include "Framework/EffectiveParameters.h"

#include "Framework/ModuleGraph.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace tessera
{
namespace
{
bool equalValues(const nlohmann::json& a, const nlohmann::json& b)
{
  if(a.is_number() && b.is_number())
  {
    const double x = a.get<double>(), y = b.get<double>();
    return x == y || std::abs(x - y) <= 1e-6 * std::max({1.0, std::abs(x), std::abs(y)});
  }
  if(a.is_array() && b.is_array())
  {
    if(a.size() != b.size())
      return false;
    for(std::size_t i = 0; i < a.size(); ++i)
      if(!equalValues(a[i], b[i]))
        return false;
    return true;
  }
  if(a.is_object() && b.is_object())
    return differences(a, b).empty() && a.size() == b.size();
  return a == b;
}
} // namespace

nlohmann::json differences(const nlohmann::json& defaults, const nlohmann::json& values)
{
  nlohmann::json result = nlohmann::json::object();
  for(const auto& [key, value] : values.items())
  {
    if(!defaults.contains(key))
      result[key] = value;
    else if(value.is_object() && defaults.at(key).is_object())
    {
      nlohmann::json inner = differences(defaults.at(key), value);
      if(!inner.empty())
        result[key] = std::move(inner);
    }
    else if(!equalValues(defaults.at(key), value))
      result[key] = value;
  }
  return result;
}

nlohmann::json effectiveParameters(const Config& config, const ModuleRegistry& registry)
{
  const ModulesConfig modules = ModulesConfig::load(config);
  std::set<std::string> names;
  for(const auto& [representation, module] : modules.providers)
    names.insert(module);
  nlohmann::json result = nlohmann::json::object();
  for(const std::string& name : names)
  {
    if(!registry.contains(name))
      continue; // ModuleGraph::build names it when the match starts
    const std::unique_ptr<Module> module = registry.create(name);
    if(const std::optional<ParameterSlot>& slot = module->parameterSlot())
    {
      nlohmann::json changed = differences(slot->defaults, config.load(lowerCamel(name), slot->defaults));
      if(!changed.empty())
        result[name] = std::move(changed);
    }
  }
  return result;
}
} // namespace tessera
