// The SelfLocator's belief in the playing direction: the log-odds that its pose estimate
// is not the mirror image of the truth through the field centre (Bader et al. 2012, Sec. 5).
// The field's percepts are point-symmetric and add nothing to it. It comes from
//   - the start: the rules place robots on their own half, which decides the side;
//   - the background compass: each frame, its odds of the estimate's orientation against
//     the opposite one, clamped (the compass errs in runs) and taken in with a gain;
// it turns over with the estimate when that jumps to its mirror image, is lost when the
// estimate jumps elsewhere, and fades with sensor resets while undecided. It saturates
// at maxSideConfidence either way, so that it can still turn within a few seconds.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Matching/OrientationDensity.h"
#include "Libs/Math/Pose2f.h"

#include <cstddef>

namespace tessera
{
struct SideBeliefParameters
{
  float sideWindow = 1.5707964f;     // rad either side of the estimate's orientation whose compass mass counts for it
  float compassSideGain = 0.1f;      // no unit: share of a frame's clamped compass log-odds added to the belief
  float compassReliability = 0.85f;  // probability in (0.5, 1): the most a single frame's compass is believed
  float flipBelow = 0.1f;            // confidence below which the particles are mirrored
  float knownSideConfidence = 0.99f; // confidence after a placement on the own half; from it on the side is decided
  float maxSideConfidence = 0.999f;  // confidence at which the belief saturates either way, so that it can turn quickly

  /** A window in [0, pi], a gain >= 0, confidences in [0, 1], a reliability in (0.5, 1). */
  void validate() const;
};
TESSERA_SERIALIZE(SideBeliefParameters, sideWindow, compassSideGain, compassReliability, flipBelow, knownSideConfidence,
                  maxSideConfidence)

class SideBelief
{
public:
  explicit SideBelief(const SideBeliefParameters& parameters = {});

  /** A new start: placed on the own half by the rules (the side is known), or anywhere (undecided). */
  void reset(bool sideKnown);

  /**
   * The estimate moved from `previous` to `current`. Further than `jump` (m + rad) to the
   * mirror image of `previous`: the same belief about the other hypothesis; further than
   * `jump` elsewhere (relocalized after being moved): the symmetric percepts cannot say
   * on which side, so the belief is lost.
   */
  void followEstimate(const Pose2f& previous, const Pose2f& current, float jump);

  /** Takes in a compass density's odds of `orientation` (the estimate's) against `orientation + pi`. */
  void observeCompass(const OrientationBins& density, float orientation);

  /** Adds other evidence (the teammates'): log-odds that the estimate is not the mirror image. */
  void addEvidence(float logOdds) { set(odds + logOdds); }

  /** New samples drawn from the symmetric percepts (`replacedFraction` of all) may lie on either side. */
  void fade(float replacedFraction);

  /** The estimate was replaced by its mirror image: the belief is about that one now. */
  void turnOver();

  /** Whether the belief is as sure as a placement by the rules makes it, either way. */
  bool decided() const;
  /** Whether the belief says the estimate is the mirror image of the truth. */
  bool estimateMirrored() const;
  /** The probability that the estimate is not the mirror image of the truth. */
  float confidence() const;
  /**
   * The confidence, bounded by the particles: where they keep both hypotheses, the
   * mirror image is as likely as its share of the weight near the two (`here` near the
   * estimate, `mirrored` near its mirror image; half a particle of prior on each).
   */
  float confidence(float here, float mirrored, std::size_t particles) const;
  /** The log-odds that the estimate is not the mirror image of the truth. */
  float logOdds() const { return odds; }

private:
  /** Sets the log-odds, saturated at maxSideConfidence. */
  void set(float logOdds);

  SideBeliefParameters parameters;
  float odds = 0.f;
};
} // namespace tessera
