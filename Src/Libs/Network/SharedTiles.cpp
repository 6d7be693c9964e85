#include "Libs/Network/SharedTiles.h"

#include <algorithm>
#include <cmath>

namespace tessera::team
{
namespace
{
void put16(std::vector<std::uint8_t>& bytes, int value)
{
  const auto bits = static_cast<std::uint16_t>(std::clamp(value, 0, 65535));
  bytes.push_back(static_cast<std::uint8_t>(bits & 0xffu));
  bytes.push_back(static_cast<std::uint8_t>(bits >> 8));
}

int get16(const std::uint8_t* bytes)
{
  return bytes[0] | (bytes[1] << 8);
}

std::uint8_t nibble(float bin)
{
  const float root = std::sqrt(std::clamp(bin, 0.f, 1.f));
  return static_cast<std::uint8_t>(std::lround(15.f * (root == root ? root : 0.f)));
}
} // namespace

int columnsFitting(std::size_t bytes, int rows)
{
  if(bytes < tilesHeaderSize || rows < 1)
    return 0;
  return static_cast<int>((bytes - tilesHeaderSize) / (tileSize * static_cast<std::size_t>(rows)));
}

void encodeTiles(const SharedTilesBlock& block, std::vector<std::uint8_t>& bytes)
{
  put16(bytes, block.wallColumns);
  bytes.push_back(static_cast<std::uint8_t>(std::clamp(block.wallRows, 0, 255)));
  put16(bytes, block.firstColumn);
  bytes.push_back(static_cast<std::uint8_t>(std::clamp(block.runColumns, 0, 255)));
  for(const SharedTileData& tile : block.tiles)
  {
    bytes.push_back(static_cast<std::uint8_t>(std::clamp(tile.timesSeen, 0, 255)));
    const float pixels = std::max(0.f, tile.histogram.pixelCount);
    bytes.push_back(static_cast<std::uint8_t>(std::min(255L, std::lround(std::sqrt(pixels)))));
    for(std::size_t b = 0; b < ColourHistogram::numberOfBins; b += 2)
      bytes.push_back(
          static_cast<std::uint8_t>(nibble(tile.histogram.bins[b]) | (nibble(tile.histogram.bins[b + 1]) << 4)));
  }
}

std::optional<SharedTilesBlock> decodeTiles(const std::uint8_t* bytes, std::size_t size, std::string& why)
{
  if(size < tilesHeaderSize)
  {
    why = "background block of " + std::to_string(size) + " bytes, shorter than its header";
    return std::nullopt;
  }
  SharedTilesBlock block;
  block.wallColumns = get16(bytes);
  block.wallRows = bytes[2];
  block.firstColumn = get16(bytes + 3);
  block.runColumns = bytes[5];
  if(block.wallColumns < 1 || block.wallRows < 1 || block.wallRows > maxRows)
    why = "background block of a " + std::to_string(block.wallRows) + " x " + std::to_string(block.wallColumns) +
          " wall (rows 1.." + std::to_string(maxRows) + ", columns >= 1)";
  else if(block.firstColumn >= block.wallColumns || block.runColumns < 1 || block.runColumns > block.wallColumns)
    why = "background run of " + std::to_string(block.runColumns) + " columns from column " +
          std::to_string(block.firstColumn) + " on a wall of " + std::to_string(block.wallColumns);
  else if(const std::size_t tiles = static_cast<std::size_t>(block.runColumns * block.wallRows);
          size != tilesHeaderSize + tileSize * tiles)
    why = "background block of " + std::to_string(size) + " bytes, not " +
          std::to_string(tilesHeaderSize + tileSize * tiles) + " for " + std::to_string(tiles) + " tiles";
  if(!why.empty())
    return std::nullopt;

  for(const std::uint8_t* tile = bytes + tilesHeaderSize; tile < bytes + size; tile += tileSize)
  {
    SharedTileData data;
    data.timesSeen = tile[0];
    data.histogram.pixelCount = static_cast<float>(tile[1]) * static_cast<float>(tile[1]);
    float sum = 0.f;
    for(std::size_t b = 0; b < ColourHistogram::numberOfBins; ++b)
    {
      const int q = b % 2 == 0 ? (tile[2 + b / 2] & 0xf) : (tile[2 + b / 2] >> 4);
      const float root = static_cast<float>(q) / 15.f;
      data.histogram.bins[b] = root * root;
      sum += data.histogram.bins[b];
    }
    // Rounding each root leaves the sum a little off 1; the histograms are normalized.
    if(sum > 0.f)
      for(float& bin : data.histogram.bins)
        bin /= sum;
    block.tiles.push_back(data);
  }
  return block;
}
} // namespace tessera::team
