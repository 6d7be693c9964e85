// SideTrust on hand-worked numbers, with the L1 distance: histograms of one bin each (two
// different ones are 2 apart) and an observation of 3/4 in one bin and 1/4 in another (1/2
// from the first, 3/2 from the second). Then CompassModel's rules: a density without trust
// is ignored, and a trusted one mixed with a flat one by its trust.
#include "Modules/Modeling/BackgroundMatcher/SideTrust.h"
#include "BackgroundMatcherScene.h"
#include "Framework/ConfigError.h"
#include "Modules/Modeling/SelfLocator/CompassModel.h"

#include <gtest/gtest.h>

using namespace tessera;
using namespace tessera::test;

namespace
{
ColourHistogram bins(std::initializer_list<std::pair<std::size_t, float>> shares)
{
  ColourHistogram histogram;
  for(const auto& [bin, share] : shares)
    histogram.bins[bin] = share;
  histogram.pixelCount = 100.f;
  return histogram;
}

/** Four columns, one row: tile 0's mirror is tile 2, tile 1's is tile 3. */
struct FourTiles
{
  FourTiles()
  {
    model = emptyBackgroundModel(wall);
    for(std::size_t i = 0; i < 4; ++i)
    {
      model.tiles[i].histogram = bins({{i, 1.f}});
      model.tiles[i].learned = true;
      model.tiles[i].timesSeen = 10;
    }
  }

  /** Tiles 0 and 1 in view, seen as `first` and `second`. */
  SideTrust trust(const ColourHistogram& first, const ColourHistogram& second) const
  {
    BackgroundTiles tiles;
    tiles.isValid = true;
    for(int i = 0; i < 2; ++i)
    {
      VisibleTile tile;
      tile.index = tile.column = i;
      tiles.tiles.push_back(tile);
    }
    TileHistograms histograms;
    histograms.isValid = true;
    histograms.histograms = {first, second};
    return sideTrust(model, wall, tiles, histograms, HistogramDistance::l1);
  }

  BackgroundWall wall = circularWall(4, 1);
  BackgroundModel model;
};
} // namespace

TEST(SideTrust, ATileUnlikeItsMirrorSeenAsLearnedIsFullyTrusted)
{
  const FourTiles ring;
  const SideTrust t = ring.trust(bins({{0, 1.f}}), bins({{1, 1.f}}));
  EXPECT_FLOAT_EQ(t.coverage, 1.f);
  EXPECT_FLOAT_EQ(t.contrast, 2.f);
  EXPECT_FLOAT_EQ(t.mismatch, 0.f);
  EXPECT_FLOAT_EQ(t.trust, 1.f);
}

TEST(SideTrust, AnObservationBetweenTheTwoLeavesTheShareOfContrastItDoesNotUseUp)
{
  const FourTiles ring;
  // Tile 0 seen 3/4 as itself, 1/4 as its mirror (tile 2): 1/2 from the nearer; tile 1 exact.
  // Mismatch (0.5 + 0) / 2 = 0.25; trust (2 - 0.25) / 2 = 0.875.
  const SideTrust t = ring.trust(bins({{0, 0.75f}, {2, 0.25f}}), bins({{1, 1.f}}));
  EXPECT_FLOAT_EQ(t.mismatch, 0.25f);
  EXPECT_FLOAT_EQ(t.trust, 0.875f);
  // Seen 3/4 as the mirror: the same distance from the nearer, the same trust (the trust is
  // not which side, only whether the ring can tell).
  EXPECT_FLOAT_EQ(ring.trust(bins({{2, 0.75f}, {0, 0.25f}}), bins({{1, 1.f}})).trust, 0.875f);
  // Something neither tile is (a crowd in front): 2 from both, no trust left.
  EXPECT_FLOAT_EQ(ring.trust(bins({{7, 1.f}}), bins({{7, 1.f}})).trust, 0.f);
}

TEST(SideTrust, AHalfLearnedPairCountsForNothing)
{
  FourTiles ring;
  ring.model.tiles[3].learned = false; // tile 1's mirror
  const SideTrust t = ring.trust(bins({{0, 1.f}}), bins({{1, 1.f}}));
  EXPECT_FLOAT_EQ(t.coverage, 0.5f);
  EXPECT_FLOAT_EQ(t.trust, 0.5f);
  ring.model.tiles[2].learned = false;
  EXPECT_FLOAT_EQ(ring.trust(bins({{0, 1.f}}), bins({{1, 1.f}})).trust, 0.f);
  // An empty observation (nothing of the tile in the image) is not a tile seen.
  ring.model.tiles[2].learned = true;
  EXPECT_FLOAT_EQ(ring.trust(bins({{0, 1.f}}), ColourHistogram{}).coverage, 1.f);
}

TEST(SideTrust, AUniformVenueIsNotTrusted)
{
  FourTiles ring;
  for(LearnedTile& tile : ring.model.tiles)
    tile.histogram = bins({{5, 1.f}});
  const SideTrust t = ring.trust(bins({{5, 1.f}}), bins({{5, 1.f}}));
  EXPECT_FLOAT_EQ(t.coverage, 1.f);
  EXPECT_FLOAT_EQ(t.contrast, 0.f);
  EXPECT_FLOAT_EQ(t.trust, 0.f);
}

TEST(CompassModel, ADensityWithoutTrustIsIgnored)
{
  CompassModel compass;
  OrientationPDF pdf;
  pdf.density.fill(0.f);
  pdf.density[0] = 1.f;
  pdf.peak = 0.f;
  pdf.informativeness = 1.f;
  pdf.isValid = true;
  pdf.sideTrust = 0.19f; // below the default minSideTrust 0.2
  EXPECT_FALSE(compass.usable(pdf, std::nullopt));
  pdf.sideTrust = 0.2f;
  EXPECT_TRUE(compass.usable(pdf, std::nullopt));
}

TEST(CompassModel, ATrustedDensityIsMixedWithAFlatOneByItsTrust)
{
  CompassModel compass; // floor 0.1, window 90 degrees (181 bins)
  OrientationPDF pdf;
  pdf.density.fill(0.f);
  pdf.density[0] = 1.f;
  pdf.sideTrust = 0.5f;
  compass.prepare(pdf);
  // Evidence: 0.5 + 0.5 / 360 at 0 degrees, 0.5 / 360 elsewhere.
  EXPECT_FLOAT_EQ(compass.evidence()[0], 0.5f + 0.5f / 360.f);
  EXPECT_FLOAT_EQ(compass.evidence()[180], 0.5f / 360.f);
  // Facing 0: window mass 0.5 + 0.5 * 181 / 360 against the flat 181 / 360, so the weight is
  // 0.1 + 0.9 * (0.5 * 360 / 181 + 0.5) = 1.44503; facing 180 degrees: 0.1 + 0.9 * 0.5 = 0.55.
  EXPECT_NEAR(compass.factor(0.f), 1.445028f, 1e-4f);
  EXPECT_NEAR(compass.factor(pi), 0.55f, 1e-4f);
  // Fully trusted: 0.1 + 0.9 * 360 / 181 at 0, the floor at 180 degrees.
  pdf.sideTrust = 1.f;
  compass.prepare(pdf);
  EXPECT_NEAR(compass.factor(0.f), 1.890055f, 1e-4f);
  EXPECT_NEAR(compass.factor(pi), 0.1f, 1e-4f);
}

TEST(CompassModel, ParametersOutOfRangeAreNamed)
{
  CompassParameters parameters;
  parameters.minSideTrust = 1.5f;
  try
  {
    parameters.validate();
    FAIL() << "minSideTrust 1.5 accepted";
  }
  catch(const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("'minSideTrust'"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CompassParameters{}.validate());
}
