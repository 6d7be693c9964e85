// Histogram distances and coarsening against numbers worked out by hand.
#include "Libs/Colour/HistogramDistance.h"
#include "Libs/Colour/HistogramCoarsening.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

using namespace tessera;

namespace
{
ColourHistogram histogram(std::initializer_list<std::pair<std::size_t, float>> bins, float pixels = 100.f)
{
  ColourHistogram h;
  for(const auto& [bin, value] : bins)
    h[bin] = value;
  h.pixelCount = pixels;
  return h;
}
} // namespace

TEST(HistogramDistance, HalfOverlap)
{
  // a = (0.5, 0.5, 0, ...), b = (0.5, 0, 0.5, ...)
  const ColourHistogram a = histogram({{0, 0.5f}, {1, 0.5f}});
  const ColourHistogram b = histogram({{0, 0.5f}, {2, 0.5f}});
  EXPECT_FLOAT_EQ(chiSquareDistance(a, b), 1.f);                 // 0.25 / 0.5 + 0.25 / 0.5
  EXPECT_FLOAT_EQ(l1Distance(a, b), 1.f);                        // 0.5 + 0.5
  EXPECT_FLOAT_EQ(intersectionDistance(a, b), 0.5f);             // 1 - 0.5
  EXPECT_FLOAT_EQ(bhattacharyyaDistance(a, b), std::sqrt(0.5f)); // sqrt(1 - sqrt(0.25))
}

TEST(HistogramDistance, EqualAndDisjoint)
{
  const ColourHistogram a = histogram({{3, 0.25f}, {7, 0.75f}});
  const ColourHistogram b = histogram({{4, 1.f}});
  for(HistogramDistance kind : {HistogramDistance::chiSquare, HistogramDistance::bhattacharyya,
                                HistogramDistance::intersection, HistogramDistance::l1})
    EXPECT_NEAR(histogramDistance(kind, a, a), 0.f, 1e-6f);
  EXPECT_FLOAT_EQ(chiSquareDistance(a, b), 2.f);
  EXPECT_FLOAT_EQ(l1Distance(a, b), 2.f);
  EXPECT_FLOAT_EQ(intersectionDistance(a, b), 1.f);
  EXPECT_FLOAT_EQ(bhattacharyyaDistance(a, b), 1.f);
  // Symmetric; an empty histogram is far from everything but another empty one.
  EXPECT_FLOAT_EQ(chiSquareDistance(b, a), 2.f);
  const ColourHistogram empty;
  EXPECT_FLOAT_EQ(bhattacharyyaDistance(empty, a), 1.f);
  EXPECT_FLOAT_EQ(intersectionDistance(empty, a), 1.f);
  EXPECT_FLOAT_EQ(chiSquareDistance(empty, a), 1.f); // sum of a's bins
  EXPECT_FLOAT_EQ(bhattacharyyaDistance(empty, empty), 0.f);
}

TEST(HistogramDistance, NamesInJson)
{
  EXPECT_EQ(nlohmann::json(HistogramDistance::bhattacharyya), "bhattacharyya");
  EXPECT_EQ(nlohmann::json("chiSquare").get<HistogramDistance>(), HistogramDistance::chiSquare);
}

TEST(HistogramDistance, ManyAtOnceAreExactlyTheOnesOneByOne)
{
  // Random histograms with empty ones, zero bins and equal pairs among them: the
  // bin-by-bin form must give bit for bit what the single distance gives, for every kind.
  std::mt19937 random(3);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  auto randomHistogram = [&]
  {
    ColourHistogram h;
    if(random() % 8 == 0)
      return h; // empty
    float sum = 0.f;
    for(float& bin : h.bins)
      sum += bin = random() % 3 == 0 ? 0.f : unit(random);
    for(float& bin : h.bins)
      bin /= sum;
    h.pixelCount = 100.f;
    return h;
  };
  std::vector<ColourHistogram> others;
  for(int c = 0; c < 37; ++c)
    others.push_back(randomHistogram());
  others.push_back(others.front());
  const std::vector<float> bins = binMajor(others);
  for(const HistogramDistance kind : {HistogramDistance::chiSquare, HistogramDistance::bhattacharyya,
                                      HistogramDistance::intersection, HistogramDistance::l1})
    for(int trial = 0; trial < 20; ++trial)
    {
      const ColourHistogram a = trial == 0 ? ColourHistogram{} : trial == 1 ? others.front() : randomHistogram();
      std::vector<float> distances(others.size(), -1.f);
      histogramDistances(kind, a, bins.data(), others.size(), distances.data());
      for(std::size_t c = 0; c < others.size(); ++c)
      {
        const float expected = histogramDistance(kind, a, others[c]);
        EXPECT_EQ(std::memcmp(&distances[c], &expected, sizeof(float)), 0)
            << nlohmann::json(kind) << " trial " << trial << " histogram " << c << ": " << distances[c] << " vs "
            << expected;
      }
    }
}

TEST(HistogramCoarsening, MergeWeighsByPixelCount)
{
  // 100 white pixels and 300 pixels half black, half bin 5: 400 pixels, 100 white,
  // 150 black, 150 in bin 5.
  const ColourHistogram merged = mergeHistograms(
      std::vector<ColourHistogram>{histogram({{1, 1.f}}, 100.f), histogram({{0, 0.5f}, {5, 0.5f}}, 300.f)});
  EXPECT_FLOAT_EQ(merged.pixelCount, 400.f);
  EXPECT_FLOAT_EQ(merged[1], 0.25f);
  EXPECT_FLOAT_EQ(merged[0], 0.375f);
  EXPECT_FLOAT_EQ(merged[5], 0.375f);
  EXPECT_EQ(mergeHistograms({}).pixelCount, 0.f);
}

TEST(HistogramCoarsening, OnlyWholeCoarseTiles)
{
  // Fine columns 3, 4, 5 of row 0 and 4 of row 1, factor 2: coarse (0, 2) = fine 4 + 5 is
  // whole; coarse (0, 1) lacks fine 2, coarse (1, 2) lacks fine 5.
  const std::vector<PlacedHistogram> fine{{0, 3, histogram({{0, 1.f}})},
                                          {0, 4, histogram({{1, 1.f}}, 100.f)},
                                          {1, 4, histogram({{2, 1.f}})},
                                          {0, 5, histogram({{2, 1.f}}, 300.f)}};
  const auto coarse = coarsenTiles(fine, 2);
  ASSERT_EQ(coarse.size(), 1u);
  EXPECT_EQ(coarse[0].row, 0);
  EXPECT_EQ(coarse[0].column, 2);
  EXPECT_FLOAT_EQ(coarse[0].histogram[1], 0.25f);
  EXPECT_FLOAT_EQ(coarse[0].histogram[2], 0.75f);
  EXPECT_EQ(coarsenTiles(fine, 1).size(), 4u);
  EXPECT_THROW(coarsenTiles(fine, 0), std::invalid_argument);
  // Wrapping columns (e.g. 0 after the last) group by column / factor like any other.
  const std::vector<PlacedHistogram> wrap{
      {0, 7, histogram({{0, 1.f}})}, {0, 0, histogram({{0, 1.f}})}, {0, 1, histogram({{1, 1.f}})}};
  const auto wrapped = coarsenTiles(wrap, 2);
  ASSERT_EQ(wrapped.size(), 1u);
  EXPECT_EQ(wrapped[0].column, 0);
}

TEST(HistogramCoarsening, Ring)
{
  // 2 rows of 4 columns, factor 2: 2 rows of 2; coarse (1, 1) = fine 6 + 7.
  std::vector<ColourHistogram> ring;
  for(std::size_t i = 0; i < 8; ++i)
    ring.push_back(histogram({{i, 1.f}}, 10.f * static_cast<float>(i + 1)));
  const auto coarse = coarsenRing(ring, 4, 2);
  ASSERT_EQ(coarse.size(), 4u);
  EXPECT_FLOAT_EQ(coarse[3].pixelCount, 150.f);
  EXPECT_FLOAT_EQ(coarse[3][6], 70.f / 150.f);
  EXPECT_FLOAT_EQ(coarse[3][7], 80.f / 150.f);
  EXPECT_THROW(coarsenRing(ring, 4, 3), std::invalid_argument);
  EXPECT_THROW(coarsenRing(ring, 3, 1), std::invalid_argument);
}
