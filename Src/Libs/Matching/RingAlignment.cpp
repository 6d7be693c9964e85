#include "Libs/Matching/RingAlignment.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <limits>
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

  // cost[s]: the cheapest alignment of the tiles so far whose last match drifted by s
  // (or, before any match, s = 0): the state of a stereo DP over disparities.
  std::vector<float> cost(static_cast<std::size_t>(shifts));
  std::vector<float> next(static_cast<std::size_t>(shifts));
  // How each state was reached: the previous drift's index for a match, occluded for none.
  constexpr signed char occludedMove = -1;
  std::vector<signed char> moves(backtrack ? static_cast<std::size_t>(m * shifts) : 0);
  const int count = offsets.empty() ? columns : static_cast<int>(offsets.size());
  for(int i = 0; i < count; ++i)
  {
    const int d = offsets.empty() ? i : wrap(offsets[static_cast<std::size_t>(i)], columns);
    std::fill(cost.begin(), cost.end(), infinity);
    cost[maxShift] = 0.f;
    for(int j = 0; j < m; ++j)
    {
      const float* matchCost = run.costs.data() + static_cast<std::size_t>(j) * columns;
      // The match may not land left of the previous one: gap + s - s' >= 0.
      const int gap = j == 0 ? columns : unwrapped[j] - unwrapped[j - 1];
      for(int s = -maxShift; s <= maxShift; ++s)
      {
        float bestBefore = infinity;
        int bestPrevious = 0;
        const float* driftTo = drift.data() + static_cast<std::size_t>((s + maxShift) * shifts);
        // Previous drifts beyond gap + s would put this match left of the previous one.
        const int lastPrevious = std::min(maxShift, gap + s);
        for(int previous = -maxShift; previous <= lastPrevious; ++previous)
        {
          const float before = cost[previous + maxShift] + driftTo[previous + maxShift];
          if(before < bestBefore)
          {
            bestBefore = before;
            bestPrevious = previous;
          }
        }
        const float matched = matchCost[columnAt(firstColumn[j] + d + s + maxShift)] + bestBefore;
        const float occluded = cost[s + maxShift] + penalties.occlusion;
        next[s + maxShift] = std::min(matched, occluded);
        if(backtrack)
          moves[static_cast<std::size_t>(j * shifts + s + maxShift)] =
              matched <= occluded ? static_cast<signed char>(bestPrevious + maxShift) : occludedMove;
      }
      std::swap(cost, next);
    }
    const auto best = std::min_element(cost.begin(), cost.end());
    offsetCosts[d] += *best;
    if(backtrack)
    {
      int state = static_cast<int>(best - cost.begin());
      for(int j = m - 1; j >= 0; --j)
      {
        const signed char move = moves[static_cast<std::size_t>(j * shifts + state)];
        int& matched =
            matchedColumns[static_cast<std::size_t>(d) * static_cast<std::size_t>(m) + static_cast<std::size_t>(j)];
        matched = move == occludedMove ? -1 : columnAt(firstColumn[j] + d + state);
        if(move != occludedMove)
          state = move;
      }
    }
  }
}
} // namespace tessera
