// The venue's lights over time: brightness steps and drifts and the colour temperature of
// the lamps, as the scene's "light" object schedules them. A change of the lights scales the
// light every surface reflects, so it reaches the camera as a gain on linear RGB, the same for
// the field, the robots and the backdrop photo (a von Kries model of the illuminant: each
// channel scaled by the new lamp's white over the nominal lamp's white).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tessera
{
/**
 * From `from` to `to` (s) the lights move linearly to the given brightness and/or colour
 * temperature and stay there; from == to is a step. A value left out (negative) keeps
 * what the lights had.
 */
struct LightChange
{
  float from = 0.f;
  float to = 0.f;
  float brightness = -1.f; // relative to the scene's nominal light (1: as "ambient" and "diffuse" say)
  float kelvin = -1.f;     // colour temperature of the lamps
};

struct LightSchedule
{
  float kelvin = 5000.f;            // the lamps the scene's colours and photos are balanced for
  std::vector<LightChange> changes; // in time order, not overlapping

  /** Throws ConfigError naming `origin` and the key of a value out of range or a change out of order. */
  void validate(const std::string& origin = "light") const;
};

/** What the lights are at one moment. */
struct LightLevel
{
  float brightness = 1.f;
  float kelvin = 5000.f;
};

/** The lights at `time` (s): brightness interpolated linearly, colour temperature in mireds (1e6 / K). */
LightLevel lightAt(const LightSchedule& schedule, double time);

/**
 * CIE 1931 (x, y) of a Planckian radiator at `kelvin` (1667..25000 K, clamped to 2000..25000 K): the cubic
 * approximation of Kim et al. (2002), as tabulated on the CIE's Planckian locus.
 */
Eigen::Vector2f planckianChromaticity(float kelvin);

/** Linear sRGB (D65 primaries) of that radiator at luminance Y = 1. */
Eigen::Vector3f planckianRgb(float kelvin);

/** The gain on linear RGB the lights give at `time`: brightness times new white over nominal white. */
Eigen::Vector3f lightGain(const LightSchedule& schedule, double time);
} // namespace tessera
