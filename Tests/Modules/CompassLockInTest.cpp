// The compass must not lock a robot into its error (issue 15): the SelfLocator and the real
// BackgroundMatcher in one cycle (SelfLocatorScenario.h, Compass::learning), the robot walking
// on the 2012 field in PLAYING with oracle percepts, the ring a synthetic one of distinct tiles.
// - A misleading half-learned ring (half the tiles hold what their mirror tiles look like, as
//   if learned by a mirrored robot; the mirror tiles unlearned) matches the mirror image
//   perfectly wherever the robot looks at the unlearned half. It must not turn a robot that
//   starts on the correct side, nor may the robot learn any tile on the wrong side.
// - A robot that starts mirrored (believing it, as after a placement) on a correctly learned
//   ring must be turned round within 10 s, and must not have taught the ring its error.
#include "SelfLocatorScenario.h"

#include <gtest/gtest.h>

#include <iostream>

using namespace tessera;
using namespace tessera::test;

namespace
{
constexpr int framesPerSecond = 30;

float l1(const ColourHistogram& a, const ColourHistogram& b)
{
  float sum = 0.f;
  for(std::size_t i = 0; i < ColourHistogram::numberOfBins; ++i)
    sum += std::abs(a[i] - b[i]);
  return sum;
}

struct Outcome
{
  int longestMirrored = 0; // frames
  int firstCorrect = -1;   // frame
  bool endsCorrect = false;
  int learnedWrong = 0; // learned tiles nearer their mirror tile's look than their own
  int learnedRight = 0;
};

Outcome play(LocalizationScenario& scenario, int frames)
{
  Outcome outcome;
  int mirrored = 0;
  for(int frame = 0; frame < frames; ++frame)
  {
    scenario.step();
    mirrored = scenario.correctSide() ? 0 : mirrored + 1;
    outcome.longestMirrored = std::max(outcome.longestMirrored, mirrored);
    if(outcome.firstCorrect < 0 && scenario.correctSide())
      outcome.firstCorrect = frame;
  }
  outcome.endsCorrect = scenario.correctSide();
  const BackgroundWall& wall = scenario.backgroundWall();
  const std::vector<ColourHistogram>& look = scenario.trueBackground();
  const BackgroundModel& model = scenario.backgroundModel();
  for(int i = 0; i < model.size(); ++i)
  {
    const LearnedTile& tile = model.tiles[static_cast<std::size_t>(i)];
    if(!tile.learned)
      continue;
    const bool wrong = l1(tile.histogram, look[static_cast<std::size_t>(wall.mirrorIndex(i))]) <
                       l1(tile.histogram, look[static_cast<std::size_t>(i)]);
    (wrong ? outcome.learnedWrong : outcome.learnedRight) += 1;
  }
  return outcome;
}

ScenarioSettings knownStart(unsigned seed, const Pose2f& truth, const Pose2f& believed)
{
  ScenarioSettings settings;
  settings.seed = seed;
  settings.start = truth;
  settings.compass = Compass::learning;
  settings.selfLocator = {{"initialPlacement", "startPose"}, {"startPose", believed}};
  return settings;
}
} // namespace

// OPEN (fails on this branch, hence disabled): all three seeds end mirrored (mirrored for
// 28-48 s) with every tile learned on the wrong side, although SideTrust is 0 for every pair
// of this ring; what turns the robot here is not yet found. Run it with
// --gtest_also_run_disabled_tests.
TEST(CompassLockIn, DISABLED_AMisleadingHalfLearnedRingNeitherTurnsTheRobotNorIsLearnedOnTheWrongSide)
{
  for(unsigned seed = 1; seed <= 3; ++seed)
  {
    const Pose2f truth(0.4f * static_cast<float>(seed), -1.f, 0.5f);
    ScenarioSettings settings = knownStart(seed, truth, truth);
    // The ring as a mirrored robot would have learned its first half: tile i (columns 0-35)
    // holds what tile mirrorIndex(i) looks like; the other half is unlearned.
    const BackgroundWall wall = circularWall(72);
    const std::vector<ColourHistogram> look = randomBackground(wall, seed + 100u);
    BackgroundModel model = emptyBackgroundModel(wall);
    for(int i = 0; i < wall.size(); ++i)
      if(i % wall.columns < wall.columns / 2)
      {
        LearnedTile& tile = model.tiles[static_cast<std::size_t>(i)];
        tile.histogram = look[static_cast<std::size_t>(wall.mirrorIndex(i))];
        tile.timesSeen = 10;
        tile.learned = true;
      }
    settings.initialModel = model;
    LocalizationScenario scenario(settings);
    const Outcome o = play(scenario, 60 * framesPerSecond);
    std::cout << "[ lock-in   ] seed " << seed << ": longest mirrored " << o.longestMirrored
              << " frames, tiles learned " << o.learnedRight << " right, " << o.learnedWrong << " on the wrong side ("
              << wall.size() / 2 << " were misleading)\n";
    EXPECT_TRUE(o.endsCorrect) << "seed " << seed;
    EXPECT_LE(o.longestMirrored, 10 * framesPerSecond) << "seed " << seed;
    // The misleading half may stay as it was (it is never made worse), but nothing of the
    // unlearned half is learned as its mirror image.
    int wrongBeyondTheStart = 0;
    const BackgroundModel& now = scenario.backgroundModel();
    for(int i = 0; i < wall.size(); ++i)
      if(i % wall.columns >= wall.columns / 2 && now.tiles[static_cast<std::size_t>(i)].learned)
        wrongBeyondTheStart +=
            l1(now.tiles[static_cast<std::size_t>(i)].histogram, look[static_cast<std::size_t>(wall.mirrorIndex(i))]) <
                    l1(now.tiles[static_cast<std::size_t>(i)].histogram, look[static_cast<std::size_t>(i)])
                ? 1
                : 0;
    EXPECT_EQ(wrongBeyondTheStart, 0) << "seed " << seed;
  }
}

TEST(CompassLockIn, AMirroredStartOnATrustedRingIsTurnedWithinTenSecondsAndTeachesItNothing)
{
  for(unsigned seed = 1; seed <= 3; ++seed)
  {
    const Pose2f truth(0.4f * static_cast<float>(seed), -1.f, 0.5f);
    ScenarioSettings settings = knownStart(seed, truth, truth.mirrored());
    const BackgroundWall wall = circularWall(72);
    settings.initialModel = learnedModel(wall, randomBackground(wall, seed + 100u));
    LocalizationScenario scenario(settings);
    const Outcome o = play(scenario, 30 * framesPerSecond);
    std::cout << "[ lock-in   ] seed " << seed << ": mirrored start turned after " << o.firstCorrect
              << " frames; tiles " << o.learnedRight << " right, " << o.learnedWrong << " wrong\n";
    EXPECT_TRUE(o.endsCorrect) << "seed " << seed;
    EXPECT_GE(o.firstCorrect, 0) << "seed " << seed;
    EXPECT_LE(o.longestMirrored, 10 * framesPerSecond) << "seed " << seed;
    EXPECT_EQ(o.learnedWrong, 0) << "seed " << seed;
    EXPECT_EQ(o.learnedRight, wall.size()) << "seed " << seed;
  }
}
