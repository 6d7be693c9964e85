#include "Modules/Modeling/SelfLocator/CompassModel.h"

#include "Framework/Validation.h"
#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
void CompassParameters::validate() const
{
  checkRange("minInformativeness", minInformativeness, 0.0, 1.0);
  checkRange("orientationFloor", orientationFloor, 0.0, 1.0);
  checkRange("orientationWindow", orientationWindow, 0.0, pi);
  checkRange("maxCompassDeviation", maxCompassDeviation, 0.0, pi);
}

CompassModel::CompassModel(const CompassParameters& parameters) : parameters(parameters) {}

bool CompassModel::usable(const OrientationPDF& pdf, const std::optional<Pose2f>& knownEstimate) const
{
  if(!parameters.useOrientationPDF || !pdf.isValid || pdf.informativeness < parameters.minInformativeness)
    return false;
  // The percepts leave two orientations, the estimate's and its mirror image's; a density
  // that supports neither (e.g. matched against a partly learned background) is not
  // evidence for either and is left out.
  if(!knownEstimate)
    return true;
  const float deviation = angleDistance(pdf.peak, knownEstimate->rotation);
  return std::min(deviation, pi - deviation) <= parameters.maxCompassDeviation;
}

void CompassModel::prepare(const OrientationBins& density)
{
  // The density's mass within orientationWindow of each bin, against a flat density's:
  // a window of 90 degrees asks the compass only what the symmetric field leaves open
  // (which of two opposite orientations), not the finer orientation the lines give better.
  const int half =
      std::clamp(static_cast<int>(std::lround(radToDeg(parameters.orientationWindow))), 0, orientationBins / 2 - 1);
  const float flat = static_cast<float>(2 * half + 1) / static_cast<float>(orientationBins);
  const float floor = std::clamp(parameters.orientationFloor, 0.f, 1.f);
  float mass = 0.f;
  for(int k = -half; k <= half; ++k)
    mass += density[static_cast<std::size_t>((k + orientationBins) % orientationBins)];
  for(int bin = 0; bin < orientationBins; ++bin)
  {
    factors[static_cast<std::size_t>(bin)] = floor + (1.f - floor) * std::max(0.f, mass) / flat;
    // Slide the window one bin on.
    mass += density[static_cast<std::size_t>((bin + half + 1) % orientationBins)] -
            density[static_cast<std::size_t>((bin - half + orientationBins) % orientationBins)];
  }
}

float CompassModel::factor(float orientation) const
{
  return factors[static_cast<std::size_t>(orientationBin(orientation))];
}
} // namespace tessera
