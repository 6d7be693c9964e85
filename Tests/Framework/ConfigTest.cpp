#include "Framework/Config.h"
#include "Framework/Cycle.h"
#include "TempConfig.h"
#include "TestModules.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace tessera;
using ::testing::HasSubstr;

namespace
{
EstimatorParameters loadEstimator(const Config& config)
{
  EstimatorParameters p;
  config.loadInto("testEstimator", p);
  return p;
}
} // namespace

TEST(Config, SearchPathOrder)
{
  TempConfig dir;
  const Config config = Config::fromRoot(dir.root, {"Nao1", "Lab", "Compass"});
  const std::filesystem::path& c = dir.root;
  const std::vector<std::filesystem::path> expected = {c / "Robots/Nao1",
                                                       c / "Locations/Lab",
                                                       c / "Scenarios/Compass",
                                                       c / "Robots/Default",
                                                       c / "Locations/Default",
                                                       c / "Scenarios/Default",
                                                       c};
  EXPECT_EQ(config.searchPath(), expected);
  // With everything Default, each folder appears once.
  EXPECT_EQ(Config::fromRoot(dir.root).searchPath().size(), 4u);
}

TEST(Config, ALocationsBaseIsSearchedRightAfterIt)
{
  TempConfig dir;
  dir.write("Locations/Hall/testEstimator.json", R"({"window": 7, "gain": 0.25})");
  dir.write("Locations/Warehouse/location.json", R"(// the field of the hall
{"base": "Hall"})");
  dir.write("Locations/Warehouse/testEstimator.json", R"({"window": 9})");
  const Config config = Config::fromRoot(dir.root, {"Default", "Warehouse", "Default"});
  const std::filesystem::path& c = dir.root;
  const std::vector<std::filesystem::path> expected = {c / "Robots/Default",    c / "Locations/Warehouse",
                                                       c / "Locations/Hall",    c / "Scenarios/Default",
                                                       c / "Locations/Default", c};
  EXPECT_EQ(config.searchPath(), expected);
  // The location's own file wins over its base's (the first file found is the one loaded);
  // a file it lacks is its base's.
  EXPECT_EQ(loadEstimator(config).window, 9);
  std::filesystem::remove(dir.root / "Locations/Warehouse/testEstimator.json");
  EXPECT_EQ(loadEstimator(config).gain, 0.25f);
  EXPECT_EQ(loadEstimator(config).window, 7);
}

TEST(Config, ABadLocationBaseNamesTheFileAndKey)
{
  TempConfig dir;
  dir.write("Locations/Hall/fieldDimensions.json", "{}");
  const auto message = [&](const std::string& text)
  {
    dir.write("Locations/Warehouse/location.json", text);
    return errorOf([&] { Config::fromRoot(dir.root, {"Default", "Warehouse", "Default"}); });
  };
  EXPECT_THAT(message(R"({"base": "Gym"})"), testing::AllOf(HasSubstr("Warehouse/location.json"), HasSubstr("'base'"),
                                                            HasSubstr("available: Hall, Warehouse")));
  EXPECT_THAT(message(R"({"base": "Warehouse"})"), HasSubstr("'base'"));
  EXPECT_THAT(message(R"({"bass": "Hall"})"), HasSubstr("Warehouse/location.json"));
  dir.write("Locations/Hall/location.json", R"({"base": "Warehouse"})");
  EXPECT_THAT(message(R"({"base": "Hall"})"), HasSubstr("one level only"));
}

TEST(Config, FirstHitAlongTheSearchPathWins)
{
  TempConfig dir;
  const std::vector<std::string> levels = {"",
                                           "Scenarios/Default/",
                                           "Locations/Default/",
                                           "Robots/Default/",
                                           "Scenarios/Compass/",
                                           "Locations/Lab/",
                                           "Robots/Nao1/"};
  // Each level, from the root up to the robot, adds a file that must win over those before.
  for(std::size_t i = 0; i < levels.size(); ++i)
  {
    dir.write(levels[i] + "testEstimator.json", "{\"window\": " + std::to_string(10 + i) + "}");
    EXPECT_EQ(loadEstimator(Config::fromRoot(dir.root, {"Nao1", "Lab", "Compass"})).window, 10 + static_cast<int>(i))
        << "level " << levels[i];
  }
  // Another robot does not see Nao1's file but still sees the location's.
  EXPECT_EQ(loadEstimator(Config::fromRoot(dir.root, {"Nao2", "Lab", "Compass"})).window, 15);
}

TEST(Config, MissingFileKeepsDefaults)
{
  TempConfig dir;
  const EstimatorParameters p = loadEstimator(Config::fromRoot(dir.root));
  EXPECT_FLOAT_EQ(p.gain, 2.f);
  EXPECT_EQ(p.window, 3);
  EXPECT_EQ(p.mode, "fast");
}

TEST(Config, PartialFileMergesOverDefaultsIncludingNested)
{
  TempConfig dir;
  dir.write("testEstimator.json", R"({"limits": {"high": 5}})");
  const EstimatorParameters p = loadEstimator(Config::fromRoot(dir.root));
  EXPECT_FLOAT_EQ(p.limits.high, 5.f);
  EXPECT_FLOAT_EQ(p.limits.low, -1.f);
  EXPECT_FLOAT_EQ(p.gain, 2.f);
}

TEST(Config, CommentsAreAllowed)
{
  TempConfig dir;
  dir.write("testEstimator.json", R"(// line comment
{
  /* block
     comment */
  "gain": 0.5, // trailing comment
  "mode": "slow // not a comment"
})");
  const EstimatorParameters p = loadEstimator(Config::fromRoot(dir.root));
  EXPECT_FLOAT_EQ(p.gain, 0.5f);
  EXPECT_EQ(p.mode, "slow // not a comment");
}

TEST(Config, MalformedFileNamesFileAndLine)
{
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", "{\n  \"gain\": 1,\n  \"window\": ,\n}\n");
  EXPECT_THAT(errorOf([&] { loadEstimator(Config::fromRoot(dir.root)); }),
              HasSubstr(file.string() + ":3:13: malformed JSON"));
}

TEST(Config, ANumberBeyondADoubleNamesFileLineAndKey)
{
  // nlohmann's own message ("number overflow parsing '1e999'") says neither where nor which key.
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", "{\n  \"window\": 2,\n  \"gain\": 1e999\n}\n");
  EXPECT_EQ(errorOf([&] { loadEstimator(Config::fromRoot(dir.root)); }),
            file.string() + ":3:11: key 'gain': the number 1e999 is too large for a double");
}

TEST(Config, UnterminatedFileNamesFile)
{
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", "{\n  \"gain\": 1,\n");
  EXPECT_THAT(errorOf([&] { loadEstimator(Config::fromRoot(dir.root)); }), HasSubstr(file.string() + ":3:"));
}

TEST(Config, UnknownKeyNamesFileAndKey)
{
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", R"({"gian": 1})");
  EXPECT_THAT(errorOf([&] { loadEstimator(Config::fromRoot(dir.root)); }),
              HasSubstr(file.string() + ": unknown key 'gian' (did you mean 'gain'?)"));
}

TEST(Config, UnknownNestedKeyNamesItsPath)
{
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", R"({"limits": {"middle": 0}})");
  EXPECT_THAT(errorOf([&] { loadEstimator(Config::fromRoot(dir.root)); }),
              HasSubstr(file.string() + ": unknown key 'limits.middle'"));
}

TEST(Config, WrongTypeNamesFileAndKey)
{
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", R"({"gain": "high"})");
  EXPECT_THAT(errorOf([&] { loadEstimator(Config::fromRoot(dir.root)); }),
              HasSubstr(file.string() + ": key 'gain' must be a number, not a string"));
  dir.write("testEstimator.json", R"({"window": 2.5})");
  EXPECT_THAT(errorOf([&] { loadEstimator(Config::fromRoot(dir.root)); }),
              HasSubstr("key 'window' must be an integer, not a number"));
  dir.write("testEstimator.json", R"({"limits": 3})");
  EXPECT_THAT(errorOf([&] { loadEstimator(Config::fromRoot(dir.root)); }),
              HasSubstr("key 'limits' must be an object, not an integer"));
}

TEST(Config, IntegerIsAcceptedForANumber)
{
  TempConfig dir;
  dir.write("testEstimator.json", R"({"gain": 3})");
  EXPECT_FLOAT_EQ(loadEstimator(Config::fromRoot(dir.root)).gain, 3.f);
}

TEST(Config, DuplicateKeyNamesFileLineAndKey)
{
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", "{\n  \"gain\": 1,\n  \"gain\": 2\n}");
  EXPECT_THAT(errorOf([&] { loadEstimator(Config::fromRoot(dir.root)); }),
              HasSubstr(file.string() + ":3: duplicate key 'gain'"));
}

TEST(Config, OverrideComesBeforeFiles)
{
  TempConfig dir;
  dir.write("testEstimator.json", R"({"gain": 1})");
  Config config = Config::fromRoot(dir.root);
  config.setOverride("testEstimator", {{"gain", 7}});
  EXPECT_FLOAT_EQ(loadEstimator(config).gain, 7.f);
  config.setOverride("testEstimator", {{"gane", 7}});
  EXPECT_THAT(errorOf([&] { loadEstimator(config); }), HasSubstr("override of testEstimator.json: unknown key 'gane'"));
}

TEST(Config, SettingsAndCommandLine)
{
  TempConfig dir;
  dir.write("settings.json", R"({"robot": "Nao1", "location": "Lab"})");
  for(const char* d : {"Robots/Nao1", "Robots/Nao2", "Locations/Lab", "Scenarios/Default", "Scenarios/NoCompass"})
    std::filesystem::create_directories(dir.root / d);

  std::vector<std::string> args = {"--config", dir.root.string(), "--scenario", "NoCompass", "--other", "x"};
  const Config config = Config::fromCommandLine(args);
  EXPECT_EQ(config.selection().robot, "Nao1");
  EXPECT_EQ(config.selection().location, "Lab");
  EXPECT_EQ(config.selection().scenario, "NoCompass");
  EXPECT_EQ(args, (std::vector<std::string>{"--other", "x"}));

  args = {"--config", dir.root.string(), "--robot", "Nao2"};
  EXPECT_EQ(Config::fromCommandLine(args).selection().robot, "Nao2");

  args = {"--config", dir.root.string(), "--robot", "Nao3"};
  EXPECT_THAT(errorOf([&] { Config::fromCommandLine(args); }), HasSubstr("Robots/Nao3: no such Robot configuration"));

  // A scene's location comes before settings.json's, a --location after.
  std::filesystem::create_directories(dir.root / "Locations" / "Hall");
  args = {"--config", dir.root.string(), "--robot", "Nao2", "--other"};
  const ConfigOptions options = ConfigOptions::take(args);
  EXPECT_EQ(args, (std::vector<std::string>{"--other"}));
  EXPECT_EQ(options.root, dir.root);
  EXPECT_EQ(Config::fromOptions(options).selection().location, "Lab");
  EXPECT_EQ(Config::fromOptions(options, "Hall").selection().location, "Hall");
  EXPECT_EQ(Config::fromOptions(options, "Hall").selection().robot, "Nao2");
  args = {"--config", dir.root.string(), "--location", "Lab"};
  EXPECT_EQ(Config::fromOptions(ConfigOptions::take(args), "Hall").selection().location, "Lab");
  args = {"--config", dir.root.string()};
  EXPECT_THAT(errorOf([&] { Config::fromOptions(ConfigOptions::take(args), "Attic"); }),
              HasSubstr("Locations/Attic: no such Location configuration"));
  args = {"--location"};
  EXPECT_THAT(errorOf([&] { ConfigOptions::take(args); }), HasSubstr("--location needs a value"));

  dir.write("settings.json", R"({"robots": "Nao1"})");
  args = {"--config", dir.root.string()};
  EXPECT_THAT(errorOf([&] { Config::fromCommandLine(args); }), HasSubstr("settings.json: unknown key 'robots'"));
}

TEST(Config, ModuleParametersComeFromTheModulesFile)
{
  TempConfig dir;
  const auto file = dir.write("Scenarios/Default/testEstimator.json", R"({"gain": 10})");
  Cycle cycle(Config::fromRoot(dir.root), {{"SensorData"}, {{"Estimate", "TestEstimator"}}});
  cycle.blackboard().provide<SensorData>().reading = 0.5f;
  cycle.run();
  EXPECT_FLOAT_EQ(cycle.blackboard().get<Estimate>().value, 5.f);
  EXPECT_EQ(cycle.parameterSources().at("TestEstimator"), file.string());
}

TEST(Config, BadModuleParametersFailTheCycleWithFileAndKey)
{
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", R"({"gain": true})");
  EXPECT_THAT(errorOf(
                  [&] {
                    Cycle(Config::fromRoot(dir.root), {{"SensorData"}, {{"Estimate", "TestEstimator"}}});
                  }),
              HasSubstr(file.string() + ": key 'gain' must be a number, not a boolean"));
}

TEST(Config, LowerCamel)
{
  EXPECT_EQ(lowerCamel("TileProjector"), "tileProjector");
  EXPECT_EQ(lowerCamel("x"), "x");
  EXPECT_EQ(lowerCamel(""), "");
}
