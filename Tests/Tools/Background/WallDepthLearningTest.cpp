// WallDepthLearning: the error of a depth weighted by the baseline (hand-worked), and on a
// synthetic venue, a background on a cylinder whose colour turns with azimuth, the depth of
// every column recovered from where the views' rays meet the cylinder (worked out by ray
// intersection in this test, independently of the learner).
#include "Tools/Background/WallDepthLearning.h"

#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tessera;

namespace
{
/** A model of one row, `columns` columns around a circle, at the given depths, nothing learned. */
BackgroundModel circleModel(int columns, const std::vector<float>& scales)
{
  BackgroundModel model;
  model.rows = 1;
  model.columns = columns;
  model.depthScales = scales;
  model.tiles.resize(static_cast<std::size_t>(columns));
  model.columnDepth.assign(static_cast<std::size_t>(columns), 0);
  model.depthTiles.resize(scales.size() * static_cast<std::size_t>(columns));
  return model;
}

ColourHistogram histogramOf(std::initializer_list<std::pair<std::size_t, float>> bins)
{
  ColourHistogram h;
  for(const auto& [bin, mass] : bins)
    h.bins[bin] = mass;
  h.pixelCount = 100.f;
  return h;
}

VisibleTile tileAt(int column, int depth)
{
  VisibleTile tile;
  tile.index = column;
  tile.column = column;
  tile.depth = depth;
  return tile;
}
} // namespace

TEST(WallDepthLearning, AViewWeighsByHowFarFromWhereTheTileWasLearnedItWasTaken)
{
  BackgroundModel model = circleModel(2, {1.f, 2.f});
  WallDepthLearningParameters parameters; // baseline 1 m, forgetting 0.01
  const DepthLearningRules rules;         // Bhattacharyya, rate 0.05
  BackgroundTiles tiles;
  tiles.probeDepths = {1};
  tiles.probes = {tileAt(0, 1)};
  TileHistograms histograms;

  // First view, all in bin 0, from the centre: no error yet, the tile learned from (0, 0).
  histograms.probeHistograms = {histogramOf({{0, 1.f}})};
  learnWallDepths(model, tiles, histograms, Eigen::Vector2f(0.f, 0.f), 0.0, parameters, rules);
  // Second view, half in bin 0 and half in bin 1, from 0.5 m away: weight 0.5, distance
  // sqrt(1 - sqrt(1 * 0.5)) = 0.5412; the mean of two views (rate 1/2) moves taughtFrom to 0.25.
  histograms.probeHistograms = {histogramOf({{0, 0.5f}, {1, 0.5f}})};
  learnWallDepths(model, tiles, histograms, Eigen::Vector2f(0.5f, 0.f), 0.1, parameters, rules);
  const DepthTile& t = model.depthTile(1, 0);
  EXPECT_EQ(t.timesSeen, 2);
  EXPECT_NEAR(t.weight, 0.5f, 1e-6f);
  EXPECT_NEAR(t.error, 0.5f * std::sqrt(1.f - std::sqrt(0.5f)), 1e-5f);
  EXPECT_NEAR(t.taughtFrom.x(), 0.25f, 1e-6f);
  EXPECT_NEAR(t.histogram[0], 0.75f, 1e-6f);
  // The other depth learned nothing; the tile of another depth's probe frame is not taught here.
  EXPECT_EQ(model.depthTile(0, 0).timesSeen, 0);
  tiles.probeDepths = {0};
  learnWallDepths(model, tiles, histograms, Eigen::Vector2f(0.5f, 0.f), 0.2, parameters, rules);
  EXPECT_EQ(model.depthTile(0, 0).timesSeen, 0);
  EXPECT_EQ(model.depthTile(1, 0).timesSeen, 2);
}

namespace
{
/** 14 bins of a circular bump that turns with the azimuth: every azimuth its own histogram. */
ColourHistogram colourAt(float azimuth)
{
  ColourHistogram h;
  float sum = 0.f;
  for(std::size_t b = 0; b < ColourHistogram::numberOfBins; ++b)
  {
    h.bins[b] = std::exp(3.f * std::cos(azimuth - 2.f * pi * static_cast<float>(b) / 14.f));
    sum += h.bins[b];
  }
  for(float& bin : h.bins)
    bin /= sum;
  h.pixelCount = 500.f;
  return h;
}

/** Where the ray from `from` through `through` leaves a cylinder of `radius` round the centre: its azimuth. */
float azimuthOnCylinder(const Eigen::Vector2f& from, const Eigen::Vector2f& through, float radius)
{
  const Eigen::Vector2f d = (through - from).normalized();
  const float b = from.dot(d), c = from.squaredNorm() - radius * radius;
  const float t = -b + std::sqrt(b * b - c);
  const Eigen::Vector2f hit = from + t * d;
  return std::atan2(hit.y(), hit.x());
}

/** Learns a 16-column wall of radius 4 m, depths 1, 1.5, 2, 3, on a cylinder of `radius`; the columns' depths. */
std::vector<int> learnOnACylinder(float radius, int frames)
{
  constexpr int columns = 16;
  constexpr float wallRadius = 4.f;
  const std::vector<float> scales = {1.f, 1.5f, 2.f, 3.f};
  BackgroundModel model = circleModel(columns, scales);
  const WallDepthLearningParameters parameters;
  const DepthLearningRules rules;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coordinate(-2.5f, 2.5f);
  for(int frame = 0; frame < frames; ++frame)
  {
    const Eigen::Vector2f position(coordinate(random), coordinate(random));
    BackgroundTiles tiles;
    TileHistograms histograms;
    const int probed = frame % static_cast<int>(scales.size());
    tiles.probeDepths = {probed};
    const auto seen = [&](int column, int depth)
    {
      const float angle = 2.f * pi * static_cast<float>(column) / columns;
      const Eigen::Vector2f centre =
          scales[static_cast<std::size_t>(depth)] * wallRadius * Eigen::Vector2f(std::cos(angle), std::sin(angle));
      return colourAt(azimuthOnCylinder(position, centre, radius));
    };
    for(int column = 0; column < columns; ++column)
    {
      const int depth = model.depthOf(column);
      tiles.tiles.push_back(tileAt(column, depth));
      histograms.histograms.push_back(seen(column, depth));
      if(depth != probed)
      {
        tiles.probes.push_back(tileAt(column, probed));
        histograms.probeHistograms.push_back(seen(column, probed));
      }
    }
    learnWallDepths(model, tiles, histograms, position, 0.1 * frame, parameters, rules);
  }
  return model.columnDepth;
}
} // namespace

TEST(WallDepthLearning, RecoversTheDepthOfABackgroundTwiceAsFarAsTheWall)
{
  // The cylinder at 8 m: depth 2 (scale 2) in every column.
  EXPECT_EQ(learnOnACylinder(8.f, 800), std::vector<int>(16, 2));
}

TEST(WallDepthLearning, RecoversTheDepthOfABackgroundThreeTimesAsFar)
{
  EXPECT_EQ(learnOnACylinder(12.f, 800), std::vector<int>(16, 3));
}

TEST(WallDepthLearning, AWallWhereTheBackgroundIsStays)
{
  EXPECT_EQ(learnOnACylinder(4.f, 800), std::vector<int>(16, 0));
}
