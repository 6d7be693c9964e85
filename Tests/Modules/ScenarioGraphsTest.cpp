// Every scenario's module graph, as shipped in Config/, builds with the modules linked
// into the robot code: no missing provider, no unknown module, no cycle, and every
// module's parameter file loads strictly and validates, for every robot, location and
// scenario. Default is the whole robot on what a platform
// delivers; Compass and NoCompass are Default but for the SelfLocator's parameters; TeamOnly
// and CompassTeam are Default but for parameters that give the teammates a say; Oracle and
// Replay are the compass alone, on the pose from ground truth and from a log.
#include "Framework/Cycle.h"
#include "Modules/Communication/TeamMessageSender/TeamMessageSender.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"
#include "Modules/Modeling/SelfLocator/SelfLocator.h"
#include "Modules/Modeling/TeamSideEvidenceProvider/TeamSideEvidenceProvider.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace tessera;

namespace
{
const std::filesystem::path root = TESSERA_SOURCE_DIR "/Config";

Config scenario(const std::string& name)
{
  return Config::fromRoot(root, {"Default", "Default", name});
}

std::set<std::string> set(const std::vector<std::string>& names)
{
  return {names.begin(), names.end()};
}

/** The modules of a scenario's graph in the order they run. */
std::vector<std::string> executionOrder(const std::string& name)
{
  const Cycle cycle(scenario(name));
  std::vector<std::string> order;
  for(const ModuleGraph::Node& node : cycle.graph().nodes())
    order.push_back(node.name);
  return order;
}

std::size_t positionOf(const std::vector<std::string>& order, const std::string& module)
{
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), module) - order.begin());
}

std::vector<std::string> foldersIn(const std::filesystem::path& folder)
{
  std::vector<std::string> names;
  for(const auto& entry : std::filesystem::directory_iterator(folder))
    if(entry.is_directory())
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/** `providers` without the entries for `representations`. */
std::map<std::string, std::string> without(std::map<std::string, std::string> providers,
                                           const std::vector<std::string>& representations)
{
  for(const std::string& representation : representations)
    providers.erase(representation);
  return providers;
}
} // namespace

TEST(ScenarioGraphs, EveryShippedScenarioBuildsAndLoadsItsParameters)
{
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
  EXPECT_GE(scenarios, 5);
}

TEST(ScenarioGraphs, EveryShippedRobotLocationAndScenarioValidates)
{
  for(const std::string& robot : foldersIn(root / "Robots"))
    for(const std::string& location : foldersIn(root / "Locations"))
      for(const std::string& scenario : foldersIn(root / "Scenarios"))
      {
        SCOPED_TRACE(robot + ", " + location + ", " + scenario);
        EXPECT_NO_THROW({ Cycle cycle(Config::fromRoot(root, {robot, location, scenario})); });
      }
}

TEST(ScenarioGraphs, DefaultIsTheWholeRobotOnWhatAPlatformDelivers)
{
  const ModulesConfig modules = ModulesConfig::load(scenario("Default"));
  EXPECT_EQ(modules.source, (root / "Scenarios/Default/modules.json").string());
  // No pose and no ground truth from the platform: the robot finds out where it is itself. Nor
  // the game state: the GameController's packets arrive as datagrams, as the teammates' messages.
  EXPECT_EQ(set(modules.platform),
            (std::set<std::string>{"Image", "CameraInfo", "JointAngles", "TorsoMatrix", "FrameInfo", "OdometryData",
                                   "GameControllerInbox", "TeamMessageInbox"}));
  const std::map<std::string, std::string> expected = {{"BackgroundTiles", "TileProjector"},
                                                       {"TileHistograms", "HistogramProvider"},
                                                       {"OrientationPDF", "BackgroundMatcher"},
                                                       {"BackgroundModel", "BackgroundMatcher"},
                                                       {"GoalPercept", "GoalPerceptor"},
                                                       {"LinePercept", "LinePerceptor"},
                                                       {"BallPercept", "BallPerceptor"},
                                                       {"RobotPose", "SelfLocator"},
                                                       {"SideConfidence", "SelfLocator"},
                                                       {"BallModel", "BallLocator"},
                                                       {"MotionRequest", "Behavior"},
                                                       {"HeadMotionRequest", "HeadControl"},
                                                       {"GameState", "GameControllerReceiver"},
                                                       {"GameControllerStatus", "GameControllerReceiver"},
                                                       {"GameControllerReturnPacket", "GameControllerReturnProvider"},
                                                       {"TeamMessageOutbox", "TeamMessageSender"},
                                                       {"Teammates", "TeamMessageReceiver"}};
  for(const auto& [representation, module] : expected)
    EXPECT_EQ(modules.providers.count(representation) ? modules.providers.at(representation) : "nothing", module)
        << representation;
  const Cycle cycle(scenario("Default"));
  EXPECT_FALSE(cycle.blackboard().contains("GroundTruthRobotPose"));
  EXPECT_FALSE(cycle.blackboard().contains("GroundTruthBall"));
}

TEST(ScenarioGraphs, CompassAndNoCompassAreDefaultButForTheSelfLocatorsParameters)
{
  const ModulesConfig standard = ModulesConfig::load(scenario("Default"));
  const Cycle defaultCycle(scenario("Default"));
  const nlohmann::json defaults = SelfLocatorParameters{};
  const nlohmann::json standardLocator = scenario("Default").load("selfLocator", defaults);
  for(const char* name : {"Compass", "NoCompass"})
  {
    SCOPED_TRACE(name);
    std::vector<std::string> files;
    for(const auto& entry : std::filesystem::directory_iterator(root / "Scenarios" / name))
      files.push_back(entry.path().filename().string());
    EXPECT_EQ(files, std::vector<std::string>{"selfLocator.json"});

    const ModulesConfig modules = ModulesConfig::load(scenario(name));
    EXPECT_EQ(modules.source, standard.source);
    EXPECT_EQ(modules.platform, standard.platform);
    EXPECT_EQ(modules.providers, standard.providers);
    // Every module's parameters but the SelfLocator's come from where Default's come from.
    const Cycle cycle(scenario(name));
    std::map<std::string, std::string> sources = cycle.parameterSources(),
                                       standardSources = defaultCycle.parameterSources();
    EXPECT_EQ(sources.at("SelfLocator"), (root / "Scenarios" / name / "selfLocator.json").string());
    sources.erase("SelfLocator");
    standardSources.erase("SelfLocator");
    EXPECT_EQ(sources, standardSources);
  }
  // Compass is Default under the name comparisons use; NoCompass differs in one value.
  EXPECT_EQ(scenario("Compass").load("selfLocator", defaults), standardLocator);
  nlohmann::json baseline = scenario("NoCompass").load("selfLocator", defaults);
  EXPECT_TRUE(standardLocator.at("useOrientationPDF").get<bool>());
  EXPECT_FALSE(baseline.at("useOrientationPDF").get<bool>());
  baseline["useOrientationPDF"] = true;
  EXPECT_EQ(baseline, standardLocator);
}

TEST(ScenarioGraphs, OracleIsTheCompassOnThePoseFromGroundTruth)
{
  const ModulesConfig standard = ModulesConfig::load(scenario("Default"));
  const ModulesConfig oracle = ModulesConfig::load(scenario("Oracle"));
  EXPECT_EQ(set(oracle.platform), (std::set<std::string>{"Image", "CameraInfo", "JointAngles", "TorsoMatrix",
                                                         "FrameInfo", "GroundTruthRobotPose"}));
  EXPECT_EQ(oracle.providers.at("RobotPose"), "OraclePoseProvider");
  EXPECT_EQ(oracle.providers.at("SideConfidence"), "OraclePoseProvider");
  EXPECT_EQ(oracle.providers.at("SharedBackground"), "NoTeammates"); // no team to teach it
  // The compass's modules are Default's.
  for(const auto& [representation, module] :
      without(oracle.providers, {"RobotPose", "SideConfidence", "SharedBackground"}))
    EXPECT_EQ(standard.providers.at(representation), module) << representation;
  // TileProjector and BackgroundMatcher only USE the pose (no ordering): it must be this
  // frame's, so the oracle runs before them.
  const std::vector<std::string> order = executionOrder("Oracle");
  EXPECT_LT(positionOf(order, "OraclePoseProvider"), positionOf(order, "TileProjector"));
  EXPECT_LT(positionOf(order, "OraclePoseProvider"), positionOf(order, "BackgroundMatcher"));
}

TEST(ScenarioGraphs, ReplayIsTheCompassOnThePoseALogHolds)
{
  const ModulesConfig oracle = ModulesConfig::load(scenario("Oracle"));
  const ModulesConfig replay = ModulesConfig::load(scenario("Replay"));
  std::set<std::string> expected = set(oracle.platform);
  expected.erase("GroundTruthRobotPose");
  expected.insert({"RobotPose", "SideConfidence"});
  EXPECT_EQ(set(replay.platform), expected);
  EXPECT_EQ(replay.providers, without(oracle.providers, {"RobotPose", "SideConfidence"}));
  // What a recording logs (logger.json) is all that a replay in it needs.
  const std::vector<std::string> logged = readJsonFile(root / "logger.json").at("representations");
  for(const std::string& representation : replay.platform)
    EXPECT_TRUE(set(logged).count(representation)) << representation << " is not logged";
}

TEST(ScenarioGraphs, TeamOnlyAndCompassTeamAreDefaultWithTheTeammatesGivenASay)
{
  const ModulesConfig standard = ModulesConfig::load(scenario("Default"));
  EXPECT_EQ(standard.providers.at("TeamSideEvidence"), "TeamSideEvidenceProvider");
  EXPECT_EQ(standard.providers.at("SharedBackground"), "TeamMessageReceiver");
  const auto parameters = [](const std::string& name, auto value, const std::string& file)
  {
    scenario(name).loadInto(file, value);
    return value;
  };
  // In Default (and so Compass, NoCompass) the teammates weigh nothing and teach nothing.
  EXPECT_EQ(parameters("Default", TeamSideEvidenceProviderParameters{}, "teamSideEvidenceProvider").gain, 0.f);
  EXPECT_FALSE(parameters("Default", TeamMessageSenderParameters{}, "teamMessageSender").shareBackground);
  EXPECT_FALSE(parameters("Default", BackgroundMatcherParameters{}, "backgroundMatcher").takeTeammatesTiles);
  for(const char* name : {"TeamOnly", "CompassTeam"})
  {
    SCOPED_TRACE(name);
    const ModulesConfig modules = ModulesConfig::load(scenario(name));
    EXPECT_EQ(modules.source, standard.source);
    EXPECT_EQ(modules.providers, standard.providers);
    EXPECT_GT(parameters(name, TeamSideEvidenceProviderParameters{}, "teamSideEvidenceProvider").gain, 0.f);
  }
  EXPECT_FALSE(parameters("TeamOnly", SelfLocatorParameters{}, "selfLocator").compass.useOrientationPDF);
  EXPECT_TRUE(parameters("CompassTeam", SelfLocatorParameters{}, "selfLocator").compass.useOrientationPDF);
  // Only CompassTeam shares the background: its robots teach and take.
  EXPECT_FALSE(parameters("TeamOnly", TeamMessageSenderParameters{}, "teamMessageSender").shareBackground);
  EXPECT_TRUE(parameters("CompassTeam", TeamMessageSenderParameters{}, "teamMessageSender").shareBackground);
  EXPECT_TRUE(parameters("CompassTeam", BackgroundMatcherParameters{}, "backgroundMatcher").takeTeammatesTiles);
}
