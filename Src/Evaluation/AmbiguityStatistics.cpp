#include "Evaluation/AmbiguityStatistics.h"

#include <algorithm>
#include <sstream>

namespace tessera
{
const std::vector<DisturbanceType>& disturbanceTypes()
{
  static const std::vector<DisturbanceType> types = {DisturbanceType::fall,      DisturbanceType::penalty,
                                                     DisturbanceType::placement, DisturbanceType::mirrorKidnap,
                                                     DisturbanceType::restart,   DisturbanceType::turnedGetUp};
  return types;
}

namespace
{
/** The shares and times of `k` from its counts and the recovery times of its recovered events. */
void complete(KindRecovery& k, const std::vector<double>& times)
{
  double* shares[] = {&k.within5, &k.within10, &k.within30};
  for(std::size_t t = 0; t < recoveryLimits.size(); ++t)
    if(k.judged[t] > 0)
      *shares[t] = static_cast<double>(k.recovered[t]) / k.judged[t];
  k.timeMedian = quantile(times, 0.5);
  k.timeP90 = quantile(times, 0.9);
}
} // namespace

KindRecovery kindRecovery(std::span<const RecoveryOutcome> recoveries, std::span<const double> watched,
                          DisturbanceType kind, const StatisticsParameters& p)
{
  KindRecovery k;
  k.kind = kind;
  std::vector<double> times;
  for(std::size_t i = 0; i < recoveries.size(); ++i)
  {
    const RecoveryOutcome& r = recoveries[i];
    if(r.type != kind)
      continue;
    ++k.events;
    const bool recovered = r.outcome == Recovery::recovered;
    if(recovered)
      times.push_back(r.recoveryTime);
    for(std::size_t t = 0; t < recoveryLimits.size(); ++t)
    {
      // A later recovery means none began in time; without one, it must have been watched long enough.
      if(recovered || (i < watched.size() && watched[i] >= recoveryLimits[t] + p.recoveryHold - 1e-9))
        ++k.judged[t];
      k.recovered[t] += recovered && r.recoveryTime <= recoveryLimits[t] + 1e-9 ? 1 : 0;
    }
  }
  complete(k, times);
  return k;
}

KindRecovery pooledRecovery(std::span<const KindRecovery> kinds, std::span<const RecoveryOutcome> recoveries)
{
  KindRecovery pooled;
  if(!kinds.empty())
    pooled.kind = kinds.front().kind;
  for(const KindRecovery& k : kinds)
  {
    pooled.events += k.events;
    for(std::size_t t = 0; t < recoveryLimits.size(); ++t)
    {
      pooled.judged[t] += k.judged[t];
      pooled.recovered[t] += k.recovered[t];
    }
  }
  std::vector<double> times;
  for(const RecoveryOutcome& r : recoveries)
    if(r.type == pooled.kind && r.outcome == Recovery::recovered)
      times.push_back(r.recoveryTime);
  complete(pooled, times);
  return pooled;
}

std::vector<double> watchedTimes(std::span<const RobotTrack> tracks)
{
  std::vector<double> watched;
  for(const RobotTrack& track : tracks)
  {
    const std::vector<RobotFrame>& f = track.frames;
    // As MatchStatistics weighs frames: the last one lasts as long as the one before.
    const double end = f.empty() ? 0.0 : f.size() < 2 ? f.back().time : 2.0 * f.back().time - f[f.size() - 2].time;
    for(const Disturbance& d : track.disturbances)
    {
      double until = end;
      for(const Disturbance& other : track.disturbances)
        if(other.start > d.end)
          until = std::min(until, other.start);
      watched.push_back(d.end < 0.0 ? -1.0 : until - d.end);
    }
  }
  return watched;
}

int wrongFlips(const RobotTrack& track, const StatisticsParameters& p)
{
  auto disturbed = [&](double from, double to)
  {
    for(const Disturbance& d : track.disturbances)
      if(d.start <= to + 1e-9 && (d.end < 0.0 || d.end >= from - 1e-9))
        return true;
    return false;
  };
  int flips = 0;
  double correctSince = -1.0; // s, start of the current correct stretch; negative: none
  for(const RobotFrame& f : track.frames)
  {
    if(!inGame(f) || !f.estimateValid)
      correctSince = -1.0;
    else if(!isFlipped(f.estimate, f.truth, p.metresPerRadian))
    {
      if(correctSince < 0.0)
        correctSince = f.time;
    }
    else
    {
      if(correctSince >= 0.0 && f.time - correctSince >= p.recoveryHold - 1e-9 && !disturbed(correctSince, f.time))
        ++flips;
      correctSince = -1.0;
    }
  }
  return flips;
}

double longestFlipped(const RobotTrack& track, const StatisticsParameters& p)
{
  const std::vector<RobotFrame>& f = track.frames;
  double longest = 0.0, current = 0.0;
  for(std::size_t i = 0; i < f.size(); ++i)
  {
    if(!inGame(f[i]) || !f[i].estimateValid || !isFlipped(f[i].estimate, f[i].truth, p.metresPerRadian))
    {
      current = 0.0;
      continue;
    }
    // As MatchStatistics weighs frames: the time to the next one, the last as long as the one before.
    current += i + 1 < f.size() ? f[i + 1].time - f[i].time : i > 0 ? f[i].time - f[i - 1].time : 0.0;
    longest = std::max(longest, current);
  }
  return longest;
}

AmbiguityStatistics ambiguityStatistics(std::span<const RobotTrack> tracks, const DirectionStatistics& statistics,
                                        const StatisticsParameters& parameters)
{
  AmbiguityStatistics a;
  const std::vector<double> watched = watchedTimes(tracks);
  for(DisturbanceType kind : disturbanceTypes())
    a.kinds.push_back(kindRecovery(statistics.recoveries, watched, kind, parameters));
  for(const RobotTrack& track : tracks)
  {
    a.wrongFlips += wrongFlips(track, parameters);
    a.longestFlipped = std::max(a.longestFlipped, longestFlipped(track, parameters));
  }
  a.flippedShare = statistics.flippedShare;
  return a;
}

std::map<std::string, std::string> ambiguityDefinitions(const StatisticsParameters& p)
{
  std::ostringstream hold;
  hold << p.recoveryHold;
  return {
      {"mirrorKidnap", "an ambiguity event: while PLAYING the robot is lifted and set down at the mirror image of its "
                       "pose through the field centre ((x, y, theta) -> (-x, -y, theta + pi)); its software and "
                       "odometry know nothing of it"},
      {"restart", "an ambiguity event: while PLAYING the robot's software restarts as after a crash (a fresh cycle; "
                  "the SelfLocator without a belief, particles uniform on the carpet; the BackgroundMatcher loads the "
                  "ring learned until then, as a robot loads the one it saved) and the robot stands at a pose drawn "
                  "uniformly on the field"},
      {"turnedGetUp", "an ambiguity event: while PLAYING the robot is pushed over, and when it is upright again its "
                      "true pose is turned by a random angle (the scene's turn range, either way); its odometry "
                      "knows nothing of it"},
      {"recoveredWithin", "per kind of disturbance and T = 5, 10, 30 s: of its events judged for T, the share "
                          "recovered (see recovery) with a recovery time <= T; judged for T: recovered, or watched "
                          "for at least T + " +
                              hold.str() + " s after its end before the next disturbance or the end of the match"},
      {"recoveryTimeByKind", "s, median and 90th percentile (linear interpolation between order statistics) of the "
                             "recovery times of a kind's recovered events"},
      {"wrongFlips", "times a robot whose estimate had been correct (valid, not flipped, READY/SET/PLAYING, not "
                     "penalized) for at least " +
                         hold.str() +
                         " s without a break turned to a flipped estimate while no disturbance of any kind began or "
                         "ran since the start of that stretch: a flip nothing but its own estimation explains"},
      {"longestFlipped", "s, the longest run of a robot's frames in READY, SET or PLAYING, not penalized, with a valid "
                         "and flipped estimate (each frame weighted by the time to the next one); a frame out of game, "
                         "without a valid estimate or not flipped ends it; the longest of any robot"}};
}
} // namespace tessera
