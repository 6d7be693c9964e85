#include "Simulator/MatchRules.h"

#include "Framework/Validation.h"

#include <cmath>

namespace tessera
{
void PenaltyRules::validate() const
{
  checkNonNegative("removalTime", removalTime);
  checkNonNegative("leavingMargin", leavingMargin);
  checkNonNegative("illegalRate", illegalRate);
}

void AmbiguityRules::validate() const
{
  checkNonNegative("kidnapRate", kidnapRate);
  checkNonNegative("restartRate", restartRate);
  checkNonNegative("turnedGetUpRate", turnedGetUpRate);
  checkNonNegative("minInterval", minInterval);
  checkNonNegative("minTurn", minTurn);
  checkNotBelow("maxTurn", maxTurn, "minTurn", minTurn);
  checkRange("maxTurn", maxTurn, 0.0, 3.1415927f);
}

void MatchRules::validate() const
{
  checkPositive("duration", duration);
  checkNonNegative("initialTime", initialTime);
  checkNonNegative("readyTime", readyTime);
  checkNonNegative("settledTime", settledTime);
  checkNonNegative("setTime", setTime);
  checkNonNegative("ballOutBack", ballOutBack);
  checkNonNegative("ballOutInset", ballOutInset);
  checkNonNegative("randomFallRate", randomFallRate);
  checkPart("penalties", penalties);
  checkPart("ambiguity", ambiguity);
  if(kickOffTeam != 1 && kickOffTeam != 2)
    throw ValueError("kickOffTeam", "expected 1 or 2");
  for(const auto* placement : {&kickOffPlacement, &defendingPlacement})
  {
    const std::string key = placement == &kickOffPlacement ? "kickOffPlacement" : "defendingPlacement";
    if(placement->size() < 6)
      throw ValueError(key, "needs a position for each player number 1..6, got " + std::to_string(placement->size()));
    for(std::size_t i = 0; i < placement->size(); ++i)
    {
      const auto& p = (*placement)[i];
      const std::string element = key + "[" + std::to_string(i) + "]";
      // Manual placement must itself be legal: on the own half, inside the field.
      if(!(p[0] >= -1.f && p[0] < 0.f && std::abs(p[1]) <= 1.f))
        throw ValueError(
            element, "x must lie in [-1, 0) (own half) and y in [-1, 1], as fractions of the half length and width");
      checkFinite(element + "[2]", p[2]);
    }
  }
}
} // namespace tessera
