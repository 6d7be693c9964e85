#include "Libs/Matching/RingAlignment.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace tessera
{
namespace
{
int wrap(int column, int columns)
{
  const int c = column % columns;
  return c < 0 ? c + columns : c;
}

constexpr int occludedMove = -1;

/**
 * One tile's DP step into drift index s, for every lane (offset) at once: the cheapest of
 * the first `allowed` previous states (the first of equals), then match or occlusion.
 * cost and to hold rows of `lanes` states, one a drift; drift[p] is what drifting from
 * index p into s costs; moves (if backtracking) gets how each lane's state was reached.
 * Branch-free, and with the number of previous states a template constant where it is
 * small, so that the compiler makes the lane loop SIMD.
 */
template <int fixedAllowed, bool backtrack>
void stepLanes(int allowed, int s, int maxShift, const float* drift, const float* cost, std::size_t lanes,
               const float* match, float occlusion, float* to, int* moves)
{
  const int n = fixedAllowed > 0 ? fixedAllowed : allowed;
  for(std::size_t lane = 0; lane < lanes; ++lane)
  {
    float bestBefore = std::numeric_limits<float>::infinity();
    int bestPrevious = maxShift; // drift 0, if no previous drift may come before
    for(int previous = 0; previous < n; ++previous)
    {
      const float before = cost[static_cast<std::size_t>(previous) * lanes + lane] + drift[previous];
      const int better = -static_cast<int>(before < bestBefore); // all ones where better
      bestPrevious = (bestPrevious & ~better) | (previous & better);
      bestBefore = before < bestBefore ? before : bestBefore;
    }
    const float matched = match[lane] + bestBefore;
    const float occluded = cost[static_cast<std::size_t>(s) * lanes + lane] + occlusion;
    to[lane] = std::min(matched, occluded);
    if constexpr(backtrack)
    {
      const int isMatch = -static_cast<int>(matched <= occluded);
      moves[lane] = (bestPrevious & isMatch) | (occludedMove & ~isMatch);
    }
  }
}

template <bool backtrack>
void stepLanes(int allowed, int s, int maxShift, const float* drift, const float* cost, std::size_t lanes,
               const float* match, float occlusion, float* to, int* moves)
{
  switch(allowed)
  {
  case 1:
    return stepLanes<1, backtrack>(allowed, s, maxShift, drift, cost, lanes, match, occlusion, to, moves);
  case 2:
    return stepLanes<2, backtrack>(allowed, s, maxShift, drift, cost, lanes, match, occlusion, to, moves);
  case 3:
    return stepLanes<3, backtrack>(allowed, s, maxShift, drift, cost, lanes, match, occlusion, to, moves);
  case 4:
    return stepLanes<4, backtrack>(allowed, s, maxShift, drift, cost, lanes, match, occlusion, to, moves);
  case 5:
    return stepLanes<5, backtrack>(allowed, s, maxShift, drift, cost, lanes, match, occlusion, to, moves);
  default:
    return stepLanes<0, backtrack>(allowed, s, maxShift, drift, cost, lanes, match, occlusion, to, moves);
  }
}
} // namespace

void addAlignmentCosts(const ObservedRun& run, int columns, const AlignmentPenalties& penalties,
                       std::span<float> offsetCosts, std::span<const int> offsets, std::span<int> matchedColumns)
{
  const int m = run.size();
  if(m == 0)
    return;
  if(columns <= 0 || static_cast<int>(offsetCosts.size()) != columns ||
     run.costs.size() != static_cast<std::size_t>(m) * static_cast<std::size_t>(columns))
    throw std::invalid_argument("addAlignmentCosts: " + std::to_string(m) + " tiles, " +
                                std::to_string(run.costs.size()) + " costs, " + std::to_string(offsetCosts.size()) +
                                " offsets for " + std::to_string(columns) + " columns");
  const bool backtrack = !matchedColumns.empty();
  if(backtrack && matchedColumns.size() != static_cast<std::size_t>(m) * static_cast<std::size_t>(columns))
    throw std::invalid_argument("addAlignmentCosts: room for " + std::to_string(matchedColumns.size()) +
                                " matches, need " + std::to_string(m * columns));
  const int maxShift = std::clamp(penalties.maxShift, 0, (columns - 1) / 2);
  const int shifts = 2 * maxShift + 1;
  constexpr float infinity = std::numeric_limits<float>::infinity();

  // Unwrapped expected columns, so that gaps between neighbours are plain differences.
  std::vector<int> unwrapped(static_cast<std::size_t>(m));
  unwrapped[0] = wrap(run.expectedColumns[0], columns);
  for(int j = 1; j < m; ++j)
    unwrapped[j] = unwrapped[j - 1] + wrap(run.expectedColumns[j] - run.expectedColumns[j - 1], columns);

  // The ring column of drift -maxShift at offset 0, so that the inner loop only ever
  // subtracts `columns` instead of dividing.
  std::vector<int> firstColumn(static_cast<std::size_t>(m));
  for(int j = 0; j < m; ++j)
    firstColumn[j] = wrap(unwrapped[j] - maxShift, columns);
  auto columnAt = [columns](int column)
  {
    while(column >= columns)
      column -= columns;
    return column;
  };

  // What drifting from one shift to another costs.
  std::vector<float> drift(static_cast<std::size_t>(shifts * shifts));
  for(int s = 0; s < shifts; ++s)
    for(int previous = 0; previous < shifts; ++previous)
      drift[static_cast<std::size_t>(s * shifts + previous)] =
          penalties.ringSkip * static_cast<float>(std::abs(s - previous));

  // The offsets are independent DPs over the same tiles: each offset is a lane, and every
  // step runs over all lanes at once (stepLanes, which the compiler makes SIMD), doing for
  // each lane exactly the additions and comparisons, in the same order, that one offset's
  // DP on its own does. Lanes are padded to a multiple of 8 so no loop needs a remainder.
  const int count = offsets.empty() ? columns : static_cast<int>(offsets.size());
  const std::size_t lanes = (static_cast<std::size_t>(count) + 7) / 8 * 8;
  std::vector<int> laneOffset(lanes, 0);
  for(int i = 0; i < count; ++i)
    laneOffset[static_cast<std::size_t>(i)] = offsets.empty() ? i : wrap(offsets[static_cast<std::size_t>(i)], columns);

  // cost[s * lanes + lane]: the cheapest alignment of the tiles so far whose last match
  // drifted by s - maxShift (or, before any match, by 0): the state of a stereo DP over
  // disparities.
  std::vector<float> cost(static_cast<std::size_t>(shifts) * lanes, infinity);
  std::fill_n(cost.begin() + static_cast<std::ptrdiff_t>(maxShift * lanes), lanes, 0.f);
  std::vector<float> next(cost.size());
  // Per tile and drift, the match cost each lane reads (ring column firstColumn + d + s).
  std::vector<float> laneMatchCost(static_cast<std::size_t>(shifts) * lanes, 0.f);
  // How each state was reached, moves[(j * shifts + s) * lanes + lane]: the previous
  // drift's index for a match, occludedMove for none. Every entry is written by its step
  // before the backtracking reads it, so it is left uninitialized (tens of kB a frame).
  const std::unique_ptr<int[]> moves =
      std::make_unique_for_overwrite<int[]>(backtrack ? static_cast<std::size_t>(m * shifts) * lanes : 0);
  for(int j = 0; j < m; ++j)
  {
    const float* matchCost = run.costs.data() + static_cast<std::size_t>(j) * columns;
    for(int s = 0; s < shifts; ++s)
    {
      float* const to = laneMatchCost.data() + static_cast<std::size_t>(s) * lanes;
      const int first = columnAt(firstColumn[j] + s);
      if(offsets.empty()) // lane d reads column first + d: the row rotated by `first`
        std::copy(matchCost, matchCost + first, std::copy(matchCost + first, matchCost + columns, to));
      else
        for(int i = 0; i < count; ++i)
          to[i] = matchCost[columnAt(first + laneOffset[static_cast<std::size_t>(i)])];
    }
    // The match may not land left of the previous one: gap + s - s' >= 0.
    const int gap = j == 0 ? columns : unwrapped[j] - unwrapped[j - 1];
    for(int s = 0; s < shifts; ++s)
    {
      // Previous drifts beyond gap + s would put this match left of the previous one.
      const int lastPrevious = std::min(shifts - 1, gap + s);
      const float* const driftTo = drift.data() + static_cast<std::size_t>(s * shifts);
      const float* const match = laneMatchCost.data() + static_cast<std::size_t>(s) * lanes;
      float* const to = next.data() + static_cast<std::size_t>(s) * lanes;
      const int allowed = lastPrevious + 1;
      if(backtrack)
        stepLanes<true>(allowed, s, maxShift, driftTo, cost.data(), lanes, match, penalties.occlusion, to,
                        moves.get() + static_cast<std::size_t>(j * shifts + s) * lanes);
      else
        stepLanes<false>(allowed, s, maxShift, driftTo, cost.data(), lanes, match, penalties.occlusion, to, nullptr);
    }
    std::swap(cost, next);
  }

  for(int i = 0; i < count; ++i)
  {
    const std::size_t lane = static_cast<std::size_t>(i);
    const int d = laneOffset[lane];
    // The first of the cheapest final states, as std::min_element picks it.
    int state = 0;
    for(int s = 1; s < shifts; ++s)
      if(cost[static_cast<std::size_t>(s) * lanes + lane] < cost[static_cast<std::size_t>(state) * lanes + lane])
        state = s;
    offsetCosts[static_cast<std::size_t>(d)] += cost[static_cast<std::size_t>(state) * lanes + lane];
    if(!backtrack)
      continue;
    // Back from the last tile: the index steps down a tile at a time instead of being multiplied out
    // (unsigned, so that stepping below the first tile at the end is defined).
    const std::size_t tileMoves = static_cast<std::size_t>(shifts) * lanes;
    std::size_t tileMove = static_cast<std::size_t>(m - 1) * tileMoves + lane;
    int* const matched = matchedColumns.data() + static_cast<std::size_t>(d) * static_cast<std::size_t>(m);
    for(int j = m - 1; j >= 0; --j, tileMove -= tileMoves)
    {
      const int move = moves[tileMove + static_cast<std::size_t>(state) * lanes];
      if(move == occludedMove)
        matched[j] = -1;
      else
      {
        matched[j] = columnAt(firstColumn[static_cast<std::size_t>(j)] + d + state);
        state = move;
      }
    }
  }
}
} // namespace tessera
