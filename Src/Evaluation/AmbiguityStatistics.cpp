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

KindRecovery kindRecovery(std::span<const RecoveryOutcome> recoveries, DisturbanceType kind)
{
  KindRecovery k;
  k.kind = kind;
  std::vector<double> times;
  for(const RecoveryOutcome& r : recoveries)
  {
    if(r.type != kind)
      continue;
    ++k.events;
    if(r.outcome == "recovered")
      times.push_back(r.recoveryTime);
    if(r.outcome == "recovered" || r.outcome == "not recovered")
      ++k.judged;
  }
  if(k.judged > 0)
  {
    double* shares[] = {&k.within5, &k.within10, &k.within30};
    for(std::size_t t = 0; t < recoveryLimits.size(); ++t)
    {
      const auto within =
          std::count_if(times.begin(), times.end(), [&](double time) { return time <= recoveryLimits[t] + 1e-9; });
      *shares[t] = static_cast<double>(within) / k.judged;
    }
  }
  k.timeMedian = quantile(times, 0.5);
  k.timeP90 = quantile(times, 0.9);
  return k;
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

AmbiguityStatistics ambiguityStatistics(std::span<const RobotTrack> tracks, const DirectionStatistics& statistics,
                                        const StatisticsParameters& parameters)
{
  AmbiguityStatistics a;
  for(DisturbanceType kind : disturbanceTypes())
    a.kinds.push_back(kindRecovery(statistics.recoveries, kind));
  for(const RobotTrack& track : tracks)
    a.wrongFlips += wrongFlips(track, parameters);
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
      {"recoveredWithin", "per kind of disturbance: of its events that were judged (recovered or not recovered, see "
                          "recovery; interrupted ones left out), the share recovered with a recovery time <= 5, 10 "
                          "and 30 s"},
      {"recoveryTimeByKind", "s, median and 90th percentile (linear interpolation between order statistics) of the "
                             "recovery times of a kind's recovered events"},
      {"wrongFlips", "times a robot whose estimate had been correct (valid, not flipped, READY/SET/PLAYING, not "
                     "penalized) for at least " +
                         hold.str() +
                         " s without a break turned to a flipped estimate while no disturbance of any kind began or "
                         "ran since the start of that stretch: a flip nothing but its own estimation explains"}};
}
} // namespace tessera
