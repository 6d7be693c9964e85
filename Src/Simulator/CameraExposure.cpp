#include "Simulator/CameraExposure.h"

#include "Framework/ConfigError.h"
#include "Representations/Infrastructure/Image.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tessera
{
namespace
{
void fail(const std::string& origin, const std::string& key, const std::string& message)
{
  throw ConfigError(origin + ": key 'camera." + key + "': " + message);
}

/** A channel's level after the gain: the same for every pixel of a frame, so one table a channel. */
std::array<std::uint8_t, 256> gainTable(float gain)
{
  std::array<std::uint8_t, 256> table{};
  for(int level = 0; level < 256; ++level)
    table[static_cast<std::size_t>(level)] =
        static_cast<std::uint8_t>(std::lround(linearToSrgb(gain * srgbToLinear(static_cast<float>(level)))));
  return table;
}
} // namespace

void CameraAutomatics::validate(const std::string& origin) const
{
  if(!(targetLuma >= 16.f && targetLuma <= 240.f))
    fail(origin, "targetLuma", "expected 16..240, got " + std::to_string(targetLuma));
  if(!(reactionTime > 0.f && reactionTime <= 30.f))
    fail(origin, "reactionTime", "expected (0, 30] s, got " + std::to_string(reactionTime));
  if(!(minExposure > 0.f && minExposure <= 1.f))
    fail(origin, "minExposure", "expected (0, 1], got " + std::to_string(minExposure));
  if(!(maxExposure >= 1.f && maxExposure <= 100.f))
    fail(origin, "maxExposure", "expected [1, 100], got " + std::to_string(maxExposure));
  if(!(greyChroma > 0.f && greyChroma <= 255.f))
    fail(origin, "greyChroma", "expected (0, 255], got " + std::to_string(greyChroma));
  if(!(maxColourGain >= 1.f && maxColourGain <= 8.f))
    fail(origin, "maxColourGain", "expected [1, 8], got " + std::to_string(maxColourGain));
}

CameraExposure::CameraExposure(const CameraAutomatics& automatics) : automatics(automatics) {}

void CameraExposure::update(const Image& image, double time)
{
  const double dt = lastTime < 0.0 ? 0.0 : time - lastTime;
  lastTime = time;
  if(!(dt > 0.0) || image.width < 2 || image.height < 1)
    return;
  // 95 % of a step within the reaction time: an exponential approach with a time constant of a third of it.
  const float step = static_cast<float>(1.0 - std::exp(-3.0 * dt / automatics.reactionTime));

  // Statistics on a grid of pixel pairs (every 4th row, every 2nd pair), as the chip's are on a window grid.
  double lumaSum = 0.0, greyY = 0.0, greyU = 0.0, greyV = 0.0;
  int samples = 0, greys = 0;
  for(int row = 0; row < image.height; row += 4)
  {
    const std::uint8_t* p = image.yuyv.data() + static_cast<std::size_t>(row) * image.width * 2;
    for(int x = 0; x + 1 < image.width; x += 4, p += 8)
    {
      const int y = (p[0] + p[2]) / 2, u = p[1] - 128, v = p[3] - 128;
      lumaSum += y;
      ++samples;
      if(y > 30 && y < 230 && std::abs(u) + std::abs(v) < automatics.greyChroma)
        greyY += y, greyU += u, greyV += v, ++greys;
    }
  }
  if(samples == 0)
    return;

  if(automatics.autoExposure)
  {
    const float mean = std::max(1.f, static_cast<float>(lumaSum / samples));
    const float error = std::log(srgbToLinear(automatics.targetLuma) / srgbToLinear(mean));
    exposure = std::clamp(exposure * std::exp(step * error), automatics.minExposure, automatics.maxExposure);
  }
  // Grey-pixel white balance: too few near-grey pixels (a view of the carpet only) say nothing of the lamps.
  if(automatics.autoWhiteBalance && greys * 50 >= samples)
  {
    const float y = static_cast<float>(greyY / greys), u = static_cast<float>(greyU / greys),
                v = static_cast<float>(greyV / greys);
    const float r = srgbToLinear(std::clamp(y + 1.402f * v, 1.f, 255.f));
    const float g = srgbToLinear(std::clamp(y - 0.344136f * u - 0.714136f * v, 1.f, 255.f));
    const float b = srgbToLinear(std::clamp(y + 1.772f * u, 1.f, 255.f));
    const float most = automatics.maxColourGain;
    balance.x() = std::clamp(balance.x() * std::pow(g / r, step), 1.f / most, most);
    balance.z() = std::clamp(balance.z() * std::pow(g / b, step), 1.f / most, most);
  }
}

float srgbToLinear(float level)
{
  const float c = level / 255.f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float linear)
{
  const float c = std::clamp(linear, 0.f, 1.f);
  return 255.f * (c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.f / 2.4f) - 0.055f);
}

void applyLinearGains(std::uint8_t* rgba, int width, int height, int stride, const Eigen::Vector3f& gains)
{
  const std::array<std::uint8_t, 256> tables[3] = {gainTable(gains.x()), gainTable(gains.y()), gainTable(gains.z())};
  for(int row = 0; row < height; ++row)
  {
    std::uint8_t* p = rgba + static_cast<std::size_t>(row) * stride * 4;
    for(int x = 0; x < width; ++x, p += 4)
      p[0] = tables[0][p[0]], p[1] = tables[1][p[1]], p[2] = tables[2][p[2]];
  }
}
} // namespace tessera
