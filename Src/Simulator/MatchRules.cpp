#include "Simulator/MatchRules.h"

#include "Framework/ConfigError.h"

#include <cmath>

namespace tessera
{
void MatchRules::validate(const std::string& origin) const
{
  auto fail = [&](const std::string& key, const std::string& message)
  { throw ConfigError(origin + ": key 'match." + key + "': " + message); };
  auto nonNegative = [&](const std::string& key, float value)
  {
    if(!(value >= 0.f) || !std::isfinite(value))
      fail(key, "must be a finite number >= 0, got " + std::to_string(value));
  };
  if(!(duration > 0.f) || !std::isfinite(duration))
    fail("duration", "must be a positive number of seconds");
  nonNegative("initialTime", initialTime);
  nonNegative("readyTime", readyTime);
  nonNegative("settledTime", settledTime);
  nonNegative("setTime", setTime);
  nonNegative("ballOutBack", ballOutBack);
  nonNegative("ballOutInset", ballOutInset);
  nonNegative("randomFallRate", randomFallRate);
  nonNegative("penalties.removalTime", penalties.removalTime);
  nonNegative("penalties.leavingMargin", penalties.leavingMargin);
  nonNegative("penalties.illegalRate", penalties.illegalRate);
  nonNegative("ambiguity.kidnapRate", ambiguity.kidnapRate);
  nonNegative("ambiguity.restartRate", ambiguity.restartRate);
  nonNegative("ambiguity.turnedGetUpRate", ambiguity.turnedGetUpRate);
  nonNegative("ambiguity.minInterval", ambiguity.minInterval);
  nonNegative("ambiguity.minTurn", ambiguity.minTurn);
  if(!(ambiguity.maxTurn >= ambiguity.minTurn && ambiguity.maxTurn <= 3.1415927f))
    fail("ambiguity.maxTurn", "must lie in [minTurn, pi]");
  if(startPositions != "sideLines" && startPositions != "scene")
    fail("startPositions", "expected \"sideLines\" or \"scene\", got \"" + startPositions + "\"");
  if(kickOffTeam != 1 && kickOffTeam != 2)
    fail("kickOffTeam", "expected 1 or 2");
  for(const auto* placement : {&kickOffPlacement, &defendingPlacement})
  {
    const std::string key = placement == &kickOffPlacement ? "kickOffPlacement" : "defendingPlacement";
    if(placement->size() < 6)
      fail(key, "needs a position for each player number 1..6, got " + std::to_string(placement->size()));
    for(std::size_t i = 0; i < placement->size(); ++i)
    {
      const auto& p = (*placement)[i];
      // Manual placement must itself be legal: on the own half, inside the field.
      if(!(p[0] >= -1.f && p[0] < 0.f && std::abs(p[1]) <= 1.f))
        fail(key + "[" + std::to_string(i) + "]",
             "x must lie in [-1, 0) (own half) and y in [-1, 1], as fractions of the half length and width");
    }
  }
}
} // namespace tessera
