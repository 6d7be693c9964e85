#include "Simulator/YuvConversion.h"

#include "Representations/Infrastructure/Image.h"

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
} // namespace

void rgbaToYuyv(const std::uint8_t* rgba, int width, int height, int stride, bool bottomUp, Image& image)
{
  if(image.width != width || image.height != height ||
     image.yuyv.size() != static_cast<std::size_t>(width) * height * 2)
    image.resize(width, height);
  for(int row = 0; row < height; ++row)
  {
    const std::uint8_t* in = rgba + static_cast<std::size_t>(bottomUp ? height - 1 - row : row) * stride * 4;
    std::uint8_t* out = image.yuyv.data() + static_cast<std::size_t>(row) * width * 2;
    for(int x = 0; x < width; x += 2, in += 8, out += 4)
    {
      const int r0 = in[0], g0 = in[1], b0 = in[2], r1 = in[4], g1 = in[5], b1 = in[6];
      out[0] = clampByte((yr * r0 + yg * g0 + yb * b0 + 32768) >> 16);
      out[2] = clampByte((yr * r1 + yg * g1 + yb * b1 + 32768) >> 16);
      // Chroma of the pair's mean: the sums carry one extra bit, hence >> 17.
      const int r = r0 + r1, g = g0 + g1, b = b0 + b1;
      out[1] = clampByte(((ur * r + ug * g + ub * b + 65536) >> 17) + 128);
      out[3] = clampByte(((vr * r + vg * g + vb * b + 65536) >> 17) + 128);
    }
  }
}
} // namespace tessera
