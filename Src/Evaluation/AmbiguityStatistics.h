// What matches with ambiguity events (MatchRules::ambiguity) say about each kind of
// disturbance, from the recoveries MatchStatistics finds, and the flips no event explains.
//
// Definitions (also written into the reports, see ambiguityDefinitions()):
// - Recovered within T s (T = 5, 10, 30): of the events of a kind judged for T, the share
//   recovered (as MatchStatistics defines it) with a recovery time <= T. Judged for T: recovered,
//   or watched for at least T + recoveryHold s after its end before the next disturbance or the
//   end of the match (so an event that the next one interrupts still counts where it is known
//   not to have recovered in time).
// - Time to recovery: median and 90th percentile of the recovered events' recovery times.
// - Wrong flip: a robot whose estimate had been correct (valid, not flipped, in game) for at
//   least recoveryHold s without a break turns to a flipped estimate, and no disturbance of
//   any kind (fall, penalty, placement, kidnap, restart, turned get-up) began or was running
//   between the start of that correct stretch and the flipped frame: nothing but the robot's
//   own estimation explains it.
// - Longest flipped stretch: s, the longest run of one robot's frames in game (READY, SET or
//   PLAYING, not penalized) whose estimate is valid and flipped, each frame weighted by the time
//   to the next one (as playing time is); a frame out of game, without a valid estimate or not
//   flipped ends it. Of several robots, the longest of any.
#pragma once

#include "Evaluation/MatchStatistics.h"

#include <array>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace tessera
{
/** The T of "recovered within T s". */
inline constexpr std::array<double, 3> recoveryLimits = {5.0, 10.0, 30.0};

struct KindRecovery
{
  DisturbanceType kind = DisturbanceType::fall;
  int events = 0;                                            // of this kind
  std::array<int, 3> judged = {0, 0, 0};                     // for each of recoveryLimits, the events judged for it
  std::array<int, 3> recovered = {0, 0, 0};                  // of those, recovered within it
  double within5 = std::numeric_limits<double>::quiet_NaN(); // recovered / judged
  double within10 = std::numeric_limits<double>::quiet_NaN();
  double within30 = std::numeric_limits<double>::quiet_NaN();
  double timeMedian = std::numeric_limits<double>::quiet_NaN(); // s, of the recovered
  double timeP90 = std::numeric_limits<double>::quiet_NaN();
};
TESSERA_SERIALIZE(KindRecovery, kind, events, judged, recovered, within5, within10, within30, timeMedian, timeP90)

struct AmbiguityStatistics
{
  std::vector<KindRecovery> kinds; // every DisturbanceType, in its order
  int wrongFlips = 0;
  double flippedShare = std::numeric_limits<double>::quiet_NaN(); // of playing time, as DirectionStatistics
  double longestFlipped = 0.0;                                    // s, of any robot
};
TESSERA_SERIALIZE(AmbiguityStatistics, kinds, wrongFlips, flippedShare, longestFlipped)

/** The DisturbanceTypes in order. */
const std::vector<DisturbanceType>& disturbanceTypes();

/**
 * Recovery after the disturbances of `kind` among `recoveries`; `watched[i]`: s from the end of
 * recoveries[i]'s disturbance to the next one or the end of the match (negative: never over).
 */
KindRecovery kindRecovery(std::span<const RecoveryOutcome> recoveries, std::span<const double> watched,
                          DisturbanceType kind, const StatisticsParameters& parameters);
/** Several matches' figures of one kind together: counts summed, times of all recovered events among `recoveries`. */
KindRecovery pooledRecovery(std::span<const KindRecovery> kinds, std::span<const RecoveryOutcome> recoveries);
/** watched (see kindRecovery) for the disturbances of `tracks`, in the order of computeStatistics()'s recoveries. */
std::vector<double> watchedTimes(std::span<const RobotTrack> tracks);

/** The wrong flips of one robot. */
int wrongFlips(const RobotTrack& track, const StatisticsParameters& parameters);

/** The longest flipped stretch of one robot (s). */
double longestFlipped(const RobotTrack& track, const StatisticsParameters& parameters);

/** Of `tracks` (pooled), whose statistics computeStatistics() gave as `statistics`. */
AmbiguityStatistics ambiguityStatistics(std::span<const RobotTrack> tracks, const DirectionStatistics& statistics,
                                        const StatisticsParameters& parameters);

/** The definitions above as text, keyed by statistic, for the reports. */
std::map<std::string, std::string> ambiguityDefinitions(const StatisticsParameters& parameters);
} // namespace tessera
