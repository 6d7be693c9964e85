// The ring alignment DP on cases small enough to work out by hand, and on random ones
// against an enumeration of every alignment.
#include "Libs/Matching/RingAlignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <vector>

using namespace tessera;

namespace
{
constexpr int columns = 6;

/** Costs 0 where observed tile j meets ring column matches[j], 1 elsewhere. */
ObservedRun runMatching(std::vector<int> expected, std::vector<int> matches)
{
  ObservedRun run;
  run.expectedColumns = std::move(expected);
  run.costs.assign(run.expectedColumns.size() * columns, 1.f);
  for(std::size_t j = 0; j < matches.size(); ++j)
    if(matches[j] >= 0)
      run.costs[j * columns + static_cast<std::size_t>(matches[j])] = 0.f;
  return run;
}

std::vector<float> align(const ObservedRun& run, const AlignmentPenalties& penalties)
{
  std::vector<float> costs(columns, 0.f);
  addAlignmentCosts(run, columns, penalties, costs);
  return costs;
}

void expectCosts(const std::vector<float>& actual, const std::vector<float>& expected)
{
  ASSERT_EQ(actual.size(), expected.size());
  for(std::size_t d = 0; d < expected.size(); ++d)
    EXPECT_NEAR(actual[d], expected[d], 1e-6f) << "offset " << d;
}

const AlignmentPenalties penalties{.occlusion = 0.5f, .ringSkip = 0.2f, .maxShift = 1};
} // namespace

TEST(RingAlignment, ExactRunCostsNothingAtItsOffsetAndDriftNextToIt)
{
  // Tiles expected at columns 0, 1, 2 really show 2, 3, 4: offset 2. Offsets 1 and 3 reach
  // the same matches by drifting one tile from the start (0.2); elsewhere the cheapest is
  // to call all three occluded (3 * 0.5), as any match costs 1.
  expectCosts(align(runMatching({0, 1, 2}, {2, 3, 4}), penalties), {1.5f, 0.2f, 0.f, 0.2f, 1.5f, 1.5f});
}

TEST(RingAlignment, OccludedTileCostsThePenaltyAndKeepsTheOffset)
{
  // The middle tile shows an occluder (costs 1 everywhere): occluded, 0.5, at offset 2.
  // Offset 1: drift 0.2 + 0 + 0.5 + 0 = 0.7; the other offsets: 1.5.
  expectCosts(align(runMatching({0, 1, 2}, {2, -1, 4}), penalties), {1.5f, 0.7f, 0.5f, 0.7f, 1.5f, 1.5f});
}

TEST(RingAlignment, SkippedRingTileCostsOneDrift)
{
  // True columns 2, 4, 5: ring tile 3 falls between two observed tiles (parallax).
  // Offset 2: 0, drift to +1 (0.2), 0 -> 0.2.
  // Offset 3: drift -1 at the start (0.2), 0, back to 0 (0.2), 0 -> 0.4.
  // Offset 4: tile 0 occluded (0.5; its band is columns 3-5), tile 1 at column 4 with
  //   drift -1 (0.2), tile 2 at column 5, still -1 -> 0.7.
  // Offset 1: drift +1 (0.2) to column 2; tile 1's band (1-3) and tile 2's reachable
  //   column (4) miss: two occlusions -> 1.2.
  // Offsets 5, 0: no match reachable, three occlusions -> 1.5.
  expectCosts(align(runMatching({0, 1, 2}, {2, 4, 5}), penalties), {1.5f, 1.2f, 0.2f, 0.4f, 0.7f, 1.5f});
}

TEST(RingAlignment, WrapsAroundTheRingAndAddsToWhatIsThere)
{
  // Expected columns 5, 0 (wrapping) showing 1, 2: offset 2.
  ObservedRun run = runMatching({5, 0}, {1, 2});
  std::vector<float> costs(columns, 10.f);
  addAlignmentCosts(run, columns, penalties, costs);
  // Offsets 1 and 3: 0.2 drift; others: two occlusions, 1.0.
  expectCosts(costs, {11.f, 10.2f, 10.f, 10.2f, 11.f, 11.f});
}

TEST(RingAlignment, ZeroShiftBandIsPlainComparisonAtTheOffset)
{
  AlignmentPenalties rigid = penalties;
  rigid.maxShift = 0;
  // Without drift offsets 1 and 3 can only call tiles occluded: min(1, 0.5) each.
  expectCosts(align(runMatching({0, 1, 2}, {2, 3, 4}), rigid), {1.5f, 1.5f, 0.f, 1.5f, 1.5f, 1.5f});
}

TEST(RingAlignment, BacktracksTheCheapestAlignmentOfEachOffset)
{
  // The cases above: which ring column each tile matched (-1 occluded).
  std::vector<float> costs(columns, 0.f);
  std::vector<int> matched(3 * columns, -2);
  addAlignmentCosts(runMatching({0, 1, 2}, {2, 4, 5}), columns, penalties, costs, {}, matched);
  auto at = [&](int d) { return std::vector<int>(matched.begin() + 3 * d, matched.begin() + 3 * d + 3); };
  EXPECT_EQ(at(2), (std::vector<int>{2, 4, 5})); // drift 0, +1, +1
  EXPECT_EQ(at(3), (std::vector<int>{2, 4, 5})); // drift -1, 0, 0
  EXPECT_EQ(at(4), (std::vector<int>{-1, 4, 5}));
  EXPECT_EQ(at(1), (std::vector<int>{2, -1, -1}));
  EXPECT_EQ(at(0), (std::vector<int>{-1, -1, -1}));

  std::fill(costs.begin(), costs.end(), 0.f);
  addAlignmentCosts(runMatching({0, 1, 2}, {2, -1, 4}), columns, penalties, costs, {}, matched);
  EXPECT_EQ(at(2), (std::vector<int>{2, -1, 4}));
}

TEST(RingAlignment, EvaluatesOnlyTheOffsetsAskedFor)
{
  std::vector<float> costs(columns, 7.f);
  const std::vector<int> offsets{2, 4};
  addAlignmentCosts(runMatching({0, 1, 2}, {2, 4, 5}), columns, penalties, costs, offsets);
  expectCosts(costs, {7.f, 7.f, 7.2f, 7.f, 7.7f, 7.f});
}

TEST(RingAlignment, RejectsMismatchedSizes)
{
  ObservedRun run = runMatching({0, 1}, {0, 1});
  run.costs.pop_back();
  std::vector<float> costs(columns, 0.f);
  EXPECT_THROW(addAlignmentCosts(run, columns, penalties, costs), std::invalid_argument);
}

namespace
{
/**
 * The cheapest alignment at offset d by trying every one: each tile occluded or matched at
 * a drift in [-maxShift, maxShift], a match never left of the one before it (the header's
 * rule, between neighbouring tiles, the last match's drift carried over occlusions), the
 * cost summed tile by tile as (so far + drift change) + match. Exponential: small cases only.
 */
float cheapestByEnumeration(const ObservedRun& run, int ringColumns, const AlignmentPenalties& p, int d)
{
  const int m = run.size();
  auto wrap = [ringColumns](int c) { return ((c % ringColumns) + ringColumns) % ringColumns; };
  std::vector<int> unwrapped(static_cast<std::size_t>(m));
  for(int j = 0; j < m; ++j)
    unwrapped[j] = j == 0 ? wrap(run.expectedColumns[0])
                          : unwrapped[j - 1] + wrap(run.expectedColumns[j] - run.expectedColumns[j - 1]);
  float best = std::numeric_limits<float>::infinity();
  auto visit = [&](auto&& self, int j, int lastDrift, float soFar) -> void
  {
    if(j == m)
    {
      best = std::min(best, soFar);
      return;
    }
    self(self, j + 1, lastDrift, soFar + p.occlusion);
    const int gap = j == 0 ? ringColumns : unwrapped[j] - unwrapped[j - 1];
    for(int s = -p.maxShift; s <= p.maxShift; ++s)
      if(gap + s - lastDrift >= 0)
      {
        const float match = run.costs[static_cast<std::size_t>(j * ringColumns + wrap(unwrapped[j] + d + s))];
        self(self, j + 1, s, soFar + p.ringSkip * static_cast<float>(std::abs(s - lastDrift)) + match);
      }
  };
  visit(visit, 0, 0, 0.f);
  return best;
}
} // namespace

TEST(RingAlignment, EqualsTheCheapestOfAllAlignmentsTriedOneByOne)
{
  // Random runs (neighbours 0..2 columns apart, some costs infinite or equal), every
  // offset and a few chosen ones, with and without backtracking: the DP's cost must be
  // exactly the enumeration's, and the alignment it backtracks must be one of that cost.
  std::mt19937 random(20);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  for(int trial = 0; trial < 400; ++trial)
  {
    const int ringColumns = 5 + static_cast<int>(random() % 8);
    const int m = 1 + static_cast<int>(random() % 6);
    const AlignmentPenalties p{unit(random), 0.3f * unit(random), static_cast<int>(random() % 3)};
    ObservedRun run;
    int column = static_cast<int>(random() % ringColumns);
    for(int j = 0; j < m; ++j)
      run.expectedColumns.push_back(column = (column + static_cast<int>(random() % 3)) % ringColumns);
    for(int k = 0; k < m * ringColumns; ++k)
      run.costs.push_back(random() % 30 == 0   ? std::numeric_limits<float>::infinity()
                          : random() % 10 == 0 ? 0.5f
                                               : unit(random));
    std::vector<int> offsets;
    if(trial % 3 == 0)
      for(int d = 0; d < ringColumns; ++d)
        if(random() % 2)
          offsets.push_back(d);
    std::vector<float> costs(static_cast<std::size_t>(ringColumns), 0.f);
    std::vector<int> matched(static_cast<std::size_t>(m * ringColumns), -2);
    addAlignmentCosts(run, ringColumns, p, costs, offsets, trial % 2 ? std::span<int>(matched) : std::span<int>());
    for(int d = 0; d < ringColumns; ++d)
    {
      const bool evaluated = offsets.empty() || std::find(offsets.begin(), offsets.end(), d) != offsets.end();
      const float expected = evaluated ? cheapestByEnumeration(run, ringColumns, p, d) : 0.f;
      ASSERT_EQ(costs[static_cast<std::size_t>(d)], expected) << "trial " << trial << ", offset " << d;
      if(trial % 2 == 0 || !evaluated || !std::isfinite(expected))
        continue;
      // The backtracked alignment, costed as the enumeration costs it.
      float cost = 0.f;
      int lastDrift = 0;
      for(int j = 0; j < m; ++j)
      {
        const int c = matched[static_cast<std::size_t>(d * m + j)];
        if(c < 0)
        {
          cost += p.occlusion;
          continue;
        }
        int drift = c - (run.expectedColumns[static_cast<std::size_t>(j)] + d) % ringColumns;
        drift = drift > ringColumns / 2 ? drift - ringColumns : drift < -ringColumns / 2 ? drift + ringColumns : drift;
        ASSERT_LE(std::abs(drift), p.maxShift) << "trial " << trial << ", offset " << d << ", tile " << j;
        cost = cost + p.ringSkip * static_cast<float>(std::abs(drift - lastDrift)) +
               run.costs[static_cast<std::size_t>(j * ringColumns + c)];
        lastDrift = drift;
      }
      EXPECT_EQ(cost, expected) << "trial " << trial << ", offset " << d;
    }
  }
}
