#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"

#include "Libs/Colour/HistogramCoarsening.h"
#include "Libs/Matching/RingAlignment.h"
#include "Libs/Math/Angle.h"
#include "Tools/Background/BackgroundSharing.h"

#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>

namespace tessera
{
void BackgroundMatcherParameters::validate() const
{
  checkNonNegative("occlusionPenalty", occlusionPenalty);
  checkNonNegative("ringSkipPenalty", ringSkipPenalty);
  checkAtLeast("maxShift", maxShift, 0);
  checkPositive("temperature", temperature);
  checkAtLeast("minTiles", minTiles, 0);
  checkAtLeast("coarseFactor", coarseFactor, 1);
  checkAtLeast("coarseCandidates", coarseCandidates, 1);
  checkNonNegative("mirrorWindow", mirrorWindow);
  checkRange("learningRate", learningRate, 0.f, 1.f);
  checkAtLeast("learnedAfter", learnedAfter, 0);
  checkRange("minPoseValidity", minPoseValidity, 0.f, 1.f);
  checkRange("minSideConfidence", minSideConfidence, 0.f, 1.f);
  checkNonNegative("minInformativeness", minInformativeness);
  checkRange("maxMirroredProbability", maxMirroredProbability, 0.f, 1.f);
  checkNonNegative("maxPeakDeviation", maxPeakDeviation);
  checkNonNegative("surpriseDistance", surpriseDistance);
  checkNonNegative("lastingAfter", lastingAfter);
  checkNonNegative("saveInterval", saveInterval);
  checkRange("minTeacherSideConfidence", minTeacherSideConfidence, 0.f, 1.f);
  checkPart("depth", depth);
}

namespace
{
bool isEmpty(const ColourHistogram& histogram)
{
  return !(histogram.pixelCount > 0.f);
}

/**
 * What matching an observed histogram with each column of a ring row costs, for the
 * columns marked in `needed` (all if it is empty). A learned tile costs the distance. An
 * unlearned one is no evidence either way, so it costs what this observation costs
 * against the row's learned tiles on average: an offset gains nothing from unlearned
 * tiles over an offset at random. Nothing learned (or nothing observed): the occlusion
 * penalty everywhere. ringBins: the row's histograms bin by bin (binMajor); distances:
 * room for one a column.
 */
void matchCosts(const ColourHistogram& observed, const float* ringBins, std::span<const char> learned,
                std::span<const char> needed, const BackgroundMatcherParameters& parameters, float* distances,
                float* costs)
{
  const std::size_t columns = learned.size();
  // All columns' distances at once (cheaper per column than one by one) once any is learned.
  const bool comparable = !isEmpty(observed) && std::find(learned.begin(), learned.end(), 1) != learned.end();
  if(comparable)
    histogramDistances(parameters.distance, observed, ringBins, columns, distances);
  // One pass: the learned columns' costs, and what the unlearned ones will cost (summed in
  // column order, as the mean is defined).
  bool unlearnedNeeded = false;
  float sum = 0.f;
  int count = 0;
  for(std::size_t c = 0; c < columns; ++c)
    if(learned[c] && comparable)
    {
      if(needed.empty() || needed[c])
        costs[c] = distances[c];
      sum += std::min(distances[c], parameters.occlusionPenalty);
      ++count;
    }
    else
      unlearnedNeeded = unlearnedNeeded || needed.empty() || needed[c];
  if(!unlearnedNeeded)
    return;
  const float noEvidence = count > 0 ? sum / static_cast<float>(count) : parameters.occlusionPenalty;
  for(std::size_t c = 0; c < columns; ++c)
    if(!learned[c] || !comparable)
      costs[c] = noEvidence;
}

/** One level of the ring: rows x columns histograms and learned flags. */
struct Ring
{
  int columns = 0;
  std::vector<ColourHistogram> histograms;
  std::vector<char> learned;
  std::vector<float> rowBins; // each row's histograms bin by bin (binMajor), one row after the other
};

/** The ring's rowBins from its histograms. */
void setRowBins(Ring& ring)
{
  const std::size_t columns = static_cast<std::size_t>(ring.columns);
  ring.rowBins.clear();
  for(std::size_t start = 0; start + columns <= ring.histograms.size(); start += columns)
  {
    const std::vector<float> row = binMajor(std::span<const ColourHistogram>(ring.histograms.data() + start, columns));
    ring.rowBins.insert(ring.rowBins.end(), row.begin(), row.end());
  }
}

/** Observed tiles of one row on one level: expected column and histogram, by bearing. */
struct RowObservation
{
  std::vector<int> columns;
  std::vector<ColourHistogram> histograms;
  std::vector<int> tiles; // their places in BackgroundTiles::tiles (fine level only)
};

/**
 * Adds every row's alignment costs. If `matched` is not empty (offsets x all observed
 * tiles), the best alignments' matched columns are written there, by observed tile.
 */
void addRingCosts(const Ring& ring, const std::vector<RowObservation>& rows,
                  const BackgroundMatcherParameters& parameters, std::span<float> offsetCosts,
                  std::span<const int> offsets, std::span<int> matched = {})
{
  const std::size_t observed = matched.size() / static_cast<std::size_t>(ring.columns);
  // Room for the matches of the longest row, uninitialized (see below).
  std::size_t longestRow = 0;
  for(const RowObservation& observation : rows)
    longestRow = std::max(longestRow, observation.columns.size());
  const std::unique_ptr<int[]> rowMatchedStorage =
      std::make_unique_for_overwrite<int[]>(matched.empty() ? 0 : longestRow * static_cast<std::size_t>(ring.columns));
  std::vector<char> needed;
  std::vector<float> distances(static_cast<std::size_t>(ring.columns));
  const AlignmentPenalties penalties{parameters.occlusionPenalty, parameters.ringSkipPenalty, parameters.maxShift};
  const std::size_t columns = static_cast<std::size_t>(ring.columns);
  ObservedRun run;
  for(std::size_t row = 0; row < rows.size(); ++row)
  {
    const RowObservation& observation = rows[row];
    if(observation.columns.empty())
      continue;
    run.expectedColumns = observation.columns;
    run.costs.assign(observation.columns.size() * columns, std::numeric_limits<float>::infinity());
    const float* const ringBins = ring.rowBins.data() + row * columns * ColourHistogram::numberOfBins;
    const std::span<const char> learnedRow(ring.learned.data() + row * columns, columns);
    for(std::size_t j = 0; j < observation.columns.size(); ++j)
    {
      // Evaluating a few offsets needs only the columns within maxShift of them.
      if(!offsets.empty())
      {
        needed.assign(columns, 0);
        for(const int d : offsets)
          for(int s = -penalties.maxShift; s <= penalties.maxShift; ++s)
            needed[static_cast<std::size_t>(((observation.columns[j] + d + s) % ring.columns + ring.columns) %
                                            ring.columns)] = 1;
      }
      matchCosts(observation.histograms[j], ringBins, learnedRow, needed, parameters, distances.data(),
                 run.costs.data() + j * columns);
    }
    if(matched.empty())
    {
      addAlignmentCosts(run, ring.columns, penalties, offsetCosts, offsets);
      continue;
    }
    const std::size_t m = observation.columns.size();
    // With all offsets the alignment writes every entry; only offsets it skips keep -1.
    const std::span<int> rowMatched(rowMatchedStorage.get(), m * columns);
    if(!offsets.empty())
      std::fill(rowMatched.begin(), rowMatched.end(), -1);
    addAlignmentCosts(run, ring.columns, penalties, offsetCosts, offsets, rowMatched);
    for(std::size_t d = 0; d < columns; ++d)
      for(std::size_t j = 0; j < m; ++j)
        matched[d * observed + static_cast<std::size_t>(observation.tiles[j])] = rowMatched[d * m + j];
  }
}

/**
 * Hierarchical matching: every offset on coarse tiles (factor columns summed), then the
 * fine alignment at the fine offsets around the best coarse ones. Elsewhere the fine
 * cost is extrapolated from the coarse costs, keeping their differences to the best.
 */
void addHierarchicalCosts(const Ring& fine, const std::vector<RowObservation>& rows,
                          const BackgroundMatcherParameters& parameters, std::span<float> offsetCosts,
                          std::span<int> matched)
{
  const int factor = parameters.coarseFactor;
  Ring coarse;
  coarse.columns = fine.columns / factor;
  coarse.histograms = coarsenRing(fine.histograms, fine.columns, factor);
  coarse.learned.assign(coarse.histograms.size(), 1);
  setRowBins(coarse);
  for(std::size_t i = 0; i < fine.learned.size(); ++i)
    coarse.learned[(i / static_cast<std::size_t>(fine.columns)) * static_cast<std::size_t>(coarse.columns) +
                   (i % static_cast<std::size_t>(fine.columns)) / static_cast<std::size_t>(factor)] &= fine.learned[i];

  std::vector<RowObservation> coarseRows(rows.size());
  int fineTiles = 0, coarseTiles = 0;
  for(std::size_t row = 0; row < rows.size(); ++row)
  {
    std::vector<PlacedHistogram> placed;
    for(std::size_t j = 0; j < rows[row].columns.size(); ++j)
      placed.push_back({static_cast<int>(row), rows[row].columns[j], rows[row].histograms[j]});
    for(const PlacedHistogram& tile : coarsenTiles(placed, factor))
    {
      coarseRows[row].columns.push_back(tile.column);
      coarseRows[row].histograms.push_back(tile.histogram);
    }
    fineTiles += static_cast<int>(rows[row].columns.size());
    coarseTiles += static_cast<int>(coarseRows[row].columns.size());
  }
  if(coarseTiles == 0)
  {
    addRingCosts(fine, rows, parameters, offsetCosts, {}, matched);
    return;
  }
  std::vector<float> coarseCosts(static_cast<std::size_t>(coarse.columns), 0.f);
  addRingCosts(coarse, coarseRows, parameters, coarseCosts, {});

  // The best coarse offsets that are local minima; the fine offsets around them.
  std::vector<int> order(static_cast<std::size_t>(coarse.columns));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return coarseCosts[a] < coarseCosts[b]; });
  std::vector<char> refine(static_cast<std::size_t>(fine.columns), 0);
  int candidates = 0;
  for(const int d : order)
  {
    if(candidates >= parameters.coarseCandidates)
      break;
    const float left = coarseCosts[static_cast<std::size_t>((d + coarse.columns - 1) % coarse.columns)];
    const float right = coarseCosts[static_cast<std::size_t>((d + 1) % coarse.columns)];
    if(coarseCosts[d] > left || coarseCosts[d] > right)
      continue;
    ++candidates;
    for(int f = d * factor - factor + 1; f <= d * factor + factor - 1; ++f)
      refine[static_cast<std::size_t>((f + fine.columns) % fine.columns)] = 1;
  }
  std::vector<int> offsets;
  for(int f = 0; f < fine.columns; ++f)
    if(refine[static_cast<std::size_t>(f)])
      offsets.push_back(f);
  std::vector<float> fineCosts(static_cast<std::size_t>(fine.columns), 0.f);
  addRingCosts(fine, rows, parameters, fineCosts, offsets, matched);

  float bestFine = std::numeric_limits<float>::infinity();
  for(const int f : offsets)
    bestFine = std::min(bestFine, fineCosts[static_cast<std::size_t>(f)]);
  const float bestCoarse = coarseCosts[static_cast<std::size_t>(order.front())];
  const float scale = static_cast<float>(fineTiles) / static_cast<float>(coarseTiles);
  for(int f = 0; f < fine.columns; ++f)
  {
    float cost = fineCosts[static_cast<std::size_t>(f)];
    if(!refine[static_cast<std::size_t>(f)])
    {
      // Linear between the coarse offsets on either side.
      const int below = f / factor;
      const float t = static_cast<float>(f % factor) / static_cast<float>(factor);
      const float coarseCost = (1.f - t) * coarseCosts[static_cast<std::size_t>(below)] +
                               t * coarseCosts[static_cast<std::size_t>((below + 1) % coarse.columns)];
      cost = bestFine + scale * (coarseCost - bestCoarse);
    }
    offsetCosts[static_cast<std::size_t>(f)] += cost;
  }
}

/** Unit vectors from `position` to every wall tile's centre (at its column's depth), on the ground. */
std::vector<Eigen::Vector2f> tileDirections(const BackgroundWall& wall, const BackgroundModel& model,
                                            const Eigen::Vector2f& position)
{
  std::vector<Eigen::Vector2f> directions;
  directions.reserve(wall.tiles.size());
  for(const WallTile& tile : wall.tiles)
  {
    const Eigen::Vector3f centre = wall.atDepth(tile.centre, model.depthOf(tile.column));
    const Eigen::Vector2f towards = centre.head<2>() - position;
    directions.push_back(towards.squaredNorm() > 0.f ? towards.normalized() : Eigen::Vector2f::UnitX());
  }
  return directions;
}

/**
 * Whether `seen`, observed where tile `index` is expected, lies nearer its learned mirror tile
 * (the same row, half the ring on) than half the distance between the two tiles: what a robot
 * sees that believes the mirror image of its pose. A change of the background rarely comes
 * that near the one other tile the view could be mistaken for.
 */
bool looksLikeMirrorTile(const BackgroundModel& model, int index, const ColourHistogram& seen,
                         HistogramDistance distance)
{
  const LearnedTile& opposite = model.mirrorTile(index / model.columns, index % model.columns);
  const LearnedTile& own = model.tiles[static_cast<std::size_t>(index)];
  return opposite.learned && nearerTheMirror(seen, own.histogram, opposite.histogram, distance);
}

void report(const std::string& message)
{
  std::cerr << "BackgroundMatcher: " << message << std::endl;
}
} // namespace

OrientationPDF matchBackground(const BackgroundModel& model, const BackgroundWall& wall, const BackgroundTiles& tiles,
                               const TileHistograms& histograms, const BackgroundMatcherParameters& parameters)
{
  OrientationPDF pdf;
  const std::size_t observed = tiles.tiles.size();
  if(!tiles.isValid || !histograms.isValid || histograms.histograms.size() != observed ||
     static_cast<int>(observed) < std::max(1, parameters.minTiles))
    return pdf;
  if(!fitsWall(model, wall))
    throw std::invalid_argument("matchBackground: the model (" + std::to_string(model.rows) + " x " +
                                std::to_string(model.columns) + " tiles) was not learned on this wall (" +
                                std::to_string(wall.rows) + " x " + std::to_string(wall.columns) + ")");

  Ring ring;
  ring.columns = wall.columns;
  ring.histograms.reserve(model.tiles.size());
  ring.learned.reserve(model.tiles.size());
  for(const LearnedTile& tile : model.tiles)
  {
    ring.histograms.push_back(tile.histogram);
    ring.learned.push_back(tile.learned ? 1 : 0);
  }
  setRowBins(ring);

  std::vector<RowObservation> rows(static_cast<std::size_t>(wall.rows));
  std::vector<int> ringIndices;
  std::vector<float> bearings;
  for(std::size_t j = 0; j < observed; ++j)
  {
    const VisibleTile& tile = tiles.tiles[j];
    if(tile.row < 0 || tile.row >= wall.rows || tile.column < 0 || tile.column >= wall.columns ||
       tile.index != tile.row * wall.columns + tile.column)
      throw std::invalid_argument("BackgroundTiles::tiles[" + std::to_string(j) + "]: index " +
                                  std::to_string(tile.index) + ", row " + std::to_string(tile.row) + ", column " +
                                  std::to_string(tile.column) + " is not a tile of the " + std::to_string(wall.rows) +
                                  " x " + std::to_string(wall.columns) + " wall");
    rows[static_cast<std::size_t>(tile.row)].columns.push_back(tile.column);
    rows[static_cast<std::size_t>(tile.row)].histograms.push_back(histograms.histograms[j]);
    rows[static_cast<std::size_t>(tile.row)].tiles.push_back(static_cast<int>(j));
    ringIndices.push_back(tile.index);
    bearings.push_back(tile.bearing);
  }

  std::vector<float> offsetCosts(static_cast<std::size_t>(wall.columns), 0.f);
  // Every observed tile's match at every offset. The full alignment writes them all; offsets the
  // hierarchical one does not evaluate keep -1: no matches, the undrifted tiles count.
  const std::size_t matches = observed * static_cast<std::size_t>(wall.columns);
  const std::unique_ptr<int[]> matchedStorage = std::make_unique_for_overwrite<int[]>(matches);
  const std::span<int> matched(matchedStorage.get(), matches);
  if(parameters.hierarchical && parameters.coarseFactor > 1 && wall.columns % parameters.coarseFactor == 0)
  {
    std::fill(matched.begin(), matched.end(), -1);
    addHierarchicalCosts(ring, rows, parameters, offsetCosts, matched);
  }
  else
    addRingCosts(ring, rows, parameters, offsetCosts, {}, matched);

  const Pose2f& estimate = tiles.robotPose;
  const std::vector<float> atEstimate = impliedOrientations(tileDirections(wall, model, estimate.translation),
                                                            wall.columns, ringIndices, bearings, matched);
  const std::vector<float> atMirror = impliedOrientations(tileDirections(wall, model, -estimate.translation),
                                                          wall.columns, ringIndices, bearings, matched);
  pdf.density = orientationDensity(offsetCosts, parameters.temperature, atEstimate, atMirror, estimate.rotation);
  pdf.peak = peakOrientation(pdf.density);
  pdf.mirroredProbability = mirroredProbability(pdf.density, estimate.rotation, parameters.mirrorWindow);
  pdf.informativeness = informativeness(pdf.density);
  pdf.tilesUsed = static_cast<int>(observed);
  pdf.isValid = true;
  return pdf;
}

bool contradictsPose(const OrientationPDF& pdf, float orientation, const BackgroundMatcherParameters& parameters)
{
  return pdf.isValid && pdf.informativeness >= parameters.minInformativeness &&
         (pdf.mirroredProbability > parameters.maxMirroredProbability ||
          angleDistance(pdf.peak, orientation) > parameters.maxPeakDeviation);
}

void learnBackground(BackgroundModel& model, const BackgroundTiles& tiles, const TileHistograms& histograms,
                     double time, const BackgroundMatcherParameters& parameters, std::vector<double>* surprisedSince)
{
  const bool gate = parameters.surpriseDistance > 0.f && surprisedSince;
  if(gate)
    surprisedSince->resize(model.tiles.size(), -1.0);
  const std::size_t observed = std::min(tiles.tiles.size(), histograms.histograms.size());
  for(std::size_t j = 0; j < observed; ++j)
  {
    const ColourHistogram& seen = histograms.histograms[j];
    const int index = tiles.tiles[j].index;
    if(isEmpty(seen) || index < 0 || index >= model.size())
      continue;
    LearnedTile& tile = model.tiles[static_cast<std::size_t>(index)];
    if(parameters.mirrorGate && tile.learned && looksLikeMirrorTile(model, index, seen, parameters.distance))
      continue;
    if(gate && tile.learned)
    {
      double& since = (*surprisedSince)[static_cast<std::size_t>(index)];
      if(histogramDistance(parameters.distance, seen, tile.histogram) <= parameters.surpriseDistance)
        since = -1.0;
      else
      {
        if(since < 0.0)
          since = time;
        if(time - since < parameters.lastingAfter)
          continue;
      }
    }
    // The plain mean of the first 1 / learningRate observations, a running average after.
    blendHistogram(tile.histogram, seen,
                   std::max(parameters.learningRate, 1.f / static_cast<float>(tile.timesSeen + 1)));
    ++tile.timesSeen;
    tile.lastSeen = time;
    tile.learned = tile.timesSeen >= parameters.learnedAfter;
  }
}

BackgroundMatcher::~BackgroundMatcher()
{
  if(started && unsaved)
    save();
}

void BackgroundMatcher::initialize()
{
  const Config& configuration = config();
  if(parameters->modelFile.empty())
    file = configuration.root() / "Locations" / configuration.selection().location / "backgroundModel.json";
  else
  {
    file = parameters->modelFile;
    if(file.is_relative())
      file = configuration.root() / file;
  }
  // Read even when not loading: a bad file must not be overwritten either way.
  loaded = BackgroundModelFile::load(file);
  mayOverwrite = loaded.mayOverwrite();
  // A read-only good model matters only to a robot that would save.
  if(!mayOverwrite && (parameters->saveModel || loaded.status != BackgroundModelFile::Status::loaded))
    report(loaded.message);
  if(!parameters->loadModel)
    loaded.status = BackgroundModelFile::Status::missing;
}

void BackgroundMatcher::startModel()
{
  started = true;
  model = emptyBackgroundModel(*backgroundWall);
  if(loaded.status == BackgroundModelFile::Status::loaded)
  {
    if(fitsWall(loaded.model, *backgroundWall))
      model = std::move(loaded.model);
    else
    {
      mayOverwrite = false;
      report(file.string() + ": background model learned on another wall (" + std::to_string(loaded.model.rows) +
             " x " + std::to_string(loaded.model.columns) + " tiles, this one has " +
             std::to_string(backgroundWall->rows) + " x " + std::to_string(backgroundWall->columns) +
             ", or tile 0 moved); left as it is and not overwritten; move it away to let the robot learn a new one");
    }
  }
  loaded = {};
  *backgroundModel = model;
}

bool BackgroundMatcher::mayLearn() const
{
  return backgroundTiles->isValid && tileHistograms->isValid && !backgroundTiles->tiles.empty() &&
         tileHistograms->histograms.size() == backgroundTiles->tiles.size() && robotPose->isValid &&
         robotPose->validity >= parameters->minPoseValidity &&
         sideConfidence->confidence >= parameters->minSideConfidence &&
         !contradictsPose(*orientationPDF, backgroundTiles->robotPose.rotation, *parameters);
}

void BackgroundMatcher::update()
{
  if(!started)
    startModel();
  if(!fitsWall(model, *backgroundWall))
    throw std::runtime_error("the BackgroundWall changed while running (now " + std::to_string(backgroundWall->rows) +
                             " x " + std::to_string(backgroundWall->columns) + " tiles)");

  const BackgroundTaking sharing{parameters->minTeacherSideConfidence, parameters->learnedAfter, parameters->distance};
  if(parameters->takeTeammatesTiles && takeSharedTiles(model, *sharedBackground, sharing, frameInfo->time).taken > 0)
  {
    *backgroundModel = model;
    unsaved = true;
  }
  *orientationPDF = matchBackground(model, *backgroundWall, *backgroundTiles, *tileHistograms, *parameters);
  if(mayLearn())
  {
    learnBackground(model, *backgroundTiles, *tileHistograms, frameInfo->time, *parameters, &surprisedSince);
    learnWallDepths(model, *backgroundTiles, *tileHistograms, backgroundTiles->robotPose.translation, frameInfo->time,
                    parameters->depth, {parameters->distance, parameters->learningRate, parameters->learnedAfter});
    *backgroundModel = model;
    unsaved = true;
  }
  if(unsaved && frameInfo->time - lastSave >= parameters->saveInterval)
  {
    save();
    lastSave = frameInfo->time;
  }
}

void BackgroundMatcher::save()
{
  if(!parameters->saveModel || !mayOverwrite)
    return;
  try
  {
    saveBackgroundModel(model, file, this);
    unsaved = false;
  }
  catch(const std::exception& e)
  {
    // The robot plays on with the model in memory; it retries at the next interval.
    report(e.what());
  }
}

MAKE_MODULE(BackgroundMatcher)
} // namespace tessera
