// What a simulated match says about the playing direction: from each robot's camera
// frames (true and estimated pose, side confidence, the compass's density) and its
// disturbances (falls, penalties, placements), the statistics the paper did not have.
//
// Definitions (also written into every report, see statisticsDefinitions()):
// - Flipped: the estimate e is closer to the mirror image m of the truth t (through the
//   field centre) than to t, where d(a, b)^2 = |a.xy - b.xy|^2 + (l * angle(a - b))^2 and
//   l = metresPerRadian.
// - Playing time: frames in PLAYING while not penalized, each weighted by the time to the
//   next frame. Correct / flipped / unknown share: parts of it with a valid estimate that is
//   not flipped / is flipped, and with no valid estimate.
// - Position and orientation error: |e.xy - t.xy| and |angle(e - t)| over playing frames
//   with a valid estimate that is not flipped; median and 95th percentile (linear
//   interpolation between order statistics).
// - Compass alone: over playing frames whose OrientationPDF is valid and used at least
//   minCompassTiles tiles: error of the density's peak against the true orientation, and the
//   share of frames in which it rejects the mirrored direction, i.e. puts more than half its
//   mass within 90 degrees of the true orientation.
// - Recovery: after each fall (from the moment the robot is upright again), penalty (from
//   its return to the field) and placement, the robot has recovered once it keeps a valid,
//   not flipped estimate for recoveryHold s without a break (frames in READY, SET or PLAYING,
//   not penalized); the recovery time is from the end of the disturbance to the start of
//   that stretch, which must begin within maxRecoveryTime. If the next disturbance or the
//   end of the match comes first, the event is "interrupted" and left out of the rate.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"
#include "Representations/Infrastructure/GameState.h"

#include <limits>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace tessera
{
struct StatisticsParameters
{
  float metresPerRadian = 1.f;  // weight of an orientation difference against a position difference in the flip test
  int minCompassTiles = 4;      // frames with fewer observed tiles say nothing about the compass
  float recoveryHold = 2.f;     // s of correct direction without a break that count as recovered
  float maxRecoveryTime = 30.f; // s after a disturbance within which that stretch must begin

  /** A weight and times > 0, at least one tile. */
  void validate() const;
};
TESSERA_SERIALIZE(StatisticsParameters, metresPerRadian, minCompassTiles, recoveryHold, maxRecoveryTime)

/** One camera frame of one robot, as the statistics see it (poses in the robot's team frame). */
struct RobotFrame
{
  double time = 0.0;
  GamePhase phase = GamePhase::playing;
  bool penalized = false;
  bool upright = true;
  Pose2f truth;
  Pose2f estimate;
  bool estimateValid = false;
  float sideConfidence = 0.5f;
  bool compassValid = false;                      // OrientationPDF::isValid
  int compassTiles = 0;                           // OrientationPDF::tilesUsed
  float compassPeak = 0.f;                        // rad
  float compassTrueMass = 0.5f;                   // density mass within 90 degrees of the true orientation
  Eigen::Vector2f ball = Eigen::Vector2f::Zero(); // where the ball truly is (field frame of the robot's team)
};

enum class DisturbanceType
{
  fall,
  penalty,
  placement,
  mirrorKidnap, // the ambiguity events (Referee.h); a turned get-up's fall is one, not a fall
  restart,
  turnedGetUp
};
TESSERA_ENUM(DisturbanceType, {DisturbanceType::fall, "fall"}, {DisturbanceType::penalty, "penalty"},
             {DisturbanceType::placement, "placement"}, {DisturbanceType::mirrorKidnap, "mirrorKidnap"},
             {DisturbanceType::restart, "restart"}, {DisturbanceType::turnedGetUp, "turnedGetUp"})

/** Something that knocks a robot's localization: from `start` until `end` (s; end < 0: never over). */
struct Disturbance
{
  DisturbanceType type = DisturbanceType::fall;
  double start = 0.0;
  double end = 0.0;
};

/** One robot's match: its frames in time order and its disturbances. */
struct RobotTrack
{
  std::vector<RobotFrame> frames;
  std::vector<Disturbance> disturbances;
};

/** Median, 95th percentile, mean and count of a sample; NaN (null in JSON) when it is empty. */
struct Quantiles
{
  int count = 0;
  double median = std::numeric_limits<double>::quiet_NaN();
  double p95 = std::numeric_limits<double>::quiet_NaN();
  double mean = std::numeric_limits<double>::quiet_NaN();
};
TESSERA_SERIALIZE(Quantiles, count, median, p95, mean)

/** The q-quantile (0..1) by linear interpolation between order statistics; NaN if empty. */
double quantile(std::vector<double> values, double q);
Quantiles quantiles(const std::vector<double>& values);

/** How a robot's belief in the playing direction came through a disturbance. */
enum class Recovery
{
  recovered,    // correct for recoveryHold within maxRecoveryTime after it
  notRecovered, // not in that time
  interrupted   // the next disturbance, or the match's end, came first
};
TESSERA_ENUM(Recovery, {Recovery::recovered, "recovered"}, {Recovery::notRecovered, "not recovered"},
             {Recovery::interrupted, "interrupted"})

struct RecoveryOutcome
{
  DisturbanceType type = DisturbanceType::fall;
  double start = 0.0;
  double end = 0.0;           // when the disturbance was over
  bool flippedBefore = false; // the last frame before it was flipped
  Recovery outcome = Recovery::interrupted;
  double recoveryTime = -1.0; // s, if recovered
  bool flippedAtEnd = false;  // interrupted while flipped (or unknown)
};
TESSERA_SERIALIZE(RecoveryOutcome, type, start, end, flippedBefore, outcome, recoveryTime, flippedAtEnd)

struct DirectionStatistics
{
  double playingTime = 0.0; // s
  double correctShare = std::numeric_limits<double>::quiet_NaN();
  double flippedShare = std::numeric_limits<double>::quiet_NaN();
  double unknownShare = std::numeric_limits<double>::quiet_NaN();
  Quantiles positionError;                                                // m
  Quantiles orientationError;                                             // rad
  Quantiles sideConfidence;                                               // over playing frames
  int compassFrames = 0;                                                  // playing frames the compass is judged on
  double compassFrameShare = std::numeric_limits<double>::quiet_NaN();    // of all playing frames
  Quantiles compassPeakError;                                             // rad
  double compassRejectsMirror = std::numeric_limits<double>::quiet_NaN(); // share of compassFrames
  int falls = 0, penalties = 0, placements = 0;                           // falls: turned get-ups' too
  int recovered = 0, notRecovered = 0, interrupted = 0;
  double recoveryRate = std::numeric_limits<double>::quiet_NaN(); // recovered / (recovered + notRecovered)
  Quantiles recoveryTime;                                         // s
  std::vector<RecoveryOutcome> recoveries;
};
TESSERA_SERIALIZE(DirectionStatistics, playingTime, correctShare, flippedShare, unknownShare, positionError,
                  orientationError, sideConfidence, compassFrames, compassFrameShare, compassPeakError,
                  compassRejectsMirror, falls, penalties, placements, recovered, notRecovered, interrupted,
                  recoveryRate, recoveryTime, recoveries)

/** Whether a frame is in READY, SET or PLAYING while the robot is not penalized. */
bool inGame(const RobotFrame& frame);

/** d(e, t) of the definition. */
float poseDistance(const Pose2f& a, const Pose2f& b, float metresPerRadian);
/** Whether `estimate` is closer to the mirror image of `truth` than to `truth`. */
bool isFlipped(const Pose2f& estimate, const Pose2f& truth, float metresPerRadian);
/**
 * Whether the robot's last frame at or before `time` had a valid estimate that was flipped
 * (false before its first frame): did it believe in the wrong playing direction then?
 */
bool flippedAt(const RobotTrack& track, double time, float metresPerRadian);
/** Mass of `density` (bins of 1 degree, bin k centred on k degrees) within 90 degrees of `orientation`. */
float massNear(std::span<const float> density, float orientation);

/** The statistics of one robot, or of several pooled (a team): frames and events of all of them together. */
DirectionStatistics computeStatistics(std::span<const RobotTrack> tracks, const StatisticsParameters& parameters);

/** The definitions above as text, keyed by statistic, for the reports. */
std::map<std::string, std::string> statisticsDefinitions(const StatisticsParameters& parameters);
} // namespace tessera
