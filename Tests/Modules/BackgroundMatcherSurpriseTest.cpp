// The surprise gate of the background learning (BackgroundMatcherParameters::surpriseDistance):
// a crowd standing in front of some tiles for a minute leaves the model as it was; the same
// view lasting longer than lastingAfter is learned, from then on at the learning rate. The
// timings follow from the parameters by hand: nothing is learned of the surprising tiles
// before time lastingAfter after the first surprise, and after it the running average moves
// them as it moves any tile. Without the gate (the default) the
// crowd is learned at once.
#include "BackgroundMatcherScene.h"
#include "Libs/Colour/HistogramDistance.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tessera;
using namespace tessera::test;

namespace
{
struct Learner
{
  BackgroundModel model;
  std::vector<double> surprisedSince;
};

/** Observes every tile at 10 Hz from `from` to `to` (s): the background, tiles 0..7 showing `crowd` instead if it is
 * set. */
void observe(Learner& run, const BackgroundWall& wall, const std::vector<ColourHistogram>& background,
             const std::vector<ColourHistogram>* crowd, double from, double to,
             const BackgroundMatcherParameters& parameters)
{
  View view;
  view.tiles.isValid = view.histograms.isValid = true;
  for(const WallTile& tile : wall.tiles)
    view.tiles.tiles.push_back({tile.index, tile.row, tile.column, {}, 0.f, 5.f});
  for(double time = from; time < to - 1e-9; time += 0.1)
  {
    view.histograms.histograms = background;
    if(crowd)
      for(std::size_t i = 0; i < 8; ++i)
        view.histograms.histograms[i] = (*crowd)[i];
    learnBackground(run.model, view.tiles, view.histograms, time, parameters, &run.surprisedSince);
  }
}

/** Hellinger form: float rounding alone leaves up to 4e-4 between equal histograms; one
    learning step of r = 0.05 towards the crowd (distance > 0.3) moves a tile by roughly 0.05 * 0.3 / 2. */
float distanceToTruth(const BackgroundModel& model, const std::vector<ColourHistogram>& truth, std::size_t tile)
{
  return bhattacharyyaDistance(model.tiles[tile].histogram, truth[tile]);
}
} // namespace

TEST(BackgroundSurprise, CrowdThatLeavesIsNotLearnedALastingChangeIs)
{
  const BackgroundWall wall = circularWall(32, 1);
  const std::vector<ColourHistogram> background = randomBackground(wall, 3), people = randomBackground(wall, 4);
  for(std::size_t i = 0; i < 8; ++i)
    ASSERT_GT(bhattacharyyaDistance(background[i], people[i]), 0.3f) << "the crowd must look different";
  BackgroundMatcherParameters parameters;
  parameters.surpriseDistance = 0.3f;
  parameters.lastingAfter = 120.f;

  Learner gated{learnedModel(wall, background), {}};
  observe(gated, wall, background, &people, 0.0, 60.0, parameters); // a minute of a crowd
  for(std::size_t i = 0; i < 8; ++i)
    EXPECT_LT(distanceToTruth(gated.model, background, i), 1e-3f) << "tile " << i;
  observe(gated, wall, background, nullptr, 60.0, 70.0, parameters); // gone again: the stretch ends
  for(std::size_t i = 0; i < 8; ++i)
    EXPECT_LT(gated.surprisedSince[i], 0.0);

  // A lasting change: surprising from 70 s on, learned from 190 s on. At 189.9 s not yet;
  // 10 s later (100 observations: the tiles, seen 10 times, take the plain mean up to 20,
  // half-way, then r = 0.05 for 90 more) 0.5 * 0.95^90 = 0.5 % of the way is left.
  observe(gated, wall, background, &people, 70.0, 190.0, parameters);
  for(std::size_t i = 0; i < 8; ++i)
    EXPECT_LT(distanceToTruth(gated.model, background, i), 1e-3f) << "tile " << i;
  observe(gated, wall, background, &people, 190.0, 200.0, parameters);
  for(std::size_t i = 0; i < 8; ++i)
    EXPECT_LT(distanceToTruth(gated.model, people, i), 0.05f) << "tile " << i;
  // The unoccluded tiles stay what they were throughout.
  for(std::size_t i = 8; i < background.size(); ++i)
    EXPECT_LT(distanceToTruth(gated.model, background, i), 1e-3f);

  // Without the gate a minute of the crowd is learned as the background.
  Learner plain{learnedModel(wall, background), {}};
  observe(plain, wall, background, &people, 0.0, 60.0, BackgroundMatcherParameters{});
  for(std::size_t i = 0; i < 8; ++i)
    EXPECT_LT(distanceToTruth(plain.model, people, i), 0.05f);
}
