// A run of background ring columns as a team message carries it (version 2, after the 24
// bytes of TeamMessage.h): what a teammate learned of the background (Bader et al. 2012's
// knowledge base), coarse enough that a run of columns fits the SPL's 128 bytes. Layout,
// little-endian, from the start of the block:
//
//   offset size  field
//    0     2     columns of the teacher's wall (a wall of another size is not this one)
//    2     1     rows of the wall, 1..maxRows
//    3     2     first column of the run, < columns
//    5     1     columns in the run, >= 1 (the run wraps round the ring)
//    6     9 n   n = rows x run tiles, column by column, each row within a column:
//                  1 byte  times the teacher saw the tile, saturated at 255; 0: not learned
//                  1 byte  the square root of its pixel count, saturated at 255
//                  7 bytes its 14 bins, 4 bits each (bin 2k low, 2k + 1 high nibble): the
//                          square root of the bin times 15, rounded; the Bhattacharyya /
//                          Hellinger distance works on square roots, so its error is even
//                          over the bins (at most 1/30 a bin in that space)
#pragma once

#include "Libs/Colour/ColourHistogram.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tessera::team
{
constexpr std::size_t tilesHeaderSize = 6;
constexpr std::size_t tileSize = 9;
constexpr int maxRows = 8;

struct SharedTileData
{
  int timesSeen = 0; // 0: the teacher had not learned it (nothing to take)
  ColourHistogram histogram;
};

struct SharedTilesBlock
{
  int wallColumns = 0;
  int wallRows = 1;
  int firstColumn = 0;
  int runColumns = 0;
  std::vector<SharedTileData> tiles; // runColumns x wallRows, column by column

  std::size_t bytes() const { return tilesHeaderSize + tileSize * tiles.size(); }
};

/** The most columns of a wall with `rows` rows that fit in `bytes` bytes of block. */
int columnsFitting(std::size_t bytes, int rows);

/** Appends the block's bytes (see the layout); values beyond their fields are saturated. */
void encodeTiles(const SharedTilesBlock& block, std::vector<std::uint8_t>& bytes);
/** The block in exactly `size` bytes, or why they are none (sizes, rows, columns, run). */
std::optional<SharedTilesBlock> decodeTiles(const std::uint8_t* bytes, std::size_t size, std::string& why);
} // namespace tessera::team
