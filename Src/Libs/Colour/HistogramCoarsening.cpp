#include "Libs/Colour/HistogramCoarsening.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace tessera
{
ColourHistogram mergeHistograms(std::span<const ColourHistogram> histograms)
{
  std::array<double, ColourHistogram::numberOfBins> counts{};
  double total = 0.0;
  for(const ColourHistogram& h : histograms)
  {
    for(std::size_t i = 0; i < ColourHistogram::numberOfBins; ++i)
      counts[i] += static_cast<double>(h[i]) * h.pixelCount;
    total += h.pixelCount;
  }
  ColourHistogram merged;
  merged.pixelCount = static_cast<float>(total);
  if(total > 0.0)
    for(std::size_t i = 0; i < ColourHistogram::numberOfBins; ++i)
      merged[i] = static_cast<float>(counts[i] / total);
  return merged;
}

std::vector<PlacedHistogram> coarsenTiles(std::span<const PlacedHistogram> tiles, int factor)
{
  if(factor < 1)
    throw std::invalid_argument("coarsenTiles: factor must be >= 1, is " + std::to_string(factor));
  const auto floorDiv = [](int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
  struct Group
  {
    std::size_t order;
    std::vector<int> seen; // which fine columns of the group were given (no double counting)
    std::vector<ColourHistogram> parts;
  };
  std::map<std::pair<int, int>, Group> groups;
  for(const PlacedHistogram& tile : tiles)
  {
    const std::pair<int, int> key{tile.row, floorDiv(tile.column, factor)};
    auto [it, inserted] = groups.try_emplace(key, Group{groups.size(), {}, {}});
    const int offset = tile.column - key.second * factor;
    if(std::find(it->second.seen.begin(), it->second.seen.end(), offset) != it->second.seen.end())
      continue;
    it->second.seen.push_back(offset);
    it->second.parts.push_back(tile.histogram);
  }
  std::vector<std::pair<std::size_t, PlacedHistogram>> complete;
  for(const auto& [key, group] : groups)
    if(static_cast<int>(group.parts.size()) == factor)
      complete.push_back({group.order, {key.first, key.second, mergeHistograms(group.parts)}});
  std::sort(complete.begin(), complete.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<PlacedHistogram> result;
  result.reserve(complete.size());
  for(auto& [order, tile] : complete)
    result.push_back(std::move(tile));
  return result;
}

std::vector<ColourHistogram> coarsenRing(std::span<const ColourHistogram> ring, int columns, int factor)
{
  if(factor < 1 || columns < 1 || columns % factor != 0)
    throw std::invalid_argument("coarsenRing: factor " + std::to_string(factor) + " must divide columns " +
                                std::to_string(columns));
  if(ring.size() % static_cast<std::size_t>(columns) != 0)
    throw std::invalid_argument("coarsenRing: " + std::to_string(ring.size()) + " histograms are not whole rows of " +
                                std::to_string(columns));
  const std::size_t rows = ring.size() / static_cast<std::size_t>(columns);
  const int coarseColumns = columns / factor;
  std::vector<ColourHistogram> result;
  result.reserve(rows * static_cast<std::size_t>(coarseColumns));
  for(std::size_t row = 0; row < rows; ++row)
    for(int c = 0; c < coarseColumns; ++c)
      result.push_back(mergeHistograms(
          ring.subspan(row * columns + static_cast<std::size_t>(c * factor), static_cast<std::size_t>(factor))));
  return result;
}
} // namespace tessera
