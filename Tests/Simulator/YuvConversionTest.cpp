// RGB -> YUV422 (YUYV, BT.601 full range) against values worked out by hand from
// Y = 0.299 R + 0.587 G + 0.114 B, U = 128 - 0.168736 R - 0.331264 G + 0.5 B,
// V = 128 + 0.5 R - 0.418688 G - 0.081312 B, rounded and clamped to [0, 255].
#include "Representations/Infrastructure/Image.h"
#include "Simulator/YuvConversion.h"

#include <gtest/gtest.h>

namespace tessera
{
namespace
{
struct Known
{
  std::uint8_t r, g, b, y, u, v;
};

// e.g. red: Y = 0.299 * 255 = 76.2 -> 76, U = 128 - 43.03 = 84.97 -> 85, V = 128 + 127.5 = 255.5 -> 255.
constexpr Known known[] = {
    {0, 0, 0, 0, 128, 128},         {255, 255, 255, 255, 128, 128}, {128, 128, 128, 128, 128, 128},
    {255, 0, 0, 76, 85, 255},       {0, 255, 0, 150, 44, 21},       {0, 0, 255, 29, 255, 107},
    {255, 128, 0, 151, 43, 202},    {40, 128, 46, 92, 102, 91},
};
} // namespace

TEST(YuvConversion, KnownColoursGiveBt601Values)
{
  for(const Known& k : known)
  {
    const Yuv yuv = rgbToYuv(k.r, k.g, k.b);
    EXPECT_EQ(yuv.y, k.y) << int(k.r) << "," << int(k.g) << "," << int(k.b);
    EXPECT_EQ(yuv.u, k.u) << int(k.r) << "," << int(k.g) << "," << int(k.b);
    EXPECT_EQ(yuv.v, k.v) << int(k.r) << "," << int(k.g) << "," << int(k.b);
  }
}

TEST(YuvConversion, PacksYuyvWithSharedChromaAndFlipsBottomUpRows)
{
  // 2 x 2 RGBA, bottom row first: bottom = red, green; top = white, white.
  const std::uint8_t rgba[] = {255, 0, 0, 255, 0, 255, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255};
  Image image;
  rgbaToYuyv(rgba, 2, 2, 2, true, image);
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 2);
  // Top row of the image: white.
  EXPECT_EQ(image.y(0, 0), 255);
  EXPECT_EQ(image.y(1, 0), 255);
  EXPECT_EQ(image.u(0, 0), 128);
  EXPECT_EQ(image.v(1, 0), 128);
  // Bottom row: red (Y 76) and green (Y 150) share the chroma of their mean (127.5, 127.5, 0):
  // U = 128 - 0.168736 * 127.5 - 0.331264 * 127.5 = 64.25 -> 64, V = 128 + 63.75 - 53.38 = 138.37 -> 138.
  EXPECT_EQ(image.y(0, 1), 76);
  EXPECT_EQ(image.y(1, 1), 150);
  EXPECT_EQ(image.u(0, 1), 64);
  EXPECT_EQ(image.v(0, 1), 138);
  EXPECT_EQ(image.u(1, 1), 64);
}
} // namespace tessera
