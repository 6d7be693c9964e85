// Small modules with known dependencies, for the scheduler and parameter tests. The
// representations carry a trace of which modules have run, so tests can check order.
#pragma once

#include "Framework/Module.h"

#include <string>
#include <vector>

namespace tessera
{
struct Trace
{
  std::vector<std::string> ran;
};
TESSERA_REPRESENTATION(Trace, ran)

struct SensorData
{
  float reading = 0.f;
};
TESSERA_REPRESENTATION(SensorData, reading)

struct Estimate
{
  float value = 0.f;
};
TESSERA_REPRESENTATION(Estimate, value)

struct Decision
{
  float value = 0.f;
};
TESSERA_REPRESENTATION(Decision, value)

struct Feedback
{
  float value = 0.f;
};
TESSERA_REPRESENTATION(Feedback, value)

struct EstimatorParameters
{
  float gain = 2.f;
  int window = 3;
  std::string mode = "fast";
  struct Limits
  {
    float low = -1.f;
    float high = 1.f;
  } limits;

  void validate() const
  {
    checkAtLeast("window", window, 1);
    checkNotBelow("limits.high", limits.high, "limits.low", limits.low);
  }
};
TESSERA_SERIALIZE(EstimatorParameters::Limits, low, high)
TESSERA_SERIALIZE(EstimatorParameters, gain, window, mode, limits)
} // namespace tessera
