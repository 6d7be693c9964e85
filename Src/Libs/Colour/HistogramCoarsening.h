// Summing the histograms of adjacent tiles into coarser tiles, for hierarchical matching
// (Bader et al. 2012, Sec. 4.3: "it is also possible to combine histograms"). Sums are
// weighted by pixel count, i.e. the coarse histogram is that of all the fine tiles'
// pixels together.
#pragma once

#include "Libs/Colour/ColourHistogram.h"

#include <span>
#include <vector>

namespace tessera
{
/** The histogram of the union of the pixels of the given histograms. */
ColourHistogram mergeHistograms(std::span<const ColourHistogram> histograms);

/** A histogram at a place on the wall: row and column, in the units of its level. */
struct PlacedHistogram
{
  int row = 0;
  int column = 0;
  ColourHistogram histogram;
};

/**
 * Coarse tile (row, c) of the next level up is the sum of fine tiles (row, c * factor) ..
 * (row, c * factor + factor - 1). Only coarse tiles all of whose fine tiles are given
 * are produced (a partly seen coarse tile is dropped, like a partly seen fine one), in
 * the order of their first fine tile in the input. Throws if factor < 1.
 */
std::vector<PlacedHistogram> coarsenTiles(std::span<const PlacedHistogram> tiles, int factor);

/**
 * A whole ring of `columns` tiles a row, indexed row * columns + column, summed into
 * columns / factor coarse tiles a row, indexed the same way. Throws unless factor
 * divides columns and the ring has rows * columns histograms.
 */
std::vector<ColourHistogram> coarsenRing(std::span<const ColourHistogram> ring, int columns, int factor);
} // namespace tessera
