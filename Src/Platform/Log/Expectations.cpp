#include "Platform/Log/Expectations.h"
#include "Framework/Config.h"

#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

namespace tessera
{
namespace
{
void compare(const nlohmann::json& expected, const nlohmann::json& actual, double tolerance, const std::string& path,
             std::size_t limit, std::vector<std::string>& differences)
{
  if(differences.size() >= limit)
    return;
  if(expected.is_number() && actual.is_number())
  {
    const double e = expected.get<double>(), a = actual.get<double>();
    if(!(std::abs(e - a) <= tolerance) && !(std::isnan(e) && std::isnan(a)))
    {
      std::ostringstream out;
      out.precision(9);
      out << path << ": expected " << e << ", got " << a << " (off by " << std::abs(e - a) << ", tolerance "
          << tolerance << ")";
      differences.push_back(out.str());
    }
  }
  else if(expected.type() != actual.type())
    differences.push_back(path + ": expected " + expected.dump().substr(0, 80) + ", got " +
                          actual.dump().substr(0, 80));
  else if(expected.is_array())
  {
    if(expected.size() != actual.size())
      differences.push_back(path + ": expected " + std::to_string(expected.size()) + " elements, got " +
                            std::to_string(actual.size()));
    for(std::size_t i = 0; i < std::min(expected.size(), actual.size()); ++i)
      compare(expected[i], actual[i], tolerance, path + "[" + std::to_string(i) + "]", limit, differences);
  }
  else if(expected.is_object())
  {
    for(const auto& [key, value] : expected.items())
      if(!actual.contains(key))
        differences.push_back(path + "." + key + ": missing");
      else
        compare(value, actual[key], tolerance, path + "." + key, limit, differences);
    for(const auto& [key, value] : actual.items())
      if(!expected.contains(key))
        differences.push_back(path + "." + key + ": not expected");
  }
  else if(expected != actual)
    differences.push_back(path + ": expected " + expected.dump() + ", got " + actual.dump());
}
} // namespace

std::vector<std::string> compareJson(const nlohmann::json& expected, const nlohmann::json& actual, double tolerance,
                                     const std::string& path, std::size_t limit)
{
  std::vector<std::string> differences;
  compare(expected, actual, tolerance, path, limit, differences);
  if(differences.size() > limit)
    differences.resize(limit);
  return differences;
}

Expectations::Expectations(std::vector<std::string> representations, double tolerance, std::string log)
{
  json = {{"log", log},
          {"tolerance", tolerance},
          {"representations", representations},
          {"frames", nlohmann::json::array()}};
}

Expectations Expectations::load(const std::filesystem::path& file)
{
  Expectations expectations;
  expectations.json = readJsonFile(file);
  const nlohmann::json& j = expectations.json;
  if(!j.is_object() || !j.contains("tolerance") || !j["tolerance"].is_number() || !j.contains("representations") ||
     !j["representations"].is_array() || !j.contains("frames") || !j["frames"].is_array())
    throw ConfigError(file.string() + ": not an expectations file (needs tolerance, representations, frames)");
  return expectations;
}

void Expectations::add(std::int64_t frame, const Blackboard& blackboard)
{
  nlohmann::json entry = {{"frame", frame}};
  for(const auto& name : json["representations"])
    entry[name.get<std::string>()] = blackboard.entry(name.get<std::string>()).toJson();
  json["frames"].push_back(std::move(entry));
}

std::vector<std::string> Expectations::check(std::size_t position, std::int64_t frame,
                                             const Blackboard& blackboard) const
{
  const std::string where = "frame " + std::to_string(frame);
  if(position >= json["frames"].size())
    return {where + ": no expectation (the expectations hold " + std::to_string(json["frames"].size()) + " frames)"};
  const nlohmann::json& expected = json["frames"][position];
  if(expected.value("frame", std::int64_t(-1)) != frame)
    return {where + ": the expectation is of frame " + expected.value("frame", nlohmann::json()).dump()};
  std::vector<std::string> differences;
  for(const auto& name : json["representations"])
  {
    const std::string n = name.get<std::string>();
    for(std::string& d : compareJson(expected.value(n, nlohmann::json()), blackboard.entry(n).toJson(),
                                     json["tolerance"].get<double>(), where + ": " + n))
      differences.push_back(std::move(d));
  }
  return differences;
}

void Expectations::save(const std::filesystem::path& file) const
{
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary);
    // One frame a line: a change shows in review as the frames it touches.
    out << "{\n  \"log\": " << json["log"].dump() << ",\n  \"tolerance\": " << json["tolerance"].dump()
        << ",\n  \"representations\": " << json["representations"].dump() << ",\n  \"frames\": [\n";
    for(std::size_t i = 0; i < json["frames"].size(); ++i)
      out << "    " << json["frames"][i].dump() << (i + 1 < json["frames"].size() ? ",\n" : "\n");
    out << "  ]\n}\n";
    if(!out)
      throw std::runtime_error(temporary.string() + ": cannot be written");
  }
  std::filesystem::rename(temporary, file);
}

void ExpectationCheck::check(std::size_t position, std::int64_t frame, const Blackboard& blackboard, std::ostream& out)
{
  for(const std::string& difference : expected.check(position, frame, blackboard))
    if(++differences <= 50)
      out << "DIFFERS " << difference << "\n";
}

bool ExpectationCheck::finish(std::size_t played, std::ostream& out)
{
  if(played != expected.frameCount())
  {
    out << "DIFFERS: replayed " << played << " frames, the expectations hold " << expected.frameCount() << "\n";
    ++differences;
  }
  out << (differences ? "FAILED" : "PASSED") << ": " << played << " frames against " << file << ", " << differences
      << " differences\n";
  return differences == 0;
}
} // namespace tessera
