#include "Tools/Matching/RingAlignment.h"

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
                       std::span<float> offsetCosts)
{
  const int m = run.size();
  if(m == 0)
    return;
  if(columns <= 0 || static_cast<int>(offsetCosts.size()) != columns ||
     run.costs.size() != static_cast<std::size_t>(m) * static_cast<std::size_t>(columns))
    throw std::invalid_argument("addAlignmentCosts: " + std::to_string(m) + " tiles, " +
                                std::to_string(run.costs.size()) + " costs, " +
                                std::to_string(offsetCosts.size()) + " offsets for " +
                                std::to_string(columns) + " columns");
  const int maxShift = std::clamp(penalties.maxShift, 0, (columns - 1) / 2);
  const int shifts = 2 * maxShift + 1;
  constexpr float infinity = std::numeric_limits<float>::infinity();

  // Unwrapped expected columns, so that gaps between neighbours are plain differences.
  std::vector<int> unwrapped(static_cast<std::size_t>(m));
  unwrapped[0] = wrap(run.expectedColumns[0], columns);
  for(int j = 1; j < m; ++j)
    unwrapped[j] = unwrapped[j - 1] + wrap(run.expectedColumns[j] - run.expectedColumns[j - 1], columns);

  // cost[s]: the cheapest alignment of the tiles so far whose last match drifted by s
  // (or, before any match, s = 0): the state of a stereo DP over disparities.
  std::vector<float> cost(static_cast<std::size_t>(shifts));
  std::vector<float> next(static_cast<std::size_t>(shifts));
  for(int d = 0; d < columns; ++d)
  {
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
        for(int previous = -maxShift; previous <= maxShift; ++previous)
          if(gap + s - previous >= 0)
            bestBefore = std::min(bestBefore, cost[previous + maxShift] +
                                                  penalties.ringSkip * static_cast<float>(std::abs(s - previous)));
        const float matched = matchCost[wrap(unwrapped[j] + d + s, columns)] + bestBefore;
        const float occluded = cost[s + maxShift] + penalties.occlusion;
        next[s + maxShift] = std::min(matched, occluded);
      }
      std::swap(cost, next);
    }
    offsetCosts[d] += *std::min_element(cost.begin(), cost.end());
  }
}
} // namespace tessera
