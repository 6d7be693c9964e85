// Every scenario's module graph, as shipped in Config/, builds with the modules linked
// into the robot code: no missing provider, no unknown module, no cycle, and every
// module's parameter file loads strictly and validates, for every robot and location.
#include "Framework/Cycle.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
std::vector<std::string> foldersIn(const std::filesystem::path& folder)
{
  std::vector<std::string> names;
  for(const auto& entry : std::filesystem::directory_iterator(folder))
    if(entry.is_directory())
      names.push_back(entry.path().filename().string());
  return names;
}
} // namespace

TEST(ScenarioGraphs, EveryShippedScenarioBuildsAndLoadsItsParameters)
{
  const std::filesystem::path root = TESSERA_SOURCE_DIR "/Config";
  int scenarios = 0;
  for(const auto& entry : std::filesystem::directory_iterator(root / "Scenarios"))
  {
    if(!entry.is_directory())
      continue;
    ++scenarios;
    SCOPED_TRACE(entry.path().string());
    std::vector<std::string> args = {"--config", root.string(), "--scenario", entry.path().filename().string()};
    EXPECT_NO_THROW({ Cycle cycle(Config::fromCommandLine(args)); });
  }
  EXPECT_GE(scenarios, 1);
}

TEST(ScenarioGraphs, EveryShippedRobotLocationAndScenarioValidates)
{
  const std::filesystem::path root = TESSERA_SOURCE_DIR "/Config";
  for(const std::string& robot : foldersIn(root / "Robots"))
    for(const std::string& location : foldersIn(root / "Locations"))
      for(const std::string& scenario : foldersIn(root / "Scenarios"))
      {
        SCOPED_TRACE(robot + ", " + location + ", " + scenario);
        EXPECT_NO_THROW({ Cycle cycle(Config::fromRoot(root, {robot, location, scenario})); });
      }
}
