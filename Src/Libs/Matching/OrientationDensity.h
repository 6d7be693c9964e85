// From alignment costs per ring offset to a probability density over 360 degrees of robot
// orientation (Bader et al. 2012, Sec. 4.3), and what can be read off such a density:
// its peak, the odds of the mirrored orientation, how informative it is.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

namespace tessera
{
constexpr int orientationBins = 360;
using OrientationBins = std::array<float, orientationBins>; // bin k: orientations within half a degree of k degrees

/** The bin of an orientation (rad, any range). */
int orientationBin(float orientation);
/** The orientation at a bin's centre, normalized to (-pi, pi]. */
float binOrientation(int bin);

/**
 * The orientation each ring offset implies. Seen from a position, directions[i] is the
 * unit vector (field frame) towards wall tile i (= row * columns + column). Observed
 * tile j lies at bearings[j] in the robot frame and shows tile ringIndices[j] at offset 0.
 * At offset d it matched ring column matchedColumns[d * tiles + j] of its row (-1:
 * occluded, no say); without matches (matchedColumns empty, or all occluded at d) it
 * shows the tile d columns further counter-clockwise. Each match implies the
 * orientation direction - bearing; returned, for every offset, their circular mean.
 */
std::vector<float> impliedOrientations(std::span<const Eigen::Vector2f> directions, int columns,
                                       std::span<const int> ringIndices, std::span<const float> bearings,
                                       std::span<const int> matchedColumns = {});

/**
 * Reads values given at points around the circle (orientations[i], in the order the
 * points follow each other counter-clockwise, the last followed by the first) into
 * bins, by linear interpolation between neighbouring points along the shorter arc.
 * Where arcs overlap (the points step backwards), the larger value wins.
 */
void interpolateAroundCircle(std::span<const float> orientations, std::span<const float> values, OrientationBins& bins);

/**
 * The density over orientation from the alignment cost of every ring offset: the
 * likelihood exp(-(cost - least cost) / temperature), placed at the orientation each
 * offset implies, interpolated around the circle and normalized.
 * The symmetric field leaves two hypotheses, the pose estimate and its mirror image
 * through the field centre, and one offset implies different orientations at the two
 * positions. Orientation phi reads the likelihood at the estimate with weight
 * (1 + cos(phi - estimatedOrientation)) / 2 and at the mirror image with the rest:
 * exact for both hypotheses, smooth in between.
 */
OrientationBins orientationDensity(std::span<const float> offsetCosts, float temperature,
                                   std::span<const float> orientationsAtEstimate,
                                   std::span<const float> orientationsAtMirror, float estimatedOrientation);

/** Scales bins to sum 1; flat if they sum to 0 or less. */
void normalize(OrientationBins& bins);

/** The centre of the most probable bin (the first of equals). */
float peakOrientation(const OrientationBins& density);

/**
 * The probability of `orientation + pi` against `orientation`: the mass within `window`
 * (rad, at most pi/2) of the opposite orientation over the mass within `window` of
 * either. 0.5 if there is none.
 */
float mirroredProbability(const OrientationBins& density, float orientation, float window);

/** 1 - entropy / entropy of the flat density: 0 for a flat density, 1 for a single bin. */
float informativeness(const OrientationBins& density);
} // namespace tessera
