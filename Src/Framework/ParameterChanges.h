// Parameter changes from a command line, for experiments and sweeps without editing files:
//   --set Module.key=value        (repeatable; a nested key as Module.group.key; the value is
//                                   JSON, or a bare word taken as a string: uniform)
//   --set-file FILE.json          {"Module": {"key": value, ...}, ...}; --set wins over it
// They are merged over what the module's file along the search path says, and checked by the
// configuration loader itself (Config::setChanges, mergeStrict): an unknown key or a value of
// the wrong kind is the same error a file would give, naming the option or the file.
#pragma once

#include "Framework/Config.h"
#include "Framework/Module.h"

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
/** One module's changes and where they came from (for errors). */
struct ModuleChanges
{
  nlohmann::json values = nlohmann::json::object(); // as in the module's file
  std::vector<std::string> origins;                 // "--set SelfLocator.x=1", "sweep.json"
  std::string origin() const;                       // the origins, comma-separated
};

/** Every module's changes, by module name (ordered, so that reports list them alike). */
using ParameterChanges = std::map<std::string, ModuleChanges>;

/** Adds `--set` text "Module.key=value" to `changes`; a malformed one is an error naming it. */
void addSetting(ParameterChanges& changes, const std::string& setting);
/** Adds what a --set-file says; errors name the file (and line, for malformed JSON). */
void addSettingsFile(ParameterChanges& changes, const std::filesystem::path& file);
/** The same for a JSON object in memory ({"Module": {...}}); `origin` names it in errors. */
void addSettings(ParameterChanges& changes, const nlohmann::json& settings, const std::string& origin);

/** {"Module": {"key": value}}: what the changes say, e.g. for a report. */
nlohmann::json toJson(const ParameterChanges& changes);

/**
 * Checks the changes against the modules' own parameters without loading any file: an unknown
 * module (with the closest name), a module without parameters, an unknown key or a value of the
 * wrong kind or out of range is a ConfigError naming the option or file.
 */
void checkChanges(const ParameterChanges& changes, const ModuleRegistry& registry = ModuleRegistry::instance());

/** Gives `config` the changes (Config::setChanges), each under its module's config file name. */
void applyChanges(const ParameterChanges& changes, Config& config);
} // namespace tessera
