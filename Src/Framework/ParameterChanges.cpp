#include "Framework/ParameterChanges.h"

#include <cctype>

namespace tessera
{
namespace
{
/** The value of a --set: JSON, or a bare word (a letter first, not true/false/null) as a string. */
nlohmann::json settingValue(const std::string& text, const std::string& origin)
{
  if(text.empty())
    throw ConfigError(origin + ": no value after '='");
  const bool word =
      std::isalpha(static_cast<unsigned char>(text.front())) && text != "true" && text != "false" && text != "null";
  if(word)
  {
    try
    {
      return parseJson(text, origin);
    }
    catch(const ConfigError&)
    {
      return text;
    }
  }
  return parseJson(text, origin);
}

/** Merges `given` into `target`, object by object; a later value wins. */
void mergeObjects(nlohmann::json& target, const nlohmann::json& given)
{
  for(const auto& [key, value] : given.items())
  {
    if(value.is_object() && target.contains(key) && target[key].is_object())
      mergeObjects(target[key], value);
    else
      target[key] = value;
  }
}
} // namespace

std::string ModuleChanges::origin() const
{
  std::string text;
  for(const std::string& o : origins)
    text += (text.empty() ? "" : ", ") + o;
  return text;
}

void addSetting(ParameterChanges& changes, const std::string& setting)
{
  const std::string origin = "--set " + setting;
  const std::size_t equals = setting.find('=');
  const std::size_t dot = setting.find('.');
  if(equals == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= equals)
    throw ConfigError(origin + ": wants Module.key=value, e.g. --set SelfLocator.useOrientationPDF=false");
  const std::string module = setting.substr(0, dot);
  nlohmann::json value = settingValue(setting.substr(equals + 1), origin);
  // Module.group.key nests: {"group": {"key": value}}.
  std::vector<std::string> keys;
  for(std::size_t start = dot + 1; start < equals;)
  {
    const std::size_t end = std::min(setting.find('.', start), equals);
    if(end == start)
      throw ConfigError(origin + ": an empty key between dots");
    keys.push_back(setting.substr(start, end - start));
    start = end + 1;
  }
  for(auto key = keys.rbegin(); key != keys.rend(); ++key)
    value = nlohmann::json{{*key, std::move(value)}};
  ModuleChanges& entry = changes[module];
  mergeObjects(entry.values, value);
  entry.origins.push_back(origin);
}

void addSettings(ParameterChanges& changes, const nlohmann::json& settings, const std::string& origin)
{
  if(!settings.is_object())
    throw ConfigError(origin + ": wants an object {\"Module\": {\"key\": value}}");
  for(const auto& [module, values] : settings.items())
  {
    if(!values.is_object())
      throw ConfigError(origin + ": module '" + module + "' wants an object of its parameters");
    ModuleChanges& entry = changes[module];
    mergeObjects(entry.values, values);
    entry.origins.push_back(origin);
  }
}

void addSettingsFile(ParameterChanges& changes, const std::filesystem::path& file)
{
  addSettings(changes, readJsonFile(file), file.string());
}

nlohmann::json toJson(const ParameterChanges& changes)
{
  nlohmann::json j = nlohmann::json::object();
  for(const auto& [module, entry] : changes)
    j[module] = entry.values;
  return j;
}

void checkChanges(const ParameterChanges& changes, const ModuleRegistry& registry)
{
  for(const auto& [module, entry] : changes)
  {
    if(!registry.contains(module))
    {
      const std::string guess = closestName(module, registry.names());
      throw ConfigError(entry.origin() + ": unknown module '" + module + "'" +
                        (guess.empty() ? std::string() : " (did you mean '" + guess + "'?)"));
    }
    const std::unique_ptr<Module> instance = registry.create(module);
    const std::optional<ParameterSlot>& slot = instance->parameterSlot();
    if(!slot)
      throw ConfigError(entry.origin() + ": module '" + module + "' has no parameters");
    // The loader's own check; then the struct's own conversion (and its range checks).
    const nlohmann::json merged = mergeStrict(slot->defaults, entry.values, entry.origin());
    try
    {
      slot->assign(merged);
    }
    catch(const std::exception& e)
    {
      throw ConfigError(entry.origin() + ": " + e.what());
    }
  }
}

void applyChanges(const ParameterChanges& changes, Config& config)
{
  for(const auto& [module, entry] : changes)
    config.setChanges(lowerCamel(module), entry.values, entry.origin());
}
} // namespace tessera
