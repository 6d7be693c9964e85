// Dynamic-programming alignment of a run of observed tiles against the learned ring of
// wall tiles, once for every offset around the ring (Bader et al. 2012, Sec. 4.3): the
// scanline stereo matching idea, with the observed run as one scanline and the ring as
// the other, and occlusions taken into account.
#pragma once

#include <span>
#include <vector>

namespace tessera
{
struct AlignmentPenalties
{
  // An observed tile explained by something in front of the wall (a robot, a person):
  // it matches nothing, and the ring tile behind it is hidden rather than skipped.
  float occlusion = 0.3f;
  // Per ring tile by which consecutive matches drift from the offset, either way: the
  // ring tiles seen from the true pose are wider or narrower than the projected ones
  // (parallax, foreshortening). The first match pays for its drift from the offset too.
  float ringSkip = 0.15f;
  int maxShift = 1; // the most (ring tiles) a match may drift from the offset
};

/**
 * One row's observed tiles, ordered by bearing. expectedColumns[j] is the ring column
 * tile j shows if the pose estimate is right (offset 0); ordered by bearing, these run
 * counter-clockwise around the ring. costs[j * columns + c] is what matching observed
 * tile j with ring column c costs (a histogram distance, or the occlusion penalty where
 * the ring tile is not learned: no evidence either way).
 */
struct ObservedRun
{
  std::vector<int> expectedColumns;
  std::vector<float> costs;

  int size() const { return static_cast<int>(expectedColumns.size()); }
};

/**
 * Adds, for every offset d in [0, columns), the minimal cost of aligning the run with the
 * ring read from column expectedColumns[j] + d on, to offsetCosts[d] (size columns).
 * An alignment gives each observed tile either a match with ring column
 * expectedColumns[j] + d + s (|s| <= maxShift, columns never running backwards) or
 * "occluded". Cost: match costs + occlusion per occluded tile + ringSkip * |change of s|
 * summed over consecutive matches, starting from s = 0.
 * Only the given offsets if `offsets` is not empty (hierarchical matching refines a few).
 * If `matchedColumns` is not empty (size columns * tiles), the cheapest alignment at
 * offset d is written to matchedColumns[d * tiles + j]: the ring column tile j matched,
 * or -1 if it was occluded.
 * O(offsets * tiles * (2 maxShift + 1)^2).
 */
void addAlignmentCosts(const ObservedRun& run, int columns, const AlignmentPenalties& penalties,
                       std::span<float> offsetCosts, std::span<const int> offsets = {},
                       std::span<int> matchedColumns = {});
} // namespace tessera
