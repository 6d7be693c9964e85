#include "Framework/ModuleGraph.h"
#include "Framework/Cycle.h"
#include "TempConfig.h"
#include "TestModules.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace tessera;
using ::testing::HasSubstr;

namespace
{
std::vector<std::string> order(const ModuleGraph& graph)
{
  std::vector<std::string> names;
  for(const auto& node : graph.nodes())
    names.push_back(node.name);
  return names;
}

/** The message of the ConfigError that building `modules` throws ("" if none). */
std::string buildError(const ModulesConfig& modules)
{
  try
  {
    ModuleGraph::build(modules);
  }
  catch(const ConfigError& e)
  {
    return e.what();
  }
  return "";
}

const ModulesConfig chain = {
    {"SensorData"}, {{"Decision", "TestDecider"}, {"Estimate", "TestEstimator"}, {"Feedback", "TestActuator"}}};
} // namespace

TEST(ModuleGraph, SortsProvidersBeforeTheirRequirers)
{
  // Alphabetically TestActuator < TestDecider < TestEstimator: only the edges can give
  // Estimator -> Decider -> Actuator.
  EXPECT_EQ(order(ModuleGraph::build(chain)),
            (std::vector<std::string>{"TestEstimator", "TestDecider", "TestActuator"}));
}

TEST(ModuleGraph, UsesAddsNoEdge)
{
  // TestDecider USES Feedback from TestActuator, which REQUIRES Decision: a loop through
  // USES only, so it sorts, and the first frame sees the default Feedback.
  Cycle cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config"), chain);
  cycle.blackboard().provide<SensorData>().reading = 1.f;
  cycle.run();
  EXPECT_FLOAT_EQ(cycle.blackboard().get<Decision>().value, 2.f); // 2 * 1 + 0
  EXPECT_FLOAT_EQ(cycle.blackboard().get<Feedback>().value, 1.f);
  cycle.run();
  EXPECT_FLOAT_EQ(cycle.blackboard().get<Decision>().value, 3.f); // 2 * 1 + last frame's 1
}

TEST(ModuleGraph, MissingProviderNamesModuleAndRepresentation)
{
  const std::string error = buildError({{}, {{"Estimate", "TestEstimator"}}});
  EXPECT_THAT(error, HasSubstr("TestEstimator requires SensorData, which nothing provides"));
}

TEST(ModuleGraph, MissingProviderOfUsedRepresentation)
{
  const std::string error = buildError({{"SensorData"}, {{"Estimate", "TestEstimator"}, {"Decision", "TestDecider"}}});
  EXPECT_THAT(error, HasSubstr("TestDecider uses Feedback, which nothing provides"));
}

TEST(ModuleGraph, PlatformAndModuleProvidingOneRepresentationIsTwoProviders)
{
  const std::string error = buildError({{"SensorData", "Estimate"}, {{"Estimate", "TestEstimator"}}});
  EXPECT_THAT(error, HasSubstr("Estimate has two providers: the platform and TestEstimator"));
}

TEST(ModuleGraph, TwoProvidersInOneFileIsAnError)
{
  TempConfig dir;
  const auto file = dir.write("modules.json", R"({
  "platform": ["SensorData"],
  "providers": {
    "Estimate": "TestEstimator",
    "Estimate": "TestTwoOutputs"
  }
})");
  try
  {
    ModulesConfig::load(Config::fromRoot(dir.root));
    FAIL() << "expected an error";
  }
  catch(const ConfigError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr(file.string() + ":5: duplicate key 'Estimate'"));
  }
}

TEST(ModuleGraph, UnknownModuleSuggestsTheClosestName)
{
  const std::string error = buildError({{"SensorData"}, {{"Estimate", "TestEstimatr"}}});
  EXPECT_THAT(error,
              HasSubstr("unknown module TestEstimatr (named as provider of Estimate); did you mean TestEstimator?"));
}

TEST(ModuleGraph, ProviderThatDoesNotProvide)
{
  const std::string error = buildError({{"SensorData"}, {{"Feedback", "TestEstimator"}}});
  EXPECT_THAT(
      error,
      HasSubstr("TestEstimator is named as provider of Feedback but does not provide it (it provides Estimate)"));
}

TEST(ModuleGraph, CycleIsReportedInOrder)
{
  const std::string error =
      buildError({{}, {{"Estimate", "TestLoopyEstimator"}, {"Decision", "TestDecider"}, {"Feedback", "TestActuator"}}});
  // Decider requires Estimate from LoopyEstimator, which requires Feedback from Actuator,
  // which requires Decision from Decider. The walk may start anywhere on the cycle.
  EXPECT_THAT(error, HasSubstr("REQUIRES cycle: "));
  const std::string cycle = error.substr(error.find("cycle: ") + 7);
  const std::vector<std::string> rotations = {
      "TestDecider requires Estimate from TestLoopyEstimator requires Feedback from TestActuator requires Decision "
      "from TestDecider",
      "TestLoopyEstimator requires Feedback from TestActuator requires Decision from TestDecider requires Estimate "
      "from TestLoopyEstimator",
      "TestActuator requires Decision from TestDecider requires Estimate from TestLoopyEstimator requires Feedback "
      "from TestActuator"};
  EXPECT_NE(std::find(rotations.begin(), rotations.end(), cycle), rotations.end()) << cycle;
}

TEST(ModuleGraph, ErrorsNameTheFile)
{
  ModulesConfig modules{{}, {{"Estimate", "TestEstimator"}}, "Config/Scenarios/X/modules.json"};
  EXPECT_THAT(buildError(modules), HasSubstr("Config/Scenarios/X/modules.json:"));
}

TEST(ModuleGraph, UnselectedOutputDoesNotReachTheBlackboard)
{
  // TestTwoOutputs provides Estimate and Decision; selected for Estimate only, its
  // Decision must not overwrite the one TestDecider provides.
  Cycle cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config"),
              {{"SensorData", "Feedback"}, {{"Estimate", "TestTwoOutputs"}, {"Decision", "TestDecider"}}});
  cycle.blackboard().provide<SensorData>().reading = 4.f;
  cycle.run();
  EXPECT_FLOAT_EQ(cycle.blackboard().get<Decision>().value, 4.f);
}

TEST(ModuleGraph, CycleMeasuresEachModulesTimeWhenAsked)
{
  Cycle cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config"),
              {{"SensorData"}, {{"Estimate", "TestEstimator"}, {"Decision", "TestSleeper"}}});
  cycle.run();
  EXPECT_TRUE(cycle.moduleTimes().empty()); // off by default
  cycle.measureModuleTimes(true);
  for(int i = 0; i < 3; ++i)
    cycle.run();
  const std::vector<Cycle::ModuleTime>& times = cycle.moduleTimes();
  ASSERT_EQ(times.size(), 2u);
  EXPECT_EQ(times[0].module, "TestEstimator");
  EXPECT_EQ(times[1].module, "TestSleeper");
  EXPECT_EQ(times[0].runs, 3u);
  EXPECT_EQ(times[1].runs, 3u);
  EXPECT_GE(times[1].seconds, 3 * 0.002); // three sleeps of at least 2 ms each
  EXPECT_GE(times[0].seconds, 0.0);
  cycle.measureModuleTimes(false);
  cycle.run();
  EXPECT_TRUE(cycle.moduleTimes().empty());
}

TEST(ModuleGraph, ModulesJsonKeysAreChecked)
{
  TempConfig dir;
  dir.write("modules.json", R"({"platfrom": [], "providers": {}})");
  try
  {
    ModulesConfig::load(Config::fromRoot(dir.root));
    FAIL() << "expected an error";
  }
  catch(const ConfigError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("unknown key 'platfrom' (did you mean 'platform'?)"));
  }
}

TEST(ModuleGraph, DotShowsRequiresSolidAndUsesDashed)
{
  const std::string dot = ModuleGraph::build(chain).toDot();
  EXPECT_THAT(dot, HasSubstr("\"rep:Estimate\" -> \"TestDecider\";"));
  EXPECT_THAT(dot, HasSubstr("\"rep:Feedback\" -> \"TestDecider\" [style=dashed];"));
  EXPECT_THAT(dot, HasSubstr("\"TestEstimator\" -> \"rep:Estimate\";"));
  EXPECT_THAT(dot, HasSubstr("\"Platform\" -> \"rep:SensorData\";"));
}
