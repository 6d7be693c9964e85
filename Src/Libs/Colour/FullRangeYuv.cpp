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

void rgbRowToYuyv(const std::uint8_t* in, int width, PixelLayout layout, std::uint8_t* out)
{
  const int step = layout.bytesPerPixel;
  for(int x = 0; x + 1 < width; x += 2, in += 2 * step, out += 4)
  {
    const int r0 = in[layout.red], g0 = in[layout.green], b0 = in[layout.blue];
    const int r1 = in[step + layout.red], g1 = in[step + layout.green], b1 = in[step + layout.blue];
    out[0] = clampByte(unscale(yr * r0 + yg * g0 + yb * b0));
    out[2] = clampByte(unscale(yr * r1 + yg * g1 + yb * b1));
    // Chroma of the pair's mean: the sums carry one extra bit, hence >> 17.
    const int r = r0 + r1, g = g0 + g1, b = b0 + b1;
    out[1] = clampByte(((ur * r + ug * g + ub * b + 65536) >> 17) + 128);
    out[3] = clampByte(((vr * r + vg * g + vb * b + 65536) >> 17) + 128);
  }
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
