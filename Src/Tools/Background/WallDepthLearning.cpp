#include "Tools/Background/WallDepthLearning.h"

#include "Framework/Validation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera
{
void WallDepthLearningParameters::validate() const
{
  checkNonNegative("baseline", baseline);
  checkRange("forgetting", forgetting, 0.f, 1.f);
  checkRange("margin", margin, 0.f, 1.f);
  checkNonNegative("minWeight", minWeight);
}

void blendHistogram(ColourHistogram& learned, const ColourHistogram& seen, float rate)
{
  float sum = 0.f;
  for(std::size_t b = 0; b < ColourHistogram::numberOfBins; ++b)
  {
    learned.bins[b] += rate * (seen.bins[b] - learned.bins[b]);
    sum += learned.bins[b];
  }
  if(sum > 0.f)
    for(float& bin : learned.bins)
      bin /= sum;
  learned.pixelCount += rate * (seen.pixelCount - learned.pixelCount);
}

bool nearerTheMirror(const ColourHistogram& seen, const ColourHistogram& own, const ColourHistogram& opposite,
                     HistogramDistance distance)
{
  return histogramDistance(distance, seen, opposite) < 0.5f * histogramDistance(distance, own, opposite);
}

namespace
{
void teach(DepthTile& tile, const ColourHistogram& seen, const Eigen::Vector2f& position,
           const WallDepthLearningParameters& parameters, const DepthLearningRules& rules)
{
  if(tile.timesSeen > 0)
  {
    const float away = (position - tile.taughtFrom).norm();
    const float weight = parameters.baseline > 0.f ? std::min(1.f, away / parameters.baseline) : 1.f;
    const float keep = 1.f - parameters.forgetting;
    tile.error = keep * tile.error + weight * histogramDistance(rules.distance, seen, tile.histogram);
    tile.weight = keep * tile.weight + weight;
  }
  // The plain mean of the first 1 / learningRate views, a running average after (as the ring's).
  const float rate = std::max(rules.learningRate, 1.f / static_cast<float>(tile.timesSeen + 1));
  blendHistogram(tile.histogram, seen, rate);
  tile.taughtFrom += rate * (position - tile.taughtFrom);
  ++tile.timesSeen;
}

bool isEmpty(const ColourHistogram& histogram)
{
  return !(histogram.pixelCount > 0.f);
}

/** The mean error of each depth of `column` over its rows (infinite where none was measured) and their weights. */
void columnDepthErrors(const BackgroundModel& model, int column, std::vector<float>& errors,
                       std::vector<float>& weights)
{
  const int depths = static_cast<int>(model.depthScales.size());
  errors.assign(static_cast<std::size_t>(depths), 0.f);
  weights.assign(static_cast<std::size_t>(depths), 0.f);
  for(int k = 0; k < depths; ++k)
  {
    for(int row = 0; row < model.rows; ++row)
    {
      const DepthTile& tile = model.depthTile(k, row * model.columns + column);
      errors[static_cast<std::size_t>(k)] += tile.error;
      weights[static_cast<std::size_t>(k)] += tile.weight;
    }
    const std::size_t i = static_cast<std::size_t>(k);
    errors[i] = weights[i] > 0.f ? errors[i] / weights[i] : std::numeric_limits<float>::infinity();
  }
}
} // namespace

int learnWallDepths(BackgroundModel& model, const BackgroundTiles& tiles, const TileHistograms& histograms,
                    const Eigen::Vector2f& position, double time, const WallDepthLearningParameters& parameters,
                    const DepthLearningRules& rules)
{
  int moved = 0;
  const int depths = static_cast<int>(model.depthScales.size());
  if(tiles.probeDepths.empty() || model.depthTiles.size() != static_cast<std::size_t>(depths * model.size()))
    return moved;
  std::vector<char> probed(static_cast<std::size_t>(depths), 0);
  for(const int depth : tiles.probeDepths)
    if(depth >= 0 && depth < depths)
      probed[static_cast<std::size_t>(depth)] = 1;
  model.columnDepth.resize(static_cast<std::size_t>(model.columns), 0);
  std::vector<char> seenColumns(static_cast<std::size_t>(model.columns), 0);
  const auto learn = [&](const VisibleTile& tile, const ColourHistogram& seen)
  {
    if(tile.depth < 0 || tile.depth >= depths || !probed[static_cast<std::size_t>(tile.depth)] || isEmpty(seen) ||
       tile.index < 0 || tile.index >= model.size())
      return;
    DepthTile& own = model.depthTile(tile.depth, tile.index);
    const DepthTile& opposite = model.depthTile(tile.depth, (tile.index / model.columns) * model.columns +
                                                                (tile.column + model.columns / 2) % model.columns);
    if(parameters.mirrorGate && own.timesSeen >= rules.learnedAfter && opposite.timesSeen >= rules.learnedAfter &&
       nearerTheMirror(seen, own.histogram, opposite.histogram, rules.distance))
      return;
    teach(own, seen, position, parameters, rules);
    seenColumns[static_cast<std::size_t>(tile.column)] = 1;
  };
  const std::size_t main = std::min(tiles.tiles.size(), histograms.histograms.size());
  for(std::size_t j = 0; j < main; ++j)
    learn(tiles.tiles[j], histograms.histograms[j]);
  const std::size_t probes = std::min(tiles.probes.size(), histograms.probeHistograms.size());
  for(std::size_t j = 0; j < probes; ++j)
    learn(tiles.probes[j], histograms.probeHistograms[j]);

  std::vector<float> errors, weights;
  for(int column = 0; column < model.columns; ++column)
  {
    if(!seenColumns[static_cast<std::size_t>(column)])
      continue;
    columnDepthErrors(model, column, errors, weights);
    const int current = model.depthOf(column);
    if(std::any_of(weights.begin(), weights.end(), [&](float w) { return w < parameters.minWeight; }))
      continue;
    const int best = static_cast<int>(std::min_element(errors.begin(), errors.end()) - errors.begin());
    if(best == current || !(errors[static_cast<std::size_t>(best)] <
                            (1.f - parameters.margin) * errors[static_cast<std::size_t>(current)]))
      continue;
    // The ring's tiles of this column become what was learned at the better depth.
    for(int row = 0; row < model.rows; ++row)
    {
      const int index = row * model.columns + column;
      const DepthTile& learned = model.depthTile(best, index);
      LearnedTile& tile = model.tiles[static_cast<std::size_t>(index)];
      tile.histogram = learned.histogram;
      tile.timesSeen = learned.timesSeen;
      tile.lastSeen = time;
      tile.learned = learned.timesSeen >= rules.learnedAfter;
    }
    model.columnDepth[static_cast<std::size_t>(column)] = best;
    ++moved;
  }
  return moved;
}
} // namespace tessera
