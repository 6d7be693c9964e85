#include "Evaluation/VenueSuite.h"

#include "Framework/Config.h"

#include <set>

namespace tessera
{
VenueSuite loadSuite(const std::filesystem::path& file)
{
  const nlohmann::json j = readJsonFile(file);
  const auto fail = [&](const std::string& key, const std::string& message)
  { throw ConfigError(file.string() + ": key '" + key + "': " + message); };
  if(!j.is_object())
    throw ConfigError(file.string() + ": expected an object with \"name\" and \"scenes\"");
  for(const auto& [key, value] : j.items())
    if(key != "name" && key != "scenes")
      fail(key, "unknown key (expected \"name\" and \"scenes\")");
  VenueSuite suite;
  if(!j.contains("name") || !j["name"].is_string())
    fail("name", "expected a string");
  suite.name = j["name"].get<std::string>();
  if(!j.contains("scenes") || !j["scenes"].is_array() || j["scenes"].empty())
    fail("scenes", "expected a non-empty array of {\"venue\": ..., \"scene\": ...}");
  std::set<std::string> names;
  for(std::size_t i = 0; i < j["scenes"].size(); ++i)
  {
    const nlohmann::json& s = j["scenes"][i];
    const std::string at = "scenes[" + std::to_string(i) + "]";
    if(!s.is_object() || s.size() != 2 || !s.contains("venue") || !s.contains("scene") || !s["venue"].is_string() ||
       !s["scene"].is_string())
      fail(at, "expected {\"venue\": \"<name>\", \"scene\": \"<file>\"}");
    SuiteVenue v;
    v.venue = s["venue"].get<std::string>();
    v.scene = s["scene"].get<std::string>();
    // A venue names a folder of the evaluation's output: plain letters, digits, '-' and '_'.
    if(v.venue.empty() || v.venue.find_first_not_of(
                              "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") != std::string::npos)
      fail(at + ".venue", "'" + v.venue + "': use letters, digits, '-' and '_' only");
    if(!names.insert(v.venue).second)
      fail(at + ".venue", "'" + v.venue + "' appears twice");
    v.sceneFile = file.parent_path() / v.scene;
    if(!std::filesystem::is_regular_file(v.sceneFile))
      fail(at + ".scene", "no scene file " + v.sceneFile.string());
    suite.venues.push_back(v);
  }
  return suite;
}
} // namespace tessera
