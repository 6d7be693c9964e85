// The SelfLocator's parameters are grouped by the part that uses them (particle filter,
// percept models, compass, side belief, clusters), while selfLocator.json stays one flat
// object: every key of the file format is there exactly once, a flat file sets each group's
// values, and an unknown key is still named.
#include "Framework/Config.h"
#include "Modules/Modeling/SelfLocator/SelfLocator.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace tessera;

TEST(SelfLocatorParameters, TheFileIsOneFlatObjectWithEveryKeyOnce)
{
  const std::set<std::string> format{"particles",
                                     "seed",
                                     "initialPlacement",
                                     "startPose",
                                     "startDeviation",
                                     "startRotationDeviation",
                                     "resetOnGameState",
                                     "translationNoise",
                                     "rotationNoise",
                                     "rotationPerMetre",
                                     "translationDiffusion",
                                     "rotationDiffusion",
                                     "outlierProbability",
                                     "postBearingDeviation",
                                     "postDistanceDeviation",
                                     "postMinDistanceDeviation",
                                     "lineDeviation",
                                     "lineDeviationPerMetre",
                                     "maxLinePoints",
                                     "effectiveLinePoints",
                                     "circleDeviation",
                                     "useOrientationPDF",
                                     "minInformativeness",
                                     "orientationFloor",
                                     "orientationWindow",
                                     "maxCompassDeviation",
                                     "sideWindow",
                                     "compassSideGain",
                                     "compassReliability",
                                     "flipBelow",
                                     "knownSideConfidence",
                                     "maxSideConfidence",
                                     "alphaSlow",
                                     "alphaFast",
                                     "resetRatio",
                                     "expectedLikelihood",
                                     "maxResetFraction",
                                     "goalWidthTolerance",
                                     "resampleThreshold",
                                     "clusterRadius",
                                     "clusterAngle",
                                     "keepClusterRatio",
                                     "confirmTime",
                                     "validityRate",
                                     "minValidity"};
  ASSERT_EQ(format.size(), 45u);
  const SelfLocatorParameters defaults;
  const nlohmann::json flat = defaults;
  std::set<std::string> keys;
  for(const auto& [key, value] : flat.items())
  {
    EXPECT_FALSE(value.is_object() && key != "startPose") << key << " is a nested group";
    keys.insert(key);
  }
  EXPECT_EQ(keys, format);
  // No key in two groups: the groups' sizes add up to the flat object's.
  const std::size_t groups = nlohmann::json(defaults.filter).size() + nlohmann::json(defaults.percepts).size() +
                             nlohmann::json(defaults.compass).size() + nlohmann::json(defaults.side).size() +
                             nlohmann::json(defaults.clusters).size();
  EXPECT_EQ(groups, flat.size());
}

TEST(SelfLocatorParameters, AFlatFileSetsEachGroupsValues)
{
  Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
  config.setOverride("selfLocator", nlohmann::json{{"particles", 50},
                                                   {"lineDeviation", 0.07},
                                                   {"useOrientationPDF", false},
                                                   {"compassSideGain", 0.2},
                                                   {"clusterAngle", 0.3}});
  SelfLocatorParameters p;
  config.loadInto("selfLocator", p);
  EXPECT_EQ(p.filter.particles, 50);
  EXPECT_FLOAT_EQ(p.percepts.lineDeviation, 0.07f);
  EXPECT_FALSE(p.compass.useOrientationPDF);
  EXPECT_FLOAT_EQ(p.side.compassSideGain, 0.2f);
  EXPECT_FLOAT_EQ(p.clusters.clusterAngle, 0.3f);
  // The rest keep their defaults.
  EXPECT_EQ(p.filter.seed, 1);
  EXPECT_FLOAT_EQ(p.percepts.lineDeviationPerMetre, 0.05f);
  EXPECT_FLOAT_EQ(p.side.compassReliability, 0.85f);
  EXPECT_FLOAT_EQ(p.clusters.clusterRadius, 0.5f);
}

TEST(SelfLocatorParameters, AnUnknownKeyIsNamedAndAGroupIsNoKey)
{
  for(const nlohmann::json& given : {nlohmann::json{{"particle", 100}}, nlohmann::json{{"side", {{"flipBelow", 0.2}}}}})
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    config.setOverride("selfLocator", given);
    SelfLocatorParameters p;
    try
    {
      config.loadInto("selfLocator", p);
      ADD_FAILURE() << "no error for " << given.dump();
    }
    catch(const ConfigError& e)
    {
      const std::string message = e.what();
      EXPECT_NE(message.find("selfLocator"), std::string::npos) << message;
      EXPECT_NE(message.find("unknown key '" + given.begin().key() + "'"), std::string::npos) << message;
      if(given.contains("particle"))
      {
        EXPECT_NE(message.find("did you mean 'particles'"), std::string::npos) << message;
      }
    }
  }
}
