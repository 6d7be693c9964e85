// Every scenario's module graph, as shipped in Config/, builds with the modules linked
// into the robot code: no missing provider, no unknown module, no cycle, and every
// module's parameter file loads strictly.
#include "Framework/Cycle.h"

#include <gtest/gtest.h>

using namespace tessera;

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
