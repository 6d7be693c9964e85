// Distances between two normalized colour histograms, each 0 for equal histograms:
//   chiSquare      sum (a-b)^2 / (a+b) over bins with a+b > 0      in [0, 2]
//   bhattacharyya  sqrt(1 - sum sqrt(a*b)) (Hellinger form)         in [0, 1]
//   intersection   1 - sum min(a, b)                                in [0, 1]
//   l1             sum |a-b|                                        in [0, 2]
// An empty histogram (pixelCount 0, all bins 0) is at the largest distance from any
// non-empty one, and at distance 0 from another empty one.
#pragma once

#include "Framework/EnumNames.h"
#include "Libs/Colour/ColourHistogram.h"

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace tessera
{
enum class HistogramDistance
{
  chiSquare,
  bhattacharyya,
  intersection,
  l1
};
TESSERA_ENUM(HistogramDistance, {HistogramDistance::chiSquare, "chiSquare"},
             {HistogramDistance::bhattacharyya, "bhattacharyya"}, {HistogramDistance::intersection, "intersection"},
             {HistogramDistance::l1, "l1"})

float chiSquareDistance(const ColourHistogram& a, const ColourHistogram& b);
float bhattacharyyaDistance(const ColourHistogram& a, const ColourHistogram& b);
float intersectionDistance(const ColourHistogram& a, const ColourHistogram& b);
float l1Distance(const ColourHistogram& a, const ColourHistogram& b);

/** The distance of the given kind. */
float histogramDistance(HistogramDistance kind, const ColourHistogram& a, const ColourHistogram& b);

/**
 * The bins of `count` histograms, bin by bin: bins[i * count + c] is bin i of histogram c.
 * The layout histogramDistances reads, so that it can take many histograms at once.
 */
std::vector<float> binMajor(std::span<const ColourHistogram> histograms);

/**
 * The distance of the given kind from `a` to each of the `count` histograms held bin by
 * bin in `bins` (binMajor), into distances[0 .. count): exactly the numbers
 * histogramDistance gives one by one (the same operations in the same order for each
 * pair, but for terms of an empty bin of `a` that add nothing), computed for all at once in
 * loops that the compiler makes SIMD. For histograms: bins finite and >= 0.
 */
void histogramDistances(HistogramDistance kind, const ColourHistogram& a, const float* bins, std::size_t count,
                        float* distances);
} // namespace tessera
