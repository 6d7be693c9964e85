// The knowledge base of the background compass (Bader et al. 2012, Sec. 4.3-4.4): one
// learned colour histogram per wall tile (every row), with how often and how recently
// it was seen. Provided by BackgroundMatcher, which learns it while the localization is
// confident and keeps it per location in `backgroundModel.json`.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Colour/ColourHistogram.h"

#include <Eigen/Core>
#include <vector>

namespace tessera
{
struct LearnedTile
{
  ColourHistogram histogram; // running average of what was seen there
  int timesSeen = 0;
  double lastSeen = 0.0; // FrameInfo::time of the last observation, in the run that made it (s)
  bool learned = false;  // seen often enough to be evidence; unlearned tiles carry none
};
TESSERA_SERIALIZE(LearnedTile, histogram, timesSeen, lastSeen, learned)

struct BackgroundModel
{
  static constexpr int currentFormatVersion = 1; // of the saved file; bump when its meaning changes

  int formatVersion = currentFormatVersion;
  // The wall the model was learned on (BackgroundWall rows, columns and the centre of
  // tile 0): a model of another wall is incompatible.
  int rows = 0;
  int columns = 0;
  Eigen::Vector3f tile0Centre = Eigen::Vector3f::Zero();
  std::vector<LearnedTile> tiles; // tiles[row * columns + column], as BackgroundWall::tiles

  int size() const { return static_cast<int>(tiles.size()); }
  const LearnedTile& tile(int row, int column) const { return tiles[static_cast<std::size_t>(row * columns + column)]; }
  /** The tile half the ring on in the same row: what a robot at the mirrored pose sees there (BackgroundWall). */
  const LearnedTile& mirrorTile(int row, int column) const { return tile(row, (column + columns / 2) % columns); }
  int learnedCount() const
  {
    int count = 0;
    for(const LearnedTile& tile : tiles)
      count += tile.learned ? 1 : 0;
    return count;
  }
};
TESSERA_REPRESENTATION(BackgroundModel, formatVersion, rows, columns, tile0Centre, tiles)
} // namespace tessera
