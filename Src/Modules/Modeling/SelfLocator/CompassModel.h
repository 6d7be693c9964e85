// The SelfLocator's sensor model of the background compass (Bader et al. 2012, Sec. 4.3 and
// 5): each particle's weight is multiplied by the OrientationPDF's mass around its
// orientation. The density is used while it is valid and informative, peaked near the
// estimate's orientation or its mirror image's, and `useOrientationPDF` is on (off: the
// NoCompass baseline).
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"
#include "Representations/Modeling/OrientationPDF.h"

#include <optional>

namespace tessera
{
struct CompassParameters
{
  bool useOrientationPDF = true;    // off: the NoCompass baseline, the density is never used
  float minInformativeness = 0.05f; // 0..1: a flatter density is ignored
  float orientationFloor = 0.1f;    // 0..1: the density is mixed with this much of a flat one
  // rad either side of a particle's orientation over which the density is summed for its
  // weight: pi/2 weighs only the side (the lines give the orientation more precisely), 0 the
  // density at the orientation itself
  float orientationWindow = 1.5707964f;
  float maxCompassDeviation = 0.25f; // rad: a density peaked further from the estimate and its mirror image is ignored

  /** Shares in [0, 1], angles in [0, pi]. */
  void validate() const;
};
TESSERA_SERIALIZE(CompassParameters, useOrientationPDF, minInformativeness, orientationFloor, orientationWindow,
                  maxCompassDeviation)

class CompassModel
{
public:
  explicit CompassModel(const CompassParameters& parameters = {});

  /** Whether `pdf` is evidence this frame, given the estimate if it is known. */
  bool usable(const OrientationPDF& pdf, const std::optional<Pose2f>& knownEstimate) const;

  /** This frame's weight for every orientation bin, from `density`. */
  void prepare(const OrientationBins& density);

  /** The weight of a particle at `orientation` (rad), from the last prepare(). */
  float factor(float orientation) const;

private:
  CompassParameters parameters;
  OrientationBins factors{};
};
} // namespace tessera
