#include "Modules/Modeling/BackgroundMatcher/SideTrust.h"

#include <algorithm>

namespace tessera
{
SideTrust sideTrust(const BackgroundModel& model, const BackgroundWall& wall, const BackgroundTiles& tiles,
                    const TileHistograms& histograms, HistogramDistance distance)
{
  SideTrust result;
  const std::size_t observed = std::min(tiles.tiles.size(), histograms.histograms.size());
  int seen = 0, pairs = 0;
  float contrast = 0.f, mismatch = 0.f;
  for(std::size_t j = 0; j < observed; ++j)
  {
    const ColourHistogram& histogram = histograms.histograms[j];
    const int index = tiles.tiles[j].index;
    if(!(histogram.pixelCount > 0.f) || index < 0 || index >= model.size() || model.size() != wall.size())
      continue;
    ++seen;
    const LearnedTile& here = model.tiles[static_cast<std::size_t>(index)];
    const LearnedTile& mirror = model.tiles[static_cast<std::size_t>(wall.mirrorIndex(index))];
    if(!here.learned || !mirror.learned)
      continue;
    ++pairs;
    contrast += histogramDistance(distance, here.histogram, mirror.histogram);
    mismatch += std::min(histogramDistance(distance, histogram, here.histogram),
                         histogramDistance(distance, histogram, mirror.histogram));
  }
  if(seen == 0 || pairs == 0)
    return result;
  result.coverage = static_cast<float>(pairs) / static_cast<float>(seen);
  result.contrast = contrast / static_cast<float>(pairs);
  result.mismatch = mismatch / static_cast<float>(pairs);
  if(result.contrast > 0.f)
    result.trust = result.coverage * std::max(0.f, (result.contrast - result.mismatch) / result.contrast);
  return result;
}
} // namespace tessera
