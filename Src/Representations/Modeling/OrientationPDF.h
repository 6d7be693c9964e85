// The background compass's output (Bader et al. 2012, Sec. 4.3): a probability density
// over 360 degrees of robot orientation in the field frame, from matching the observed
// tile histograms against the learned background. Provided by BackgroundMatcher; the
// SelfLocator multiplies each particle's weight by the density at its orientation.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Matching/OrientationDensity.h"

namespace tessera
{
struct OrientationPDF
{
  // density[k]: probability that the orientation lies within half a degree of k degrees.
  // Sums to 1; flat when there is no evidence.
  OrientationBins density = flat();
  float peak = 0.f;                 // most probable orientation (rad); says nothing if informativeness is 0
  float mirroredProbability = 0.5f; // that the pose estimate is the mirror image of the truth
  float informativeness = 0.f;      // 0: flat (nothing learned, too few tiles) .. 1: one bin
  int tilesUsed = 0;                // observed tiles matched this frame
  bool isValid = false;             // computed this frame from valid tiles; else flat

  float at(float orientation) const { return density[static_cast<std::size_t>(orientationBin(orientation))]; }

  static OrientationBins flat()
  {
    OrientationBins bins;
    bins.fill(1.f / orientationBins);
    return bins;
  }
};
TESSERA_REPRESENTATION(OrientationPDF, density, peak, mirroredProbability, informativeness, tilesUsed, isValid)
} // namespace tessera
