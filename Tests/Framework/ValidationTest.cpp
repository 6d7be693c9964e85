// Parameter structs validate themselves once, where they are loaded: a value their
// validate() rejects, or a number that is not finite, is an error naming the file and key.
#include "Framework/Cycle.h"
#include "TempConfig.h"
#include "TestModules.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace tessera;
using ::testing::StrEq;
using ::testing::ThrowsMessage;

namespace
{
/** The framework's rule: a struct without validate() is no module's Parameters and cannot be loaded. */
struct Unvalidated
{
  int count = 1;
};
TESSERA_SERIALIZE(Unvalidated, count)

template <typename P>
concept ModuleParameters = requires
{
  typename Parameters<P>;
};
template <typename T>
concept Loadable = requires(const Config& config, T& value)
{
  config.loadInto("x", value);
};

static_assert(ModuleParameters<EstimatorParameters> && Loadable<EstimatorParameters>);
static_assert(!ModuleParameters<Unvalidated> && !Loadable<Unvalidated>);

const ModulesConfig estimatorGraph{{"SensorData"}, {{"Estimate", "TestEstimator"}}};
} // namespace

TEST(Validation, Checks)
{
  EXPECT_NO_THROW(checkPositive("length", 0.5));
  EXPECT_THAT([] { checkPositive("length", 0.0); },
              ThrowsMessage<ValueError>(StrEq("key 'length': must be a finite number > 0, got 0")));
  EXPECT_NO_THROW(checkNonNegative("length", 0.0));
  EXPECT_THAT([] { checkNonNegative("length", -0.25); },
              ThrowsMessage<ValueError>(StrEq("key 'length': must be a finite number >= 0, got -0.25")));
  EXPECT_THAT([] { checkNonNegative("length", std::nan("")); },
              ThrowsMessage<ValueError>(StrEq("key 'length': must be a finite number >= 0, got nan")));
  EXPECT_THAT([] { checkFinite("x", -INFINITY); },
              ThrowsMessage<ValueError>(StrEq("key 'x': must be a finite number, got -inf")));
  EXPECT_NO_THROW(checkRange("rate", 1.0, 0.0, 1.0));
  EXPECT_THAT([] { checkRange("rate", 1.5, 0.0, 1.0); },
              ThrowsMessage<ValueError>(StrEq("key 'rate': must lie in [0, 1], got 1.5")));
  EXPECT_THAT([] { checkAtLeast("count", 0, 1); },
              ThrowsMessage<ValueError>(StrEq("key 'count': must be at least 1, got 0")));
  EXPECT_NO_THROW(checkNotBelow("max", 2.0, "min", 2.0));
  EXPECT_THAT([] { checkNotBelow("max", 1.0, "min", 2.0); },
              ThrowsMessage<ValueError>(StrEq("key 'max': must be a finite number >= 'min' (2), got 1")));
  EXPECT_THAT([] { checkAbove("top", 2.0, "bottom", 2.0); },
              ThrowsMessage<ValueError>(StrEq("key 'top': must be a finite number > 'bottom' (2), got 2")));
  EXPECT_THAT(
      [] {
        checkNumbersNonNegative({{"a", 1}, {"b", {{"c", {0.5, -2}}}}});
      },
      ThrowsMessage<ValueError>(StrEq("key 'b.c[1]': must be a finite number >= 0, got -2")));
}

TEST(Validation, ABadValueInAFileIsAnErrorWithFileAndKey)
{
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", R"({"window": 0})");
  EstimatorParameters p;
  EXPECT_THAT([&] { Config::fromRoot(dir.root).loadInto("testEstimator", p); },
              ThrowsMessage<ConfigError>(StrEq(file.string() + ": key 'window': must be at least 1, got 0")));
  dir.write("testEstimator.json", R"({"limits": {"low": 2, "high": 1}})");
  EXPECT_THAT([&] { Config::fromRoot(dir.root).loadInto("testEstimator", p); },
              ThrowsMessage<ConfigError>(
                  StrEq(file.string() + ": key 'limits.high': must be a finite number >= 'limits.low' (2), got 1")));
  EXPECT_EQ(p.window, 3) << "a rejected file leaves the value as it was";
}

TEST(Validation, TheFrameworkValidatesAModulesParametersWhenItLoadsThem)
{
  TempConfig dir;
  const auto file = dir.write("Scenarios/Default/testEstimator.json", R"({"window": -2})");
  EXPECT_THAT([&] { Cycle(Config::fromRoot(dir.root), estimatorGraph); },
              ThrowsMessage<ConfigError>(StrEq(file.string() + ": key 'window': must be at least 1, got -2")));
  dir.write("Scenarios/Default/testEstimator.json", R"({"window": 4})");
  Cycle cycle(Config::fromRoot(dir.root), estimatorGraph);
  cycle.blackboard().provide<SensorData>().reading = 1.f;
  cycle.run();
  EXPECT_FLOAT_EQ(cycle.blackboard().get<Estimate>().value, 2.f);
}

TEST(Validation, EveryNumberMustBeFinite)
{
  TempConfig dir;
  Config config = Config::fromRoot(dir.root);
  config.setOverride("testEstimator", {{"limits", {{"low", -INFINITY}}}});
  EXPECT_THAT([&] { Cycle(config, estimatorGraph); },
              ThrowsMessage<ConfigError>(
                  StrEq("override of testEstimator.json: key 'limits.low': must be a finite number, got -inf")));
  config.setOverride("testEstimator", {{"gain", NAN}});
  EstimatorParameters p;
  EXPECT_THAT([&] { config.loadInto("testEstimator", p); },
              ThrowsMessage<ConfigError>(
                  StrEq("override of testEstimator.json: key 'gain': must be a finite number, got nan")));
}

TEST(Validation, AnIntegerFieldTakesOnlyAWholeNumberThatFits)
{
  // nlohmann's get<int>() would read 2^32 + 1 as 1, -1 as 4294967295 in an unsigned, 2.5 as 2.
  TempConfig dir;
  const auto file = dir.write("testEstimator.json", R"({"window": 4294967297})");
  EstimatorParameters p;
  EXPECT_THAT([&] { Config::fromRoot(dir.root).loadInto("testEstimator", p); },
              ThrowsMessage<ConfigError>(StrEq(
                  file.string() + ": key 'window': expected an integer in [-2147483648, 2147483647], got 4294967297")));
  // (A config file's strict merge takes no number with a fraction for an integer at all.)
  dir.write("testEstimator.json", R"({"window": 2.5})");
  EXPECT_THAT([&] { Config::fromRoot(dir.root).loadInto("testEstimator", p); },
              ThrowsMessage<ConfigError>(StrEq(file.string() + ": key 'window' must be an integer, not a number")));
  // Elsewhere (scenes, logs) a whole number written as a float is that number, a fraction none.
  EXPECT_EQ(integerFromJson<int>(nlohmann::json(1e3)), 1000);
  EXPECT_THROW(integerFromJson<int>(nlohmann::json(2.5)), ValueError);
  EXPECT_EQ(integerFromJson<std::uint8_t>(nlohmann::json(255)), 255);
  EXPECT_THROW(integerFromJson<std::uint8_t>(nlohmann::json(256)), ValueError);
  EXPECT_THROW(integerFromJson<unsigned>(nlohmann::json(-1)), ValueError);
  EXPECT_EQ(integerFromJson<std::int64_t>(nlohmann::json(-9223372036854775807LL - 1)), INT64_MIN);
  EXPECT_THROW(integerFromJson<std::int64_t>(nlohmann::json(9223372036854775808ULL)), ValueError);
  EXPECT_THROW(integerFromJson<std::int64_t>(nlohmann::json(9.3e18)), ValueError);
}

TEST(Validation, CountsThatBoundMemoryHaveAnUpperLimit)
{
  EXPECT_NO_THROW(checkCount("particles", 100000, 1, 100000));
  EXPECT_THAT([] { checkCount("particles", 1000000000, 1, 100000); },
              ThrowsMessage<ValueError>(StrEq("key 'particles': must be an integer in [1, 100000], got 1000000000")));
  EXPECT_THAT([] { checkCount("particles", 0, 1, 100000); },
              ThrowsMessage<ValueError>(StrEq("key 'particles': must be an integer in [1, 100000], got 0")));
}
