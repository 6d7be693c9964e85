#include "Tools/Background/BackgroundSharing.h"

#include <algorithm>
#include <map>

namespace tessera
{
std::optional<team::SharedTilesBlock> nextTeachingRun(const BackgroundModel& model, int& next, std::size_t bytes)
{
  const int columns = model.columns, rows = model.rows;
  const int run = std::min(columns, team::columnsFitting(bytes, rows));
  if(columns < 1 || rows < 1 || rows > team::maxRows || run < 1 || model.size() != rows * columns)
    return std::nullopt;
  const auto learnedColumn = [&](int column)
  {
    for(int row = 0; row < rows; ++row)
      if(model.tile(row, column).learned)
        return true;
    return false;
  };
  next = ((next % columns) + columns) % columns;
  int first = next;
  while(!learnedColumn(first))
  {
    first = (first + 1) % columns;
    if(first == next)
      return std::nullopt;
  }
  team::SharedTilesBlock block;
  block.wallColumns = columns;
  block.wallRows = rows;
  block.firstColumn = first;
  block.runColumns = run;
  for(int k = 0; k < run; ++k)
    for(int row = 0; row < rows; ++row)
    {
      const LearnedTile& tile = model.tile(row, (first + k) % columns);
      block.tiles.push_back({tile.learned ? std::max(1, tile.timesSeen) : 0, tile.histogram});
    }
  next = (first + run) % columns;
  return block;
}

namespace
{
bool usable(const SharedTile& tile, const BackgroundModel& model, const BackgroundTaking& rules)
{
  return tile.timesSeen > 0 && tile.teacherSideConfidence >= rules.minTeacherSideConfidence &&
         tile.wallRows == model.rows && tile.wallColumns == model.columns && tile.row >= 0 && tile.row < model.rows &&
         tile.column >= 0 && tile.column < model.columns;
}

/** Whether `teacher`'s usable tiles fit this model's learned tiles better mirrored than as they are. */
bool mirroredRing(const BackgroundModel& model, const SharedBackground& shared, int teacher,
                  const BackgroundTaking& rules)
{
  float asTheyAre = 0.f, mirrored = 0.f;
  int compared = 0;
  for(const SharedTile& tile : shared.tiles)
  {
    if(tile.teacher != teacher || !usable(tile, model, rules))
      continue;
    const LearnedTile& same = model.tile(tile.row, tile.column);
    const LearnedTile& opposite = model.mirrorTile(tile.row, tile.column);
    if(!same.learned || !opposite.learned)
      continue;
    asTheyAre += histogramDistance(rules.distance, tile.histogram, same.histogram);
    mirrored += histogramDistance(rules.distance, tile.histogram, opposite.histogram);
    ++compared;
  }
  // One tile alone may look like another anywhere; two or more that fit the mirrored columns better do not.
  return compared >= 2 && mirrored < asTheyAre;
}
} // namespace

TakenTiles takeSharedTiles(BackgroundModel& model, const SharedBackground& shared, const BackgroundTaking& rules,
                           double time)
{
  TakenTiles count;
  std::map<int, bool> refusedTeacher;
  for(const SharedTile& tile : shared.tiles)
    if(!refusedTeacher.count(tile.teacher))
      refusedTeacher[tile.teacher] = mirroredRing(model, shared, tile.teacher, rules);
  for(const SharedTile& taught : shared.tiles)
  {
    if(!usable(taught, model, rules) || refusedTeacher[taught.teacher])
    {
      ++count.refused;
      continue;
    }
    LearnedTile& tile = model.tiles[static_cast<std::size_t>(taught.row * model.columns + taught.column)];
    if(tile.learned)
    {
      ++count.kept;
      continue;
    }
    // Own observations and the teacher's, each by how many they are.
    const float own = static_cast<float>(std::max(0, tile.timesSeen));
    const float theirs = static_cast<float>(taught.timesSeen);
    const bool ownEmpty = !(tile.histogram.pixelCount > 0.f);
    const float w = ownEmpty ? 1.f : theirs / (own + theirs);
    for(std::size_t b = 0; b < ColourHistogram::numberOfBins; ++b)
      tile.histogram.bins[b] += w * (taught.histogram.bins[b] - tile.histogram.bins[b]);
    tile.histogram.pixelCount += w * (taught.histogram.pixelCount - tile.histogram.pixelCount);
    tile.timesSeen = std::max(tile.timesSeen, rules.learnedAfter);
    tile.lastSeen = time;
    tile.learned = true;
    ++count.taken;
  }
  return count;
}
} // namespace tessera
