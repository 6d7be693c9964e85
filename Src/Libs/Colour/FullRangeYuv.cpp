#include "Libs/Colour/FullRangeYuv.h"

#include <algorithm>

namespace tessera
{
using namespace fullRangeYuv;

namespace
{
inline std::uint8_t clampByte(int value)
{
  return static_cast<std::uint8_t>(std::clamp(value, 0, 255));
}

/** (value + 1/2) / 2^16 rounded down: the nearest whole number of a scaled sum. */
inline int unscale(int value)
{
  return (value + 32768) >> 16;
}
} // namespace

Yuv rgbToYuv(std::uint8_t r, std::uint8_t g, std::uint8_t b)
{
  return {clampByte(unscale(yr * r + yg * g + yb * b)), clampByte(unscale(ur * r + ug * g + ub * b) + 128),
          clampByte(unscale(vr * r + vg * g + vb * b) + 128)};
}

Rgb yuvToRgb(std::uint8_t y, std::uint8_t u, std::uint8_t v)
{
  const int cb = u - 128, cr = v - 128;
  return {clampByte(y + unscale(rv * cr)), clampByte(y + unscale(gu * cb + gv * cr)), clampByte(y + unscale(bu * cb))};
}

void yuyvToBgr(const std::uint8_t* yuyv, int width, int height, std::uint8_t* bgr)
{
  const std::size_t pairs = static_cast<std::size_t>(width / 2) * static_cast<std::size_t>(height);
  for(std::size_t i = 0; i < pairs; ++i, yuyv += 4, bgr += 6)
    for(int k = 0; k < 2; ++k)
    {
      const Rgb c = yuvToRgb(yuyv[2 * k], yuyv[1], yuyv[3]);
      bgr[3 * k] = c.b;
      bgr[3 * k + 1] = c.g;
      bgr[3 * k + 2] = c.r;
    }
}
} // namespace tessera
