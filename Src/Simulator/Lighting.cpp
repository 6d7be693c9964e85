#include "Simulator/Lighting.h"

#include "Framework/ConfigError.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
namespace
{
constexpr float minKelvin = 2000.f,
                maxKelvin = 25000.f; // the approximation holds from 1667 K; below 2000 K sRGB blue turns negative

void fail(const std::string& origin, const std::string& key, const std::string& message)
{
  throw ConfigError(origin + ": key '" + key + "': " + message);
}
} // namespace

void LightSchedule::validate(const std::string& origin) const
{
  if(!(kelvin >= minKelvin && kelvin <= maxKelvin))
    fail(origin, "light.kelvin", "expected 2000..25000 K, got " + std::to_string(kelvin));
  float previousEnd = 0.f;
  for(std::size_t i = 0; i < changes.size(); ++i)
  {
    const LightChange& c = changes[i];
    const std::string key = "light.changes[" + std::to_string(i) + "]";
    if(!(c.from >= previousEnd))
      fail(origin, key + ".from",
           "changes must be in time order and must not overlap (starts at " + std::to_string(c.from) +
               " s, the one before ends at " + std::to_string(previousEnd) + " s)");
    if(!(c.to >= c.from))
      fail(origin, key + ".to", "must not be earlier than 'from'");
    if(c.brightness < 0.f && c.kelvin < 0.f)
      fail(origin, key, "changes nothing: give 'brightness' and/or 'kelvin'");
    if(c.brightness >= 0.f && !(c.brightness > 0.f && c.brightness <= 10.f))
      fail(origin, key + ".brightness",
           "expected (0, 10] times the nominal light, got " + std::to_string(c.brightness));
    if(c.kelvin >= 0.f && !(c.kelvin >= minKelvin && c.kelvin <= maxKelvin))
      fail(origin, key + ".kelvin", "expected 2000..25000 K, got " + std::to_string(c.kelvin));
    previousEnd = c.to;
  }
}

LightLevel lightAt(const LightSchedule& schedule, double time)
{
  float brightness = 1.f, mired = 1e6f / schedule.kelvin;
  for(const LightChange& c : schedule.changes)
  {
    if(time < c.from)
      break;
    // Fraction of the way: 1 once the change is over (and for a step from its moment on).
    const float done = time >= c.to ? 1.f : static_cast<float>((time - c.from) / (c.to - c.from));
    if(c.brightness >= 0.f)
      brightness += done * (c.brightness - brightness);
    if(c.kelvin >= 0.f)
      mired += done * (1e6f / c.kelvin - mired);
  }
  return {brightness, 1e6f / mired};
}

Eigen::Vector2f planckianChromaticity(float kelvin)
{
  const double t = std::clamp(kelvin, minKelvin, maxKelvin);
  const double a = 1e3 / t, b = a * a, c = b * a; // 10^3/T, its square and cube
  const double x = t <= 4000.0 ? -0.2661239 * c - 0.2343589 * b + 0.8776956 * a + 0.179910
                               : -3.0258469 * c + 2.1070379 * b + 0.2226347 * a + 0.240390;
  const double xx = x * x, xxx = xx * x;
  const double y = t <= 2222.0   ? -1.1063814 * xxx - 1.34811020 * xx + 2.18555832 * x - 0.20219683
                   : t <= 4000.0 ? -0.9549476 * xxx - 1.37418593 * xx + 2.09137015 * x - 0.16748867
                                 : 3.0817580 * xxx - 5.87338670 * xx + 3.75112997 * x - 0.37001483;
  return {static_cast<float>(x), static_cast<float>(y)};
}

Eigen::Vector3f planckianRgb(float kelvin)
{
  const Eigen::Vector2f xy = planckianChromaticity(kelvin);
  const Eigen::Vector3f xyz(xy.x() / xy.y(), 1.f, (1.f - xy.x() - xy.y()) / xy.y());
  // XYZ -> linear sRGB (IEC 61966-2-1).
  Eigen::Matrix3f toRgb;
  toRgb << 3.2406f, -1.5372f, -0.4986f, -0.9689f, 1.8758f, 0.0415f, 0.0557f, -0.2040f, 1.0570f;
  return toRgb * xyz;
}

Eigen::Vector3f lightGain(const LightSchedule& schedule, double time)
{
  const LightLevel level = lightAt(schedule, time);
  if(level.kelvin == schedule.kelvin)
    return Eigen::Vector3f::Constant(level.brightness);
  return level.brightness * planckianRgb(level.kelvin).cwiseQuotient(planckianRgb(schedule.kelvin));
}
} // namespace tessera
