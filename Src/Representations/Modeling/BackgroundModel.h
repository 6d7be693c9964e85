// The knowledge base of the background compass (Bader et al. 2012, Sec. 4.3-4.4): one
// learned colour histogram per wall tile (every row), with how often and how recently
// it was seen. Provided by BackgroundMatcher, which learns it while the localization is
// confident and keeps it per location in `backgroundModel.json`.
// With a wall of several depths (BackgroundWall::depthScales) it also learns each column at
// every depth side by side and keeps the depth at which views from different places on the
// field agree best: the nearer the depth to where the background really stands, the less the
// view of a tile changes as the robot moves (parallax, as in stereo matching).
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

/** One tile at one candidate depth: what it shows there and how well that predicts views from elsewhere. */
struct DepthTile
{
  ColourHistogram histogram;                            // running average of the views at this depth
  int timesSeen = 0;                                    // views that taught it
  Eigen::Vector2f taughtFrom = Eigen::Vector2f::Zero(); // running average of where they were taken (m)
  // Forgetting sums over the views after the first: the distance of each to `histogram` before it
  // taught it, weighted by how far it was taken from `taughtFrom` (a view from where the tile
  // was learned says nothing about depth), and the weights.
  float error = 0.f;
  float weight = 0.f;
};
TESSERA_SERIALIZE(DepthTile, histogram, timesSeen, taughtFrom, error, weight)

struct BackgroundModel
{
  static constexpr int currentFormatVersion = 2; // of the saved file; bump when its meaning changes

  int formatVersion = currentFormatVersion;
  // The wall the model was learned on (BackgroundWall rows, columns, the centre of tile 0 and
  // the depths): a model of another wall is incompatible.
  int rows = 0;
  int columns = 0;
  Eigen::Vector3f tile0Centre = Eigen::Vector3f::Zero();
  std::vector<float> depthScales = {1.f};
  std::vector<LearnedTile> tiles; // tiles[row * columns + column], as BackgroundWall::tiles
  // The depth (index into depthScales) each column's tiles in `tiles` are learned at and seen at.
  std::vector<int> columnDepth;
  // With more than one depth, every depth learned side by side: depthTiles[(depth * rows + row) *
  // columns + column]; empty otherwise.
  std::vector<DepthTile> depthTiles;

  int size() const { return static_cast<int>(tiles.size()); }
  const LearnedTile& tile(int row, int column) const { return tiles[static_cast<std::size_t>(row * columns + column)]; }
  /** The tile half the ring on in the same row: what a robot at the mirrored pose sees there (BackgroundWall). */
  const LearnedTile& mirrorTile(int row, int column) const { return tile(row, (column + columns / 2) % columns); }
  /** The depth column `column` stands at; 0 (the wall as set up) for a model that keeps none. */
  int depthOf(int column) const
  {
    return static_cast<std::size_t>(column) < columnDepth.size() ? columnDepth[static_cast<std::size_t>(column)] : 0;
  }
  DepthTile& depthTile(int depth, int index) { return depthTiles[static_cast<std::size_t>(depth * size() + index)]; }
  const DepthTile& depthTile(int depth, int index) const
  {
    return depthTiles[static_cast<std::size_t>(depth * size() + index)];
  }
  int learnedCount() const
  {
    int count = 0;
    for(const LearnedTile& tile : tiles)
      count += tile.learned ? 1 : 0;
    return count;
  }
};
TESSERA_REPRESENTATION(BackgroundModel, formatVersion, rows, columns, tile0Centre, depthScales, tiles, columnDepth,
                       depthTiles)
} // namespace tessera
