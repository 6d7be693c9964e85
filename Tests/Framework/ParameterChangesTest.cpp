// --set and --set-file: parsed into module changes, checked by the configuration loader's own
// checks (the same errors a file gives), merged over what the module's file says.
#include "Framework/ParameterChanges.h"
#include "Framework/Config.h"
#include "Framework/EffectiveParameters.h"
#include "TempConfig.h"
#include "TestModules.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace tessera;
using ::testing::HasSubstr;

namespace
{
std::string setError(const std::string& setting)
{
  return errorOf(
      [&]
      {
        ParameterChanges changes;
        addSetting(changes, setting);
        checkChanges(changes);
      });
}
} // namespace

TEST(ParameterChanges, AnUnknownModuleIsNamedWithTheClosestOne)
{
  EXPECT_EQ(setError("TestEstimatr.gain=1"),
            "--set TestEstimatr.gain=1: unknown module 'TestEstimatr' (did you mean 'TestEstimator'?)");
}

TEST(ParameterChanges, AnUnknownKeyGivesTheErrorAFileWouldGive)
{
  TempConfig dir;
  dir.write("testEstimator.json", R"({"gian": 1})");
  const std::string fromFile = errorOf(
      [&]
      {
        EstimatorParameters p;
        Config::fromRoot(dir.root).loadInto("testEstimator", p);
      });
  const std::string file = (dir.root / "testEstimator.json").string();
  ASSERT_EQ(fromFile, file + ": unknown key 'gian' (did you mean 'gain'?)");
  EXPECT_EQ(setError("TestEstimator.gian=1"), "--set TestEstimator.gian=1: unknown key 'gian' (did you mean 'gain'?)");
}

TEST(ParameterChanges, AValueOfTheWrongKindIsNamed)
{
  EXPECT_EQ(setError("TestEstimator.window=1.5"),
            "--set TestEstimator.window=1.5: key 'window' must be an integer, not a number");
  EXPECT_EQ(setError("TestEstimator.limits.high=true"),
            "--set TestEstimator.limits.high=true: key 'limits.high' must be a number, not a boolean");
  EXPECT_EQ(setError("TestEstimator.limits=3"),
            "--set TestEstimator.limits=3: key 'limits' must be an object, not an integer");
}

TEST(ParameterChanges, AModuleWithoutParametersOrAMalformedSettingIsAnError)
{
  EXPECT_EQ(setError("TestDecider.gain=1"), "--set TestDecider.gain=1: module 'TestDecider' has no parameters");
  EXPECT_THAT(setError("TestEstimator.gain"), HasSubstr("wants Module.key=value"));
  EXPECT_THAT(setError("gain=1"), HasSubstr("wants Module.key=value"));
  EXPECT_THAT(setError("TestEstimator.gain="), HasSubstr("no value after '='"));
  EXPECT_THAT(setError("TestEstimator..gain=1"), HasSubstr("an empty key"));
  // Not a bare word (it starts with '['), so malformed JSON, with its position.
  EXPECT_THAT(setError("TestEstimator.gain=[1,"), HasSubstr("--set TestEstimator.gain=[1,:1:"));
}

TEST(ParameterChanges, ChangesGoOverTheFileKeyByKey)
{
  TempConfig dir;
  dir.write("testEstimator.json", R"({"gain": 5, "window": 7, "limits": {"low": -3}})");
  ParameterChanges changes;
  addSetting(changes, "TestEstimator.gain=0.25");
  addSetting(changes, "TestEstimator.limits.high=4");
  addSetting(changes, "TestEstimator.mode=slow"); // a bare word is a string
  checkChanges(changes);
  Config config = Config::fromRoot(dir.root);
  applyChanges(changes, config);
  EstimatorParameters p;
  std::string source;
  config.loadInto("testEstimator", p, &source);
  EXPECT_FLOAT_EQ(p.gain, 0.25f);
  EXPECT_EQ(p.window, 7);
  EXPECT_FLOAT_EQ(p.limits.low, -3.f);
  EXPECT_FLOAT_EQ(p.limits.high, 4.f);
  EXPECT_EQ(p.mode, "slow");
  EXPECT_THAT(source, HasSubstr("with --set TestEstimator.gain=0.25, --set TestEstimator.limits.high=4"));
}

TEST(ParameterChanges, TheCommandLineWinsOverASettingsFile)
{
  TempConfig dir;
  const std::filesystem::path file = dir.write("set.json", R"({"TestEstimator": {"gain": 3, "window": 9}})");
  ParameterChanges changes;
  addSettingsFile(changes, file);
  addSetting(changes, "TestEstimator.gain=4");
  checkChanges(changes);
  EXPECT_EQ(toJson(changes), nlohmann::json::parse(R"({"TestEstimator": {"gain": 4, "window": 9}})"));
  const std::filesystem::path broken = dir.write("broken.json", "{\n  \"TestEstimator\": {\"gain\": }\n}");
  EXPECT_THAT(errorOf(
                  [&]
                  {
                    ParameterChanges c;
                    addSettingsFile(c, broken);
                  }),
              HasSubstr(broken.string() + ":2:"));
  const std::filesystem::path wrong = dir.write("wrong.json", R"({"TestEstimator": {"window": "x"}})");
  EXPECT_EQ(errorOf(
                [&]
                {
                  ParameterChanges c;
                  addSettingsFile(c, wrong);
                  checkChanges(c);
                }),
            wrong.string() + ": key 'window' must be an integer, not a string");
}

TEST(EffectiveParameters, OnlyTheKeysThatDifferFromTheDefaults)
{
  const nlohmann::json defaults = nlohmann::json(EstimatorParameters());
  // 0.1 as a file says it against the float 0.1f of a default: the same parameter.
  nlohmann::json tenth = defaults;
  tenth["gain"] = 0.1;
  EstimatorParameters tenthGain;
  tenthGain.gain = 0.1f;
  const nlohmann::json defaultsTenth = nlohmann::json(tenthGain);
  EXPECT_EQ(differences(defaultsTenth, tenth), nlohmann::json::object());
  nlohmann::json values = defaults;
  values["window"] = 4;
  values["limits"]["high"] = 2.5;
  EXPECT_EQ(differences(defaults, values), nlohmann::json::parse(R"({"window": 4, "limits": {"high": 2.5}})"));
  EXPECT_EQ(differences(defaults, defaults), nlohmann::json::object());
}
