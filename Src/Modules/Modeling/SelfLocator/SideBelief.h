// The SelfLocator's belief in the playing direction: the log-odds that its pose estimate
// is not the mirror image of the truth through the field centre (Bader et al. 2012, Sec. 5).
// The field's percepts are point-symmetric and add nothing to it. It comes from
//   - the start: the rules place robots on their own half, which decides the side;
//   - the background compass: each frame, its odds of the estimate's orientation against
//     the opposite one, clamped (the compass errs in runs) and taken in with a gain;
// when the estimate jumps (relocalized, or a fall turned the robot), the belief goes with
// whichever of the new estimate and its mirror image continues the old one more plausibly
// (the robot does not teleport: a motion prior over pose distance), so a jump to the mirror
// image turns it over and a jump as near the one as the other loses it; and it fades with
// sensor resets while undecided. It saturates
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
  // The motion prior that carries the belief across a jump of the estimate and sides new
  // samples: how far the robot plausibly moved, in m, with a turn counting metresPerRadian a
  // radian (a fall turns a robot freely but moves it little), plus a small chance that it was
  // carried anywhere (by a person, a referee).
  float moveScale = 0.5f;           // m
  float metresPerRadian = 0.2f;     // m
  float teleportProbability = 0.01f;

  /** A window in [0, pi], a gain >= 0, confidences in [0, 1], a reliability in (0.5, 1), a scale > 0, a probability in (0, 1]. */
  void validate() const;
};
TESSERA_SERIALIZE(SideBeliefParameters, sideWindow, compassSideGain, compassReliability, flipBelow, knownSideConfidence,
                  maxSideConfidence, moveScale, metresPerRadian, teleportProbability)

class SideBelief
{
public:
  explicit SideBelief(const SideBeliefParameters& parameters = {});

  /** A new start: placed on the own half by the rules (the side is known), or anywhere (undecided). */
  void reset(bool sideKnown);

  /**
   * The log-odds that the robot, last at `last`, is now at `pose` rather than at its mirror
   * image (which the symmetric percepts support as well), by the motion prior: a pose d away
   * (m, turns by metresPerRadian) is (1 - teleportProbability) exp(-d / moveScale) +
   * teleportProbability plausible. Near 0 where both are far from `last`.
   */
  float continuation(const Pose2f& last, const Pose2f& pose) const;

  /**
   * The estimate moved from `previous` to `current`. Further than `jump` (m + rad, the
   * particle cluster's extent): the truth was at `previous` or its mirror image and is now
   * at `current` or its mirror image; the belief becomes the odds of `current` by the
   * continuation of each (the old belief unchanged where one continues `previous` far better
   * than the other, turned over at the mirror image, lost halfway between).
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
