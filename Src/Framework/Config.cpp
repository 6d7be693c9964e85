#include "Framework/Config.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace tessera
{
namespace
{
/** "line L, column C" of a byte offset into `text` (both 1-based). */
std::string lineAndColumn(const std::string& text, std::size_t byte)
{
  byte = std::min(byte, text.size() + 1); // nlohmann counts the offending character, 1-based
  std::size_t line = 1, column = 1;
  for(std::size_t i = 0; i + 1 < byte; ++i)
  {
    if(text[i] == '\n')
    {
      ++line;
      column = 1;
    }
    else
      ++column;
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

/** The line of the second occurrence of "key" in text: where a duplicate key stands, roughly. */
std::string lineOfDuplicate(const std::string& text, const std::string& key)
{
  const std::string quoted = "\"" + key + "\"";
  std::size_t first = text.find(quoted);
  std::size_t second = first == std::string::npos ? first : text.find(quoted, first + 1);
  if(second == std::string::npos)
    return "";
  std::string result = ":";
  result += std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(second), '\n'));
  return result;
}

const char* kindOf(const nlohmann::json& j)
{
  if(j.is_boolean())
    return "a boolean";
  if(j.is_number_integer() || j.is_number_unsigned())
    return "an integer";
  if(j.is_number())
    return "a number";
  if(j.is_string())
    return "a string";
  if(j.is_array())
    return "an array";
  if(j.is_object())
    return "an object";
  return "null";
}

/** Is `given` acceptable where `defaults` has a value of its kind? An integer is a number. */
bool sameKind(const nlohmann::json& defaults, const nlohmann::json& given)
{
  if(defaults.is_null())
    return true;
  if(defaults.is_number_float())
    return given.is_number();
  if(defaults.is_number())
    return given.is_number_integer() || given.is_number_unsigned();
  return defaults.type() == given.type();
}

void checkStrict(const nlohmann::json& defaults, const nlohmann::json& given, const std::string& origin,
                 const std::string& keyPath)
{
  const std::string where = keyPath.empty() ? "the top level" : "key '" + keyPath + "'";
  if(!sameKind(defaults, given))
    throw ConfigError(origin + ": " + where + " must be " + kindOf(defaults) + ", not " + kindOf(given));
  if(defaults.is_object())
  {
    std::vector<std::string> known;
    for(const auto& [key, value] : defaults.items())
      known.push_back(key);
    for(const auto& [key, value] : given.items())
    {
      const std::string path = keyPath.empty() ? key : keyPath + "." + key;
      if(!defaults.contains(key))
      {
        const std::string guess = closestName(key, known);
        throw ConfigError(origin + ": unknown key '" + path + "'" +
                          (guess.empty() ? std::string() : " (did you mean '" + guess + "'?)"));
      }
      checkStrict(defaults.at(key), value, origin, path);
    }
  }
  else if(defaults.is_array() && !defaults.empty())
  {
    // Elements are checked against the first default element: arrays here are homogeneous.
    for(std::size_t i = 0; i < given.size(); ++i)
      checkStrict(defaults.front(), given.at(i), origin, keyPath + "[" + std::to_string(i) + "]");
  }
}

void mergeInto(nlohmann::json& target, const nlohmann::json& given)
{
  if(target.is_object() && given.is_object())
  {
    for(const auto& [key, value] : given.items())
      mergeInto(target[key], value);
  }
  else
    target = given;
}
} // namespace

nlohmann::json parseJson(const std::string& text, const std::string& origin)
{
  // Duplicate keys would silently keep the last value; in a config that hides mistakes
  // (e.g. two providers for one representation), so they are an error.
  std::vector<std::set<std::string>> keysOfOpenObjects;
  std::string duplicate, lastKey;
  auto noteKeys = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed)
  {
    using Event = nlohmann::json::parse_event_t;
    if(event == Event::object_start)
      keysOfOpenObjects.emplace_back();
    else if(event == Event::object_end && !keysOfOpenObjects.empty())
      keysOfOpenObjects.pop_back();
    else if(event == Event::key && !keysOfOpenObjects.empty())
    {
      lastKey = parsed.get<std::string>();
      if(!keysOfOpenObjects.back().insert(lastKey).second && duplicate.empty())
        duplicate = lastKey;
    }
    return true;
  };
  nlohmann::json result;
  try
  {
    result = nlohmann::json::parse(text, noteKeys, /*allow_exceptions*/ true, /*ignore_comments*/ true);
  }
  catch(const nlohmann::json::parse_error& e)
  {
    std::string what = e.what();
    // nlohmann's message repeats the position; keep only its description.
    if(const std::size_t colon = what.find(": ");
       colon != std::string::npos && what.find("parse error") != std::string::npos)
      what = what.substr(colon + 2);
    throw ConfigError(origin + ":" + lineAndColumn(text, e.byte) + ": malformed JSON: " + what);
  }
  catch(const nlohmann::json::out_of_range& e)
  {
    // A number beyond a double (1e999): nlohmann says neither where nor under which key.
    const std::string what = e.what();
    const std::size_t open = what.find('\''), close = what.rfind('\'');
    const std::string number = open < close ? what.substr(open + 1, close - open - 1) : "";
    const std::size_t at = number.empty() ? std::string::npos : text.find(number);
    throw ConfigError(origin + (at == std::string::npos ? "" : ":" + lineAndColumn(text, at + 1)) +
                      (lastKey.empty() ? "" : ": key '" + lastKey + "'") + ": the number " + number +
                      " is too large for a double");
  }
  if(!duplicate.empty())
    throw ConfigError(origin + lineOfDuplicate(text, duplicate) + ": duplicate key '" + duplicate + "'");
  return result;
}

nlohmann::json readJsonFile(const std::filesystem::path& file)
{
  std::ifstream stream(file, std::ios::binary);
  if(!stream)
    throw ConfigError(file.string() + ": cannot be read");
  std::stringstream text;
  text << stream.rdbuf();
  return parseJson(text.str(), file.string());
}

nlohmann::json mergeStrict(const nlohmann::json& defaults, const nlohmann::json& given, const std::string& origin)
{
  checkStrict(defaults, given, origin, "");
  nlohmann::json merged = defaults;
  mergeInto(merged, given);
  return merged;
}

std::string lowerCamel(std::string name)
{
  if(!name.empty())
    name[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
  return name;
}

std::size_t editDistance(const std::string& a, const std::string& b)
{
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for(std::size_t j = 0; j <= b.size(); ++j)
    previous[j] = j;
  for(std::size_t i = 1; i <= a.size(); ++i)
  {
    current[0] = i;
    for(std::size_t j = 1; j <= b.size(); ++j)
    {
      const std::size_t substitution = previous[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string closestName(const std::string& name, const std::vector<std::string>& candidates)
{
  std::string best;
  std::size_t bestDistance = std::string::npos;
  for(const std::string& candidate : candidates)
    if(const std::size_t d = editDistance(name, candidate); d < bestDistance)
    {
      bestDistance = d;
      best = candidate;
    }
  return best;
}

namespace
{
/**
 * The location a location folder builds on: its location.json, {"base": "Hall2024"}, puts that
 * location's folder right after it on the search path, so that venues on the same field share
 * one fieldDimensions.json. None without the file; an error naming the file and key if it is
 * malformed, names no other location folder, or names one with a base of its own (one level
 * keeps the search path easy to read).
 */
std::optional<std::string> locationBase(const std::filesystem::path& locationFolder)
{
  const std::filesystem::path file = locationFolder / "location.json";
  if(!std::filesystem::exists(file))
    return std::nullopt;
  const nlohmann::json j = readJsonFile(file);
  if(!j.is_object() || j.size() != 1 || !j.contains("base") || !j["base"].is_string())
    throw ConfigError(file.string() + ": expected {\"base\": \"<location>\"} and nothing else");
  const std::string base = j["base"].get<std::string>();
  const std::filesystem::path folder = locationFolder.parent_path() / base;
  if(base.empty() || base == locationFolder.filename().string() || !std::filesystem::is_directory(folder))
    throw ConfigError(file.string() + ": key 'base': no location folder " + folder.string() +
                      " (available: " + folderNames(locationFolder.parent_path()) + ")");
  if(std::filesystem::exists(folder / "location.json"))
    throw ConfigError(file.string() + ": key 'base': " + base + " has a base of its own; one level only");
  return base;
}
} // namespace

Config Config::fromRoot(const std::filesystem::path& root, const ConfigSelection& selection)
{
  if(!std::filesystem::is_directory(root))
    throw ConfigError(root.string() + ": no such configuration directory");
  Config config;
  config.root_ = root;
  config.selection_ = selection;
  const std::filesystem::path location = root / "Locations" / selection.location;
  std::vector<std::filesystem::path> candidates = {root / "Robots" / selection.robot, location};
  if(const std::optional<std::string> base = locationBase(location))
    candidates.push_back(root / "Locations" / *base);
  for(const std::filesystem::path& rest : {root / "Scenarios" / selection.scenario, root / "Robots" / "Default",
                                           root / "Locations" / "Default", root / "Scenarios" / "Default", root})
    candidates.push_back(rest);
  for(const auto& dir : candidates)
    if(std::find(config.searchPath_.begin(), config.searchPath_.end(), dir) == config.searchPath_.end())
      config.searchPath_.push_back(dir);
  return config;
}

ConfigOptions ConfigOptions::take(std::vector<std::string>& args)
{
  ConfigOptions options;
  std::vector<std::string> rest;
  for(std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if(arg == "--config" || arg == "--robot" || arg == "--location" || arg == "--scenario")
    {
      if(i + 1 >= args.size())
        throw ConfigError("command line: " + arg + " needs a value");
      if(arg == "--config")
        options.root = args[++i];
      else
        options.selection[arg.substr(2)] = args[++i];
    }
    else
      rest.push_back(arg);
  }
  args = rest;
  return options;
}

std::string folderNames(const std::filesystem::path& folder)
{
  std::vector<std::string> names;
  if(std::filesystem::is_directory(folder))
    for(const auto& entry : std::filesystem::directory_iterator(folder))
      if(entry.is_directory())
        names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string list;
  for(const std::string& name : names)
    list += (list.empty() ? "" : ", ") + name;
  return list.empty() ? "none" : list;
}

Config Config::fromCommandLine(std::vector<std::string>& args)
{
  return fromOptions(ConfigOptions::take(args));
}

Config Config::fromOptions(const ConfigOptions& options, const std::string& location)
{
  const std::filesystem::path& root = options.root;
  ConfigSelection selection;
  const std::filesystem::path settingsFile = root / "settings.json";
  if(std::filesystem::exists(settingsFile))
  {
    const nlohmann::json defaults = {
        {"robot", selection.robot}, {"location", selection.location}, {"scenario", selection.scenario}};
    const nlohmann::json settings = mergeStrict(defaults, readJsonFile(settingsFile), settingsFile.string());
    selection = {settings["robot"], settings["location"], settings["scenario"]};
  }
  if(!location.empty())
    selection.location = location;
  const std::map<std::string, std::string>& given = options.selection;
  if(given.count("robot"))
    selection.robot = given.at("robot");
  if(given.count("location"))
    selection.location = given.at("location");
  if(given.count("scenario"))
    selection.scenario = given.at("scenario");
  Config config = fromRoot(root, selection);
  for(const auto& [kind, name] : std::map<std::string, std::string>{
          {"Robots", selection.robot}, {"Locations", selection.location}, {"Scenarios", selection.scenario}})
    if(!std::filesystem::is_directory(root / kind / name))
      throw ConfigError((root / kind / name).string() + ": no such " + kind.substr(0, kind.size() - 1) +
                        " configuration (selected in " + settingsFile.string() +
                        ", by a scene or on the command line; available: " + folderNames(root / kind) + ")");
  return config;
}

std::optional<std::filesystem::path> Config::find(const std::string& fileName) const
{
  for(const auto& dir : searchPath_)
    if(std::filesystem::is_regular_file(dir / fileName))
      return dir / fileName;
  return std::nullopt;
}

void Config::setOverride(const std::string& baseName, nlohmann::json value)
{
  overrides[baseName] = std::move(value);
}

void Config::setChanges(const std::string& baseName, nlohmann::json values, const std::string& origin)
{
  changes[baseName] = {std::move(values), origin};
}

nlohmann::json Config::load(const std::string& baseName, const nlohmann::json& defaults, std::string* source) const
{
  nlohmann::json values = loadUnchanged(baseName, defaults, source);
  if(const auto it = changes.find(baseName); it != changes.end())
  {
    // Checked against the defaults' kinds (a file's 5 must not make a change's 0.25 wrong), then merged over the file.
    mergeStrict(defaults, it->second.first, it->second.second);
    mergeInto(values, it->second.first);
    if(source)
      *source += " with " + it->second.second;
  }
  return values;
}

nlohmann::json Config::loadUnchanged(const std::string& baseName, const nlohmann::json& defaults,
                                     std::string* source) const
{
  if(const auto it = overrides.find(baseName); it != overrides.end())
  {
    const std::string origin = "override of " + baseName + ".json";
    if(source)
      *source = origin;
    return mergeStrict(defaults, it->second, origin);
  }
  const auto file = find(baseName + ".json");
  if(!file)
  {
    if(source)
      *source = "defaults of " + baseName + " (no " + baseName + ".json along the search path)";
    return defaults;
  }
  if(source)
    *source = file->string();
  return mergeStrict(defaults, readJsonFile(*file), file->string());
}
} // namespace tessera
