// Where configuration comes from: the search path of DESIGN.md (first hit wins),
//   Robots/<robot>/, Locations/<location>/, Scenarios/<scenario>/,
//   Robots/Default/, Locations/Default/, Scenarios/Default/, then Config/ itself,
// JSON files with comments, and strict loading of a struct from one of them: a malformed
// file is an error with file and line; an unknown key, a value of the wrong type or one
// its struct's validate() rejects is an error with file and key. In-memory overrides
// (tests, experiments) come before all files.
#pragma once

#include "Framework/ConfigError.h"
#include "Framework/Validation.h"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tessera
{
/** Which robot, location and scenario the configuration is for (`Config/settings.json`). */
struct ConfigSelection
{
  std::string robot = "Default";
  std::string location = "Default";
  std::string scenario = "Default";
};

/** The configuration options of a command line: --config DIR, --robot R, --location L, --scenario S. */
struct ConfigOptions
{
  std::filesystem::path root = "Config";
  std::map<std::string, std::string> selection; // "robot", "location", "scenario": those given

  /** Takes the options out of `args`, leaving the rest for the app; one without its value is an error. */
  static ConfigOptions take(std::vector<std::string>& args);
};

/** The names of the folders in `folder`, comma-separated ("none" if there are none), for errors. */
std::string folderNames(const std::filesystem::path& folder);

/** Reads a JSON file that may contain comments; duplicate keys are an error too. */
nlohmann::json readJsonFile(const std::filesystem::path& file);
/** The same for text already in memory; `origin` names it in errors. */
nlohmann::json parseJson(const std::string& text, const std::string& origin);

/**
 * `defaults` with `given` merged over it, after checking that every key of `given` exists
 * in `defaults` with a value of the same kind. `origin` (a file) is named in errors.
 */
nlohmann::json mergeStrict(const nlohmann::json& defaults, const nlohmann::json& given, const std::string& origin);

/** "TileProjector" -> "tileProjector": the config file name of a module or representation. */
std::string lowerCamel(std::string name);

/** Levenshtein distance, for "did you mean" in errors. */
std::size_t editDistance(const std::string& a, const std::string& b);
/** The candidate closest to `name`, or "" if there are none. */
std::string closestName(const std::string& name, const std::vector<std::string>& candidates);

class Config
{
public:
  /** The configuration below `root` for the given selection. */
  static Config fromRoot(const std::filesystem::path& root, const ConfigSelection& selection = {});

  /**
   * The configuration named by `<root>/settings.json`, where `args` may override root and
   * selection with --config DIR, --robot R, --location L, --scenario S. Those options are
   * removed from `args`; the rest is left for the app. The root defaults to ./Config.
   */
  static Config fromCommandLine(std::vector<std::string>& args);
  /**
   * The configuration that options taken from a command line name over `<root>/settings.json`'s
   * selection. A non-empty `location` (e.g. the one a scene names) replaces settings.json's;
   * a --location among the options still wins.
   */
  static Config fromOptions(const ConfigOptions& options, const std::string& location = {});

  const std::filesystem::path& root() const { return root_; }
  const ConfigSelection& selection() const { return selection_; }
  const std::vector<std::filesystem::path>& searchPath() const { return searchPath_; }

  /** The first file of that name along the search path. */
  std::optional<std::filesystem::path> find(const std::string& fileName) const;

  /** Replaces what `<baseName>.json` would say (merged over the defaults like a file). */
  void setOverride(const std::string& baseName, nlohmann::json value);

  /**
   * Changes to `<baseName>.json` (e.g. simmatch --set): merged over what its file or override
   * says, strictly like a file, with `origin` named in errors. They outlast setOverride, so a
   * restarted robot keeps them.
   */
  void setChanges(const std::string& baseName, nlohmann::json changes, const std::string& origin);

  /**
   * Loads `<baseName>.json` (or its override) strictly over `defaults`. Returns the defaults
   * when there is no such file; `source`, if given, says where the values came from.
   */
  nlohmann::json load(const std::string& baseName, const nlohmann::json& defaults, std::string* source = nullptr) const;

  /**
   * Loads `<baseName>.json` into `value`, whose current contents are the defaults, and
   * validates it (T::validate(), see Validation.h): a bad value names the file and the key.
   */
  template <Validated T> void loadInto(const std::string& baseName, T& value, std::string* source = nullptr) const
  {
    std::string origin;
    const nlohmann::json merged = load(baseName, nlohmann::json(value), &origin);
    try
    {
      T loaded = merged.get<T>();
      validateValue(loaded);
      value = std::move(loaded);
    }
    catch(const std::exception& e)
    {
      throw ConfigError(origin + ": " + e.what());
    }
    if(source)
      *source = origin;
  }

private:
  nlohmann::json loadUnchanged(const std::string& baseName, const nlohmann::json& defaults, std::string* source) const;

  std::filesystem::path root_;
  ConfigSelection selection_;
  std::vector<std::filesystem::path> searchPath_;
  std::map<std::string, nlohmann::json> overrides;
  std::map<std::string, std::pair<nlohmann::json, std::string>> changes; // baseName -> (changes, origin)
};
} // namespace tessera
