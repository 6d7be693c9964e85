// The virtual wall around the field that the background tiles live on (Bader et al.
// 2012, Sec. 4.1): rows of equal tiles with fixed world corners and fixed indices,
// point-symmetric about the field centre, so that tile (row, column) and tile
// (row, column + columns / 2) are mirror images. Provided by BackgroundWallProvider
// from FieldDimensions and `backgroundWallProvider.json`.
//
// Where a venue's background really stands is seldom known: a column of the wall may stand
// at any of `depthScales` times its distance from the field centre (its corners pushed out
// along the ground, their heights kept), and the knowledge base learns which depth shows the
// same background from everywhere (BackgroundModel::columnDepth). Depth 0 is the wall as set up.
#pragma once

#include "Framework/Representation.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace tessera
{
struct WallTile
{
  int index = 0;  // row * columns + column
  int row = 0;    // 0 is the lowest row; a ceiling row, if any, is the last
  int column = 0; // around the wall, counter-clockwise seen from above
  // Field-frame corners, counter-clockwise seen from the field side (for a ceiling
  // tile: seen from below): bottom-left, bottom-right, top-right, top-left.
  std::array<Eigen::Vector3f, 4> corners{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(),
                                         Eigen::Vector3f::Zero()};
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
};
TESSERA_SERIALIZE(WallTile, index, row, column, corners, centre)

struct BackgroundWall
{
  int rows = 0;
  int columns = 0;             // even: the wall is point-symmetric
  std::vector<WallTile> tiles; // tiles[index]
  // The depths a column may stand at, as factors of its distance from the field centre
  // (each >= 1: nearer than the wall as set up would stand on the carpet's border).
  std::vector<float> depthScales = {1.f};

  int depths() const { return static_cast<int>(depthScales.size()); }
  int size() const { return static_cast<int>(tiles.size()); }
  const WallTile& tile(int row, int column) const { return tiles[static_cast<std::size_t>(row * columns + column)]; }
  int mirrorColumn(int column) const { return (column + columns / 2) % columns; }
  int mirrorIndex(int index) const { return (index / columns) * columns + mirrorColumn(index % columns); }
  /** A point of the wall (a corner or centre) with its column at `depth`. */
  Eigen::Vector3f atDepth(const Eigen::Vector3f& point, int depth) const
  {
    const float scale = depthScales[static_cast<std::size_t>(depth)];
    return {scale * point.x(), scale * point.y(), point.z()};
  }
};
TESSERA_REPRESENTATION(BackgroundWall, rows, columns, tiles, depthScales)
} // namespace tessera
