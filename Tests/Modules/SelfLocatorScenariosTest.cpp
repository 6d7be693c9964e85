// The Compass and NoCompass scenarios as shipped: the same module graph, with the
// SelfLocator in it, and SelfLocator parameters that differ in useOrientationPDF alone.
#include "Framework/Cycle.h"
#include "Modules/Modeling/SelfLocator/SelfLocator.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
Config scenario(const std::string& name)
{
  ConfigSelection selection;
  selection.scenario = name;
  return Config::fromRoot(TESSERA_SOURCE_DIR "/Config", selection);
}
} // namespace

TEST(SelfLocatorScenarios, CompassAndNoCompassDifferOnlyInUsingTheOrientationPdf)
{
  const Config compass = scenario("Compass"), noCompass = scenario("NoCompass");
  const ModulesConfig a = ModulesConfig::load(compass), b = ModulesConfig::load(noCompass);
  EXPECT_EQ(a.platform, b.platform);
  EXPECT_EQ(a.providers, b.providers);
  EXPECT_EQ(a.providers.at("RobotPose"), "SelfLocator");
  EXPECT_EQ(a.providers.at("SideConfidence"), "SelfLocator");
  EXPECT_EQ(a.providers.at("OrientationPDF"), "BackgroundMatcher");

  const nlohmann::json defaults = SelfLocatorParameters{};
  nlohmann::json withCompass = compass.load("selfLocator", defaults);
  nlohmann::json without = noCompass.load("selfLocator", defaults);
  EXPECT_TRUE(withCompass.at("useOrientationPDF").get<bool>());
  EXPECT_FALSE(without.at("useOrientationPDF").get<bool>());
  withCompass.erase("useOrientationPDF");
  without.erase("useOrientationPDF");
  EXPECT_EQ(withCompass, without);
}
