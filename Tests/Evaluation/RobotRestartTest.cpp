// A restart gives the robot a fresh cycle of the same configuration: nothing of the old
// cycle's state (here a valid RobotPose) is in it, the old cycle is left as it was, the
// SelfLocator starts without a belief and the BackgroundMatcher loads the ring the old one had
// learned, from a file that is gone again afterwards.
#include "Evaluation/RobotRestart.h"

#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"
#include "Representations/Modeling/RobotPose.h"

#include <gtest/gtest.h>

namespace tessera
{
TEST(RobotRestart, AFreshCycleWithTheLearnedRingAndNoBelief)
{
  const Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config", {"Regression", "Lab2012", "Compass"});
  const ModulesConfig modules = ModulesConfig::load(config);
  Cycle old(config, modules);
  old.blackboard().provide<RobotPose>().isValid = true;
  BackgroundModel& ring = old.blackboard().provide<BackgroundModel>();
  ring.rows = 1;
  ring.columns = 2;
  ring.tiles.resize(2);
  ring.tiles[1].timesSeen = 7;
  ring.tiles[1].learned = true;

  const std::filesystem::path file = std::filesystem::temp_directory_path() / "tessera-restart-test-ring.json";
  const std::unique_ptr<Cycle> fresh = restartedCycle(old, modules, file);
  EXPECT_NE(&fresh->blackboard(), &old.blackboard());
  EXPECT_FALSE(fresh->blackboard().get<RobotPose>().isValid);
  EXPECT_TRUE(old.blackboard().get<RobotPose>().isValid);
  EXPECT_EQ(old.blackboard().get<BackgroundModel>().tiles[1].timesSeen, 7);
  EXPECT_EQ(fresh->parameterSources().at("SelfLocator"), "override of selfLocator.json");
  EXPECT_EQ(fresh->parameterSources().at("BackgroundMatcher"), "override of backgroundMatcher.json");
  const BackgroundMatcher* matcher = nullptr;
  for(const ModuleGraph::Node& node : fresh->graph().nodes())
    if(const auto* m = dynamic_cast<const BackgroundMatcher*>(node.module.get()))
      matcher = m;
  ASSERT_NE(matcher, nullptr);
  EXPECT_EQ(matcher->modelFile(), file);
  EXPECT_FALSE(std::filesystem::exists(file));
  // Every other module's parameters come from where the old cycle's came from.
  for(const auto& [module, source] : old.parameterSources())
    if(module != "SelfLocator" && module != "BackgroundMatcher")
      EXPECT_EQ(fresh->parameterSources().at(module), source) << module;
}
} // namespace tessera
