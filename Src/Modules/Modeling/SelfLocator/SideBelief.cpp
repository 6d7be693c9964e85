#include "Modules/Modeling/SelfLocator/SideBelief.h"

#include "Framework/Validation.h"
#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
namespace
{
/** Probability -> log-odds, kept finite. */
float logit(float p)
{
  p = std::clamp(p, 1e-4f, 1.f - 1e-4f);
  return std::log(p / (1.f - p));
}

float logistic(float x)
{
  return 1.f / (1.f + std::exp(-x));
}

/** How far apart two poses are, in m + rad. */
float apart(const Pose2f& a, const Pose2f& b)
{
  return (a.translation - b.translation).norm() + angleDistance(a.rotation, b.rotation);
}
} // namespace

void SideBeliefParameters::validate() const
{
  checkRange("sideWindow", sideWindow, 0.0, pi);
  checkNonNegative("compassSideGain", compassSideGain);
  if(!(compassReliability > 0.5f && compassReliability < 1.f))
    throw ValueError("compassReliability",
                     "must lie between 0.5 and 1 (exclusive), got " + std::to_string(compassReliability));
  checkRange("flipBelow", flipBelow, 0.0, 1.0);
  checkRange("knownSideConfidence", knownSideConfidence, 0.0, 1.0);
  checkRange("maxSideConfidence", maxSideConfidence, 0.0, 1.0);
}

SideBelief::SideBelief(const SideBeliefParameters& parameters) : parameters(parameters) {}

void SideBelief::set(float logOdds)
{
  const float bound = logit(parameters.maxSideConfidence);
  odds = std::clamp(logOdds, -bound, bound);
}

void SideBelief::reset(bool sideKnown)
{
  set(sideKnown ? logit(parameters.knownSideConfidence) : 0.f);
}

void SideBelief::followEstimate(const Pose2f& previous, const Pose2f& current, float jump)
{
  if(apart(current, previous) > jump)
    set(apart(current, previous.mirrored()) <= jump ? -odds : 0.f);
}

void SideBelief::observeCompass(const OrientationBins& density, float orientation)
{
  // A frame's density is far sharper than the compass is reliable: its errors come in runs
  // of up to two seconds at places where the background repeats, so one frame says at most
  // what compassReliability allows.
  const float mostEvidence = logit(parameters.compassReliability);
  const float evidence = logit(1.f - mirroredProbability(density, orientation, parameters.sideWindow));
  set(odds + parameters.compassSideGain * std::clamp(evidence, -mostEvidence, mostEvidence));
}

void SideBelief::fade(float replacedFraction)
{
  // Not while the side is decided: the SelfLocator then puts every new sample on the
  // believed side (with noise, resets never stop, and a fading belief fell below the
  // BackgroundMatcher's learning threshold before its ring was learned).
  if(!decided())
    set(odds * (1.f - replacedFraction));
}

void SideBelief::turnOver()
{
  set(-odds);
}

bool SideBelief::decided() const
{
  const float side = confidence();
  return side >= parameters.knownSideConfidence || side <= 1.f - parameters.knownSideConfidence;
}

bool SideBelief::estimateMirrored() const
{
  return confidence() < parameters.flipBelow;
}

float SideBelief::confidence() const
{
  return logistic(odds);
}

float SideBelief::confidence(float here, float mirrored, std::size_t particles) const
{
  const float prior = 0.5f / static_cast<float>(particles);
  return std::min(confidence(), (here + prior) / (here + mirrored + 2.f * prior));
}
} // namespace tessera
