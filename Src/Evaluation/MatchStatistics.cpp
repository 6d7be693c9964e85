#include "Evaluation/MatchStatistics.h"

#include "Framework/Validation.h"
#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace tessera
{
void StatisticsParameters::validate() const
{
  checkPositive("metresPerRadian", metresPerRadian);
  checkAtLeast("minCompassTiles", minCompassTiles, 1);
  checkPositive("recoveryHold", recoveryHold);
  checkPositive("maxRecoveryTime", maxRecoveryTime);
}

double quantile(std::vector<double> values, double q)
{
  if(values.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

Quantiles quantiles(const std::vector<double>& values)
{
  Quantiles q;
  q.count = static_cast<int>(values.size());
  if(values.empty())
    return q;
  q.median = quantile(values, 0.5);
  q.p95 = quantile(values, 0.95);
  q.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  return q;
}

float poseDistance(const Pose2f& a, const Pose2f& b, float metresPerRadian)
{
  const float angle = metresPerRadian * angleDistance(a.rotation, b.rotation);
  return std::sqrt((a.translation - b.translation).squaredNorm() + angle * angle);
}

bool isFlipped(const Pose2f& estimate, const Pose2f& truth, float metresPerRadian)
{
  return poseDistance(estimate, truth.mirrored(), metresPerRadian) < poseDistance(estimate, truth, metresPerRadian);
}

bool flippedAt(const RobotTrack& track, double time, float metresPerRadian)
{
  const auto after = std::upper_bound(track.frames.begin(), track.frames.end(), time,
                                      [](double t, const RobotFrame& f) { return t < f.time; });
  if(after == track.frames.begin())
    return false;
  const RobotFrame& f = *std::prev(after);
  return f.estimateValid && isFlipped(f.estimate, f.truth, metresPerRadian);
}

float massNear(std::span<const float> density, float orientation)
{
  const float bins = static_cast<float>(density.size());
  float mass = 0.f;
  for(std::size_t k = 0; k < density.size(); ++k)
  {
    const float centre = 2.f * pi * static_cast<float>(k) / bins;
    const float distance = angleDistance(centre, orientation);
    const float halfBin = pi / bins;
    // The part of the bin [centre - halfBin, centre + halfBin] within 90 degrees.
    const float inside = std::clamp((0.5f * pi - (distance - halfBin)) / (2.f * halfBin), 0.f, 1.f);
    mass += inside * density[k];
  }
  return mass;
}

bool inGame(const RobotFrame& f)
{
  return !f.penalized && (f.phase == GamePhase::ready || f.phase == GamePhase::set || f.phase == GamePhase::playing);
}

namespace
{
/** Each frame's weight: the time to the next one (the last frame: the time since the one before). */
std::vector<double> frameDurations(const std::vector<RobotFrame>& frames)
{
  std::vector<double> d(frames.size(), 0.0);
  for(std::size_t i = 0; i + 1 < frames.size(); ++i)
    d[i] = frames[i + 1].time - frames[i].time;
  if(frames.size() >= 2)
    d.back() = d[d.size() - 2];
  return d;
}

bool isPlaying(const RobotFrame& f)
{
  return f.phase == GamePhase::playing && !f.penalized;
}

RecoveryOutcome recovery(const RobotTrack& track, const std::vector<double>& durations, std::size_t index,
                         const StatisticsParameters& p)
{
  const Disturbance& d = track.disturbances[index];
  RecoveryOutcome r;
  r.type = d.type;
  r.start = d.start;
  r.end = d.end;
  const std::vector<RobotFrame>& frames = track.frames;
  auto correct = [&](const RobotFrame& f)
  { return inGame(f) && f.estimateValid && !isFlipped(f.estimate, f.truth, p.metresPerRadian); };
  for(const RobotFrame& f : frames)
    if(f.time < d.start)
      r.flippedBefore = !correct(f);
    else
      break;
  const double lastTime = frames.empty() ? 0.0 : frames.back().time + durations.back();
  if(d.end < 0.0)
  {
    r.outcome = Recovery::interrupted;
    r.flippedAtEnd = true;
    return r;
  }
  double windowEnd = lastTime;
  for(const Disturbance& other : track.disturbances)
    if(other.start > d.end)
      windowEnd = std::min(windowEnd, other.start);

  double runStart = -1.0;
  bool lastCorrect = false;
  for(std::size_t i = 0; i < frames.size(); ++i)
  {
    const RobotFrame& f = frames[i];
    if(f.time < d.end - 1e-9)
      continue;
    if(f.time >= windowEnd - 1e-9)
      break;
    if(runStart < 0.0 && f.time > d.end + p.maxRecoveryTime + 1e-9)
      break; // too late to begin the stretch
    lastCorrect = correct(f);
    if(!lastCorrect)
    {
      runStart = -1.0;
      continue;
    }
    if(runStart < 0.0)
      runStart = f.time;
    if(std::min(f.time + durations[i], windowEnd) - runStart >= p.recoveryHold - 1e-9)
    {
      r.outcome = Recovery::recovered;
      r.recoveryTime = runStart - d.end;
      return r;
    }
  }
  const bool cutShort = windowEnd < d.end + p.maxRecoveryTime + p.recoveryHold - 1e-9;
  r.outcome = cutShort ? Recovery::interrupted : Recovery::notRecovered;
  r.flippedAtEnd = !lastCorrect;
  return r;
}
} // namespace

DirectionStatistics computeStatistics(std::span<const RobotTrack> tracks, const StatisticsParameters& p)
{
  DirectionStatistics s;
  double correct = 0.0, flipped = 0.0, unknown = 0.0;
  std::vector<double> position, orientation, side, peak, recoveryTimes;
  int playingFrames = 0, rejects = 0;
  for(const RobotTrack& track : tracks)
  {
    const std::vector<double> durations = frameDurations(track.frames);
    for(std::size_t i = 0; i < track.frames.size(); ++i)
    {
      const RobotFrame& f = track.frames[i];
      if(!isPlaying(f))
        continue;
      ++playingFrames;
      const double dt = durations[i];
      side.push_back(f.sideConfidence);
      if(!f.estimateValid)
        unknown += dt;
      else if(isFlipped(f.estimate, f.truth, p.metresPerRadian))
        flipped += dt;
      else
      {
        correct += dt;
        position.push_back((f.estimate.translation - f.truth.translation).norm());
        orientation.push_back(angleDistance(f.estimate.rotation, f.truth.rotation));
      }
      if(f.compassValid && f.compassTiles >= p.minCompassTiles)
      {
        ++s.compassFrames;
        peak.push_back(angleDistance(f.compassPeak, f.truth.rotation));
        rejects += f.compassTrueMass > 0.5f ? 1 : 0;
      }
    }
    for(std::size_t k = 0; k < track.disturbances.size(); ++k)
    {
      const Disturbance& d = track.disturbances[k];
      s.falls += d.type == DisturbanceType::fall || d.type == DisturbanceType::turnedGetUp ? 1 : 0;
      s.penalties += d.type == DisturbanceType::penalty ? 1 : 0;
      s.placements += d.type == DisturbanceType::placement ? 1 : 0;
      RecoveryOutcome r = recovery(track, durations, k, p);
      if(r.outcome == Recovery::recovered)
      {
        ++s.recovered;
        recoveryTimes.push_back(r.recoveryTime);
      }
      else if(r.outcome == Recovery::notRecovered)
        ++s.notRecovered;
      else
        ++s.interrupted;
      s.recoveries.push_back(std::move(r));
    }
  }
  s.playingTime = correct + flipped + unknown;
  if(s.playingTime > 0.0)
  {
    s.correctShare = correct / s.playingTime;
    s.flippedShare = flipped / s.playingTime;
    s.unknownShare = unknown / s.playingTime;
  }
  s.positionError = quantiles(position);
  s.orientationError = quantiles(orientation);
  s.sideConfidence = quantiles(side);
  if(playingFrames > 0)
    s.compassFrameShare = static_cast<double>(s.compassFrames) / playingFrames;
  s.compassPeakError = quantiles(peak);
  if(s.compassFrames > 0)
    s.compassRejectsMirror = static_cast<double>(rejects) / s.compassFrames;
  if(s.recovered + s.notRecovered > 0)
    s.recoveryRate = static_cast<double>(s.recovered) / (s.recovered + s.notRecovered);
  s.recoveryTime = quantiles(recoveryTimes);
  return s;
}

namespace
{
std::string text(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}
} // namespace

std::map<std::string, std::string> statisticsDefinitions(const StatisticsParameters& p)
{
  const std::string l = text(p.metresPerRadian);
  return {
      {"flipped", "the pose estimate e is closer to the mirror image m of the true pose t (through the field centre) "
                  "than to t, with d(a, b)^2 = |a.xy - b.xy|^2 + (" +
                      l + " m/rad * angle(a - b))^2"},
      {"playingTime", "s of camera frames in PLAYING while the robot is not penalized; each frame counts for the time "
                      "to the next one"},
      {"correctShare",
       "share of playing time with a valid estimate that is not flipped (the correct playing direction)"},
      {"flippedShare", "share of playing time with a valid estimate that is flipped"},
      {"unknownShare", "share of playing time without a valid estimate"},
      {"positionError", "m, |e.xy - t.xy| over playing frames with a valid, not flipped estimate; median and 95th "
                        "percentile by linear interpolation between order statistics"},
      {"orientationError", "rad, |angle(e - t)| over the same frames"},
      {"compassPeakError", "rad, |peak of the OrientationPDF - true orientation| over playing frames whose density is "
                           "valid and used at least " +
                               std::to_string(p.minCompassTiles) + " tiles"},
      {"compassRejectsMirror", "share of those frames in which the density puts more than half its mass within 90 "
                               "degrees of the true orientation (it rejects the mirrored direction)"},
      {"recovery", "after a fall (from when the robot is upright again), a penalty (from its return to the field) or a "
                   "placement: recovered once the estimate is valid and not flipped for " +
                       text(p.recoveryHold) +
                       " s without a break (READY, SET or PLAYING, not penalized), "
                       "starting within " +
                       text(p.maxRecoveryTime) +
                       " s; recovery time = start of that "
                       "stretch - end of the disturbance. Interrupted (the next disturbance or the end of the match "
                       "came first) events are left out of recoveryRate = recovered / (recovered + not recovered)"},
      {"goal", "the ball wholly behind a goal line, between the posts and below the crossbar, while PLAYING; it counts "
               "for the team attacking that goal"},
      {"ownGoal", "a goal whose last toucher (the last robot whose body was in contact with the ball in the "
                  "physics or whose kick hit it) plays for the team defending that goal, unless that touch was a "
                  "contact with a ball already on its way in (rolling on, it would have crossed the goal line "
                  "between the posts): that is the attackers' goal, deflected; counted against that team"},
      {"ownGoalWhileFlipped", "an own goal whose last toucher's estimate was flipped when the ball crossed the line: "
                              "the own goal the compass is there to prevent (the others are deflections)"},
      {"realTimeFactor",
       "simulated seconds per wall-clock second of one match process (rendering, physics, all robots' "
       "cycles)"}};
}
} // namespace tessera
