// The SelfLocator through a Cycle on oracle percepts (SelfLocatorScenario.h): the pose of
// two seen posts worked out by hand; convergence from a uniform start (both fields);
// recovery after a kidnap; the symmetry without the compass (a uniform start ends
// mirrored about as often as not, a mirrored start stays mirrored, even with a density
// present that useOrientationPDF tells it to ignore); with a compass density, synthetic
// or from the real matcher on a learned ring, it ends on the correct side; placements
// from GameState; determinism; bad parameters.
#include "Representations/Modeling/TeamSideEvidence.h"
#include "SelfLocatorScenario.h"

#include <gtest/gtest.h>

#include <iostream>

using namespace tessera;
using namespace tessera::test;

namespace
{
/** A start pose anywhere on the 2012 field, any orientation. */
Pose2f randomStart(unsigned seed, float halfLength = 3.f, float halfWidth = 2.f)
{
  std::mt19937 random(seed * 31u + 5u);
  std::uniform_real_distribution<float> x(-(halfLength - 0.6f), halfLength - 0.6f),
      y(-(halfWidth - 0.4f), halfWidth - 0.4f), a(-pi, pi);
  const float rotation = a(random), px = x(random), py = y(random);
  return Pose2f(rotation, px, py);
}

ScenarioSettings startingAt(unsigned seed, const Pose2f& believed)
{
  ScenarioSettings settings;
  settings.seed = seed;
  settings.start = randomStart(seed);
  settings.selfLocator = {{"initialPlacement", "startPose"}, {"startPose", believed}};
  return settings;
}

ScenarioSettings uniformStart(unsigned seed)
{
  ScenarioSettings settings;
  settings.seed = seed;
  settings.start = randomStart(seed);
  settings.selfLocator = {{"initialPlacement", "uniform"}};
  return settings;
}

/** Runs every seed's scenario for `frames` and counts how many end on the correct side. */
int correctSides(unsigned seeds, int frames, const std::function<ScenarioSettings(unsigned)>& settingsFor,
                 std::vector<float>* confidences = nullptr)
{
  int correct = 0;
  for(unsigned seed = 1; seed <= seeds; ++seed)
  {
    LocalizationScenario scenario(settingsFor(seed));
    scenario.run(frames);
    EXPECT_LT(scenario.symmetricPositionError(), 0.2f) << "seed " << seed;
    EXPECT_LT(scenario.symmetricRotationError(), 0.1f) << "seed " << seed;
    correct += scenario.correctSide() ? 1 : 0;
    if(confidences)
      confidences->push_back(scenario.sideConfidence());
  }
  return correct;
}
} // namespace

TEST(SelfLocator, TwoPostsOfOneGoalGiveThePoseAndItsMirrorImage)
{
  // 2012 field: posts' centres at x = 3 - 0.05 + 0.05 = 3.0, y = 0.7 + 0.05 = +-0.75.
  const FieldModel field{FieldDimensions{}};
  EXPECT_FLOAT_EQ(field.posts[0].position.x(), 3.f);
  EXPECT_FLOAT_EQ(field.posts[0].position.y(), 0.75f);
  // A robot at (1, 0.5) turned by 0.3 rad sees the left post (3, 0.75) at the offset
  // (2, 0.25) turned back by 0.3 rad, the right one (3, -0.75) at (2, -1.25) turned back.
  const float c = std::cos(0.3f), s = std::sin(0.3f);
  const Eigen::Vector2f left(c * 2.f + s * 0.25f, -s * 2.f + c * 0.25f);
  const Eigen::Vector2f right(c * 2.f - s * 1.25f, -s * 2.f - c * 1.25f);
  const std::array<Pose2f, 2> poses = posesFromGoal(left, right, field);
  EXPECT_NEAR(poses[0].translation.x(), 1.f, 1e-5f);
  EXPECT_NEAR(poses[0].translation.y(), 0.5f, 1e-5f);
  EXPECT_NEAR(poses[0].rotation, 0.3f, 1e-5f);
  EXPECT_NEAR(poses[1].translation.x(), -1.f, 1e-5f);
  EXPECT_NEAR(poses[1].translation.y(), -0.5f, 1e-5f);
  EXPECT_NEAR(poses[1].rotation, 0.3f - pi, 1e-5f);
}

TEST(SelfLocator, APostSeenAtBearingAndDistanceFixesThePoseForEachDirection)
{
  // The post at (3, 0.75), 2 m away, 0.25 rad to the left; the robot looks at it along +x:
  // it stands at (1, 0.75) turned by -0.25 rad.
  const Pose2f pose = poseSeeingPost({3.f, 0.75f}, 0.25f, 2.f, 0.f);
  EXPECT_NEAR(pose.translation.x(), 1.f, 1e-6f);
  EXPECT_NEAR(pose.translation.y(), 0.75f, 1e-6f);
  EXPECT_NEAR(pose.rotation, -0.25f, 1e-6f);
  // Along 45 degrees: sqrt(2) back along each axis.
  const Pose2f diagonal = poseSeeingPost({3.f, 0.75f}, 0.f, 2.f, pi / 4.f);
  EXPECT_NEAR(diagonal.translation.x(), 3.f - std::sqrt(2.f), 1e-5f);
  EXPECT_NEAR(diagonal.translation.y(), 0.75f - std::sqrt(2.f), 1e-5f);
  EXPECT_NEAR(diagonal.rotation, pi / 4.f, 1e-6f);
}

TEST(SelfLocator, ConvergesFromAUniformStart)
{
  // Up to the mirror image, which the field cannot tell apart without the compass.
  for(unsigned seed = 1; seed <= 5; ++seed)
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    LocalizationScenario scenario(uniformStart(seed));
    int converged = -1;
    for(int frame = 0; frame < 150; ++frame)
    {
      scenario.step();
      const bool close = scenario.symmetricPositionError() < 0.2f && scenario.symmetricRotationError() < 0.1f;
      converged = close ? (converged < 0 ? frame : converged) : -1;
    }
    std::cout << "[ converged ] seed " << seed << " from frame " << converged << ", error "
              << scenario.symmetricPositionError() << " m, " << scenario.symmetricRotationError() << " rad\n";
    EXPECT_GE(converged, 0);
    EXPECT_LT(scenario.symmetricPositionError(), 0.1f);
    EXPECT_LT(scenario.symmetricRotationError(), 0.05f);
    const RobotPose& pose = scenario.pose();
    EXPECT_TRUE(pose.isValid);
    EXPECT_GT(pose.validity, 0.7f);
    EXPECT_LT(std::sqrt(pose.covariance(0, 0)), 0.15f);
    EXPECT_LT(std::sqrt(pose.covariance(2, 2)), 0.1f);
  }
}

TEST(SelfLocator, ConvergesFromAUniformStartOnTheCurrentField)
{
  // 9 x 6 m: the goals are further away and often out of view.
  FieldDimensions current =
      readJsonFile(TESSERA_SOURCE_DIR "/Config/Locations/Hall2024/fieldDimensions.json").get<FieldDimensions>();
  for(unsigned seed = 1; seed <= 3; ++seed)
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    ScenarioSettings settings = uniformStart(seed);
    settings.field = current;
    settings.start = randomStart(seed, current.halfLength(), current.halfWidth());
    LocalizationScenario scenario(settings);
    scenario.run(300);
    EXPECT_LT(scenario.symmetricPositionError(), 0.15f);
    EXPECT_LT(scenario.symmetricRotationError(), 0.05f);
  }
}

TEST(SelfLocator, RecoversAfterBeingKidnapped)
{
  for(const Compass compass : {Compass::none, Compass::synthetic})
    for(unsigned seed = 1; seed <= 5; ++seed)
    {
      SCOPED_TRACE("seed " + std::to_string(seed) + (compass == Compass::none ? ", no compass" : ", compass"));
      ScenarioSettings settings = startingAt(seed, randomStart(seed));
      settings.compass = compass;
      LocalizationScenario scenario(settings);
      scenario.run(60);
      ASSERT_LT(scenario.positionError(), 0.1f);
      scenario.kidnap(randomStart(seed + 500u));
      scenario.step();
      EXPECT_GT(scenario.positionError(), 0.5f); // it really was moved
      int recovered = -1;
      for(int frame = 0; frame < 150; ++frame)
      {
        scenario.step();
        const bool close = scenario.symmetricPositionError() < 0.2f && scenario.symmetricRotationError() < 0.1f;
        recovered = close ? (recovered < 0 ? frame : recovered) : -1;
      }
      std::cout << "[ kidnapped ] seed " << seed << (compass == Compass::none ? " without" : " with")
                << " compass: recovered after " << recovered << " frames, correct side " << scenario.correctSide()
                << ", side confidence " << scenario.sideConfidence() << "\n";
      EXPECT_GE(recovered, 0);
      if(compass == Compass::none)
      {
        // Relocalized by the symmetric percepts alone: which side is not known.
        EXPECT_LT(scenario.symmetricPositionError(), 0.1f);
        EXPECT_NEAR(scenario.sideConfidence(), 0.5f, 0.05f);
      }
      else
      {
        EXPECT_LT(scenario.positionError(), 0.1f);
        EXPECT_LT(scenario.rotationError(), 0.05f);
        EXPECT_GT(scenario.sideConfidence(), 0.9f);
      }
    }
}

TEST(SelfLocator, WithoutTheCompassAUniformStartEndsMirroredAboutAsOftenAsNot)
{
  // Every sensor model is point-symmetric, so chance alone picks the side: for 20
  // independent runs the count of correct sides is binomial(20, 1/2), and 4..16 holds
  // with probability 0.997. The side confidence knows it does not know.
  std::vector<float> confidences;
  const int correct = correctSides(20, 150, uniformStart, &confidences);
  std::cout << "[ symmetry  ] uniform start, no compass: " << correct << " of 20 on the correct side\n";
  EXPECT_GE(correct, 4);
  EXPECT_LE(correct, 16);
  for(const float confidence : confidences)
    EXPECT_NEAR(confidence, 0.5f, 0.01f);
}

TEST(SelfLocator, WithoutTheCompassAMirroredStartStaysMirrored)
{
  // Believing the mirror image of the truth from the start, it explains every percept as
  // well as the truth would, and keeps believing it; with a density present that says
  // otherwise but useOrientationPDF off (the NoCompass baseline), too.
  for(const bool densityPresent : {false, true})
  {
    const int correct = correctSides(20, 100,
                                     [&](unsigned seed)
                                     {
                                       ScenarioSettings settings = startingAt(seed, randomStart(seed).mirrored());
                                       if(densityPresent)
                                       {
                                         settings.compass = Compass::synthetic;
                                         settings.selfLocator["useOrientationPDF"] = false;
                                       }
                                       return settings;
                                     });
    std::cout << "[ symmetry  ] mirrored start, no compass" << (densityPresent ? " (density ignored)" : "") << ": "
              << correct << " of 20 on the correct side\n";
    EXPECT_EQ(correct, 0);
  }
}

TEST(SelfLocator, WithASyntheticCompassItEndsOnTheCorrectSide)
{
  std::vector<float> confidences;
  const int fromMirror = correctSides(
      20, 100,
      [](unsigned seed)
      {
        ScenarioSettings settings = startingAt(seed, randomStart(seed).mirrored());
        settings.compass = Compass::synthetic;
        return settings;
      },
      &confidences);
  const int fromUniform = correctSides(
      20, 100,
      [](unsigned seed)
      {
        ScenarioSettings settings = uniformStart(seed);
        settings.compass = Compass::synthetic;
        return settings;
      },
      &confidences);
  std::cout << "[ compass   ] synthetic density: mirrored start " << fromMirror << " of 20, uniform start "
            << fromUniform << " of 20 on the correct side\n";
  EXPECT_EQ(fromMirror, 20);
  EXPECT_EQ(fromUniform, 20);
  for(const float confidence : confidences)
    EXPECT_GT(confidence, 0.9f);
}

TEST(SelfLocator, WithTheBackgroundMatcherOnALearnedRingItEndsOnTheCorrectSide)
{
  // The density comes from matchBackground against a fully learned ring of distinct
  // histograms, seen from the SelfLocator's own last estimate (see BackgroundMatcherScene.h).
  const int correct = correctSides(8, 60,
                                   [](unsigned seed)
                                   {
                                     ScenarioSettings settings = startingAt(seed, randomStart(seed).mirrored());
                                     settings.compass = Compass::matcher;
                                     return settings;
                                   });
  std::cout << "[ compass   ] background matcher: mirrored start " << correct << " of 8 on the correct side\n";
  EXPECT_EQ(correct, 8);
}

TEST(SelfLocator, TheCompassTurnsAKnownSideOnlyWhenItKeepsContradictingIt)
{
  // A known, correct start; the density peaked at the mirror image of the truth.
  auto run = [](std::function<float(std::int64_t)> offset, int frames, float reliability = 0.85f)
  {
    ScenarioSettings settings = startingAt(2, randomStart(2));
    settings.compass = Compass::synthetic;
    settings.compassOffset = std::move(offset);
    settings.compassFloor = 1e-6f; // as sharp as the matcher's densities: mirrored probability about 1e-4
    settings.selfLocator["compassReliability"] = reliability;
    LocalizationScenario scenario(settings);
    scenario.run(frames);
    return std::pair{scenario.correctSide(), scenario.sideConfidence()};
  };
  // For 40 frames (1.3 s, longer than most runs of wrong frames in matches): not enough to
  // outweigh the start. Against a density this sharp, each frame's log-odds are clamped to
  // logit(compassReliability 0.85) = 1.73, times compassSideGain 0.1: 53 frames from the
  // saturated 0.999 (6.9) to flipBelow 0.1 (-2.2); unclamped (logit 9.2) it took 10.
  const auto [briefly, brieflyConfidence] =
      run([](std::int64_t frame) { return frame >= 30 && frame < 70 ? pi : 0.f; }, 120);
  EXPECT_TRUE(briefly);
  EXPECT_GT(brieflyConfidence, 0.9f);
  // At the episode's end: still the right side; a compass believed as sharp as its
  // density has been turned by then.
  const auto wrongFor40 = [](std::int64_t frame) { return frame >= 30 && frame < 70 ? pi : 0.f; };
  EXPECT_TRUE(run(wrongFor40, 70).first);
  EXPECT_FALSE(run(wrongFor40, 70, 0.9999f).first);
  // For good: it believes the compass.
  const auto [always, alwaysConfidence] = run([](std::int64_t frame) { return frame >= 30 ? pi : 0.f; }, 120);
  EXPECT_FALSE(always);
  EXPECT_GT(alwaysConfidence, 0.9f);
  // Peaked at neither hypothesis (90 degrees off): not evidence for either, ignored.
  const auto [neither, neitherConfidence] = run([](std::int64_t frame) { return frame >= 30 ? pi / 2.f : 0.f; }, 120);
  EXPECT_TRUE(neither);
  EXPECT_GT(neitherConfidence, 0.9f);
}

TEST(SelfLocator, TheCompassArguesOutsidePlayingOnlyOnceTheGameHasBeenPlayed)
{
  // A known, correct start; from frame 30 on the density is peaked at the mirror image.
  auto correctAfter = [](std::function<GamePhase(std::int64_t)> phase)
  {
    ScenarioSettings settings = startingAt(2, randomStart(2));
    settings.compass = Compass::synthetic;
    settings.compassOffset = [](std::int64_t frame) { return frame >= 30 ? pi : 0.f; };
    settings.phase = std::move(phase);
    LocalizationScenario scenario(settings);
    scenario.run(150);
    return scenario.correctSide();
  };
  // READY before the first PLAYING: the rules placed the robot, the side is decided.
  EXPECT_TRUE(correctAfter([](std::int64_t) { return GamePhase::ready; }));
  // READY after PLAYING (a goal): the robot walks by its own belief; the compass turns it.
  EXPECT_FALSE(correctAfter([](std::int64_t frame) { return frame < 10 ? GamePhase::playing : GamePhase::ready; }));
  // And PLAYING itself, as before.
  EXPECT_FALSE(correctAfter([](std::int64_t) { return GamePhase::playing; }));
}

TEST(SelfLocator, BeforeTheFirstPlayingTheCompassDoesNotDecideAnUndecidedBelief)
{
  // Undecided from the start, with a density peaked at the mirror image throughout (a ring
  // learned on the wrong side). Before the first PLAYING the rules keep the robot on its own
  // half, so the compass may not decide the belief; in PLAYING it does, whatever it says.
  auto confidenceAfter = [](GamePhase phase)
  {
    ScenarioSettings settings = uniformStart(3);
    settings.compass = Compass::synthetic;
    settings.compassOffset = [](std::int64_t) { return pi; };
    settings.phase = [phase](std::int64_t) { return phase; };
    LocalizationScenario scenario(settings);
    scenario.run(150);
    return scenario.sideConfidence();
  };
  EXPECT_NEAR(confidenceAfter(GamePhase::ready), 0.5f, 0.1f);
  EXPECT_GT(std::abs(confidenceAfter(GamePhase::playing) - 0.5f), 0.3f);
}

TEST(SelfLocator, AKnownStartOnTheSidelinesKeepsTheSideWithoutTheCompass)
{
  const int correct = correctSides(10, 150,
                                   [](unsigned seed)
                                   {
                                     ScenarioSettings settings;
                                     settings.seed = seed;
                                     // INITIAL: on a side line of the own half, facing the field.
                                     std::mt19937 random(seed);
                                     const float x = std::uniform_real_distribution<float>(-2.8f, -0.2f)(random);
                                     settings.start = seed % 2 ? Pose2f(-pi / 2.f, x, 2.f) : Pose2f(pi / 2.f, x, -2.f);
                                     settings.selfLocator = {{"initialPlacement", "sidelines"}};
                                     return settings;
                                   });
  EXPECT_EQ(correct, 10);
}

TEST(SelfLocator, SensorResetsFromNoisyPerceptsDoNotWearAKnownSideAway)
{
  // Percepts as a real camera with a slightly wrong camera matrix gives them: posts and
  // line points three times as noisy as the defaults, false posts now and then. The
  // likelihood keeps dropping below its long-term average, so particles keep being
  // replaced; the new ones stand on the believed side, so the belief must not fade.
  for(unsigned seed = 1; seed <= 5; ++seed)
  {
    ScenarioSettings settings;
    settings.seed = seed;
    settings.start = seed % 2 ? Pose2f(-pi / 2.f, -1.5f, 2.f) : Pose2f(pi / 2.f, -2.f, -2.f);
    settings.selfLocator = {{"initialPlacement", "sidelines"}};
    settings.oracle = {{"postBearingDeviation", 0.06f},
                       {"postDistanceDeviation", 0.15f},
                       {"lineDeviation", 0.06f},
                       {"lineDeviationPerMetre", 0.06f},
                       {"falsePostRate", 0.05f}};
    LocalizationScenario scenario(settings);
    float lowest = 1.f;
    for(int frame = 0; frame < 300; ++frame)
    {
      scenario.run(1);
      lowest = std::min(lowest, scenario.sideConfidence());
    }
    EXPECT_TRUE(scenario.correctSide()) << "seed " << seed;
    EXPECT_GE(lowest, 0.9f) << "seed " << seed; // what the BackgroundMatcher needs to learn
  }
}

namespace
{
/** The SelfLocator alone, with empty percepts: what it does with the particles is all there is. */
struct BlindSelfLocator
{
  Cycle cycle{[]
              {
                Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
                config.setOverride("selfLocator", nlohmann::json{{"initialPlacement", "uniform"}});
                return config;
              }(),
              ModulesConfig{{"OdometryData", "FrameInfo", "GameState", "OrientationPDF", "FieldDimensions",
                             "TeamSideEvidence", "GoalPercept", "LinePercept"},
                            {{"RobotPose", "SelfLocator"}, {"SideConfidence", "SelfLocator"}}}};
  double time = 0.0;

  void step(GamePhase phase, bool penalized, const Pose2f& odometry = Pose2f())
  {
    Blackboard& b = cycle.blackboard();
    time += 1.0 / 30.0;
    b.provide<FrameInfo>().time = time;
    b.provide<GameState>().phase = phase;
    b.provide<GameState>().penalized = penalized;
    b.provide<OdometryData>().odometry = odometry;
    cycle.run();
  }
  const RobotPose& pose() const { return cycle.blackboard().get<RobotPose>(); }
  float side() const { return cycle.blackboard().get<SideConfidence>().confidence; }
};
} // namespace

TEST(SelfLocator, GameStatePlacesTheRobotWhereTheRulesPutIt)
{
  BlindSelfLocator locator;
  locator.step(GamePhase::playing, false);
  EXPECT_FALSE(locator.pose().isValid); // anywhere: no estimate yet
  EXPECT_NEAR(locator.side(), 0.5f, 0.01f);

  // Back to INITIAL: on a side line of the own half (x in [-3, 0], y = +-2), facing the field.
  locator.step(GamePhase::initial, false);
  const Pose2f initial = locator.pose().pose;
  EXPECT_TRUE(locator.pose().isValid);
  EXPECT_LT(initial.translation.x(), 0.2f);
  EXPECT_GT(initial.translation.x(), -3.2f);
  EXPECT_NEAR(std::abs(initial.translation.y()), 2.f, 0.3f);
  EXPECT_NEAR(initial.rotation, initial.translation.y() > 0.f ? -pi / 2.f : pi / 2.f, 0.3f);
  EXPECT_GT(locator.side(), 0.95f);

  // Penalized: carried away; odometry while carried does not move the estimate.
  locator.step(GamePhase::playing, false);
  locator.step(GamePhase::playing, true, Pose2f(1.f, 2.f, 0.f));
  locator.step(GamePhase::playing, true, Pose2f(2.f, 4.f, 0.f));
  EXPECT_NEAR(locator.pose().pose.translation.x(), initial.translation.x(), 0.3f);
  // Where it stands meanwhile is not known: nothing may use (or learn at) the pose.
  EXPECT_FALSE(locator.pose().isValid);
  EXPECT_EQ(locator.pose().validity, 0.f);
  // Back from the penalty: on a side line level with the own penalty mark, x = -(3 - 1.8).
  locator.step(GamePhase::playing, false, Pose2f(2.f, 4.f, 0.f));
  const Pose2f back = locator.pose().pose;
  EXPECT_NEAR(back.translation.x(), -1.2f, 0.3f);
  EXPECT_NEAR(std::abs(back.translation.y()), 2.f, 0.3f);
  EXPECT_NEAR(back.rotation, back.translation.y() > 0.f ? -pi / 2.f : pi / 2.f, 0.3f);
  EXPECT_GT(locator.side(), 0.95f);
}

TEST(SelfLocator, TheTeammatesEvidenceTurnsAMirroredEstimateOver)
{
  // Believing the mirror image from the start, without the compass (it would stay so, see above).
  // The teammates say 0.5 a cycle that the estimate is mirrored: from logit(0.99) = 4.595 the belief
  // falls below flipBelow (0.1, logit -2.197) in the 14th cycle, and the particles are mirrored.
  for(unsigned seed = 1; seed <= 5; ++seed)
  {
    SCOPED_TRACE(seed);
    LocalizationScenario scenario(startingAt(seed, randomStart(seed).mirrored()));
    scenario.run(30);
    ASSERT_FALSE(scenario.correctSide());
    scenario.cycle.blackboard().provide<TeamSideEvidence>() = {0.5f, 1, 0};
    scenario.run(13);
    EXPECT_FALSE(scenario.correctSide()) << "turned before the belief fell below flipBelow";
    scenario.run(1);
    EXPECT_TRUE(scenario.correctSide());
    // No word from the team: the side stays as it was turned.
    scenario.cycle.blackboard().provide<TeamSideEvidence>() = {};
    scenario.run(60);
    EXPECT_TRUE(scenario.correctSide());
    EXPECT_LT(scenario.positionError(), 0.5f);
  }
}

TEST(SelfLocator, SameSeedSamePosesOtherSeedOtherPoses)
{
  auto trace = [](unsigned locatorSeed)
  {
    ScenarioSettings settings = uniformStart(3);
    settings.selfLocator["seed"] = locatorSeed;
    LocalizationScenario scenario(settings);
    std::vector<float> values;
    for(int frame = 0; frame < 30; ++frame)
    {
      scenario.step();
      values.push_back(scenario.pose().pose.translation.x());
      values.push_back(scenario.pose().pose.rotation);
    }
    return values;
  };
  EXPECT_EQ(trace(5), trace(5));
  EXPECT_NE(trace(5), trace(6));
}

TEST(SelfLocator, BadParametersAreNamed)
{
  // The error names the module and the key.
  for(const nlohmann::json& bad : {nlohmann::json{{"particles", 0}}, nlohmann::json{{"compassReliability", 1.0}}})
  {
    ScenarioSettings settings;
    settings.selfLocator = bad;
    const std::string key = bad.begin().key();
    try
    {
      LocalizationScenario scenario(settings);
      ADD_FAILURE() << "no error for " << bad.dump();
    }
    catch(const ConfigError& e)
    {
      EXPECT_NE(std::string(e.what()).find("selfLocator"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  ScenarioSettings unknownKey;
  unknownKey.selfLocator = {{"particle", 100}};
  EXPECT_THROW(LocalizationScenario{unknownKey}, ConfigError);
}

TEST(SelfLocator, ParticlesBeyondWhatMemoryAndTimeAllowAreAnError)
{
  // 1e9 particles ran past 3 GiB into bad_alloc; 2^32 + 1 would have been one particle.
  for(const nlohmann::json& particles : {nlohmann::json(1000000000), nlohmann::json(4294967297u)})
  {
    ScenarioSettings settings;
    settings.selfLocator = {{"particles", particles}};
    try
    {
      LocalizationScenario scenario(settings);
      ADD_FAILURE() << "no error for " << particles.dump();
    }
    catch(const ConfigError& e)
    {
      EXPECT_NE(std::string(e.what()).find("key 'particles'"), std::string::npos) << e.what();
    }
  }
}
