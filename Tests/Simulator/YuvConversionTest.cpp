// RGB images -> YUV422 (YUYV, BT.601 full range) against values worked out by hand from
// Y = 0.299 R + 0.587 G + 0.114 B, U = 128 - 0.168736 R - 0.331264 G + 0.5 B,
// V = 128 + 0.5 R - 0.418688 G - 0.081312 B, rounded and clamped to [0, 255]; and back as
// logtool and the debug drawings decode them.
#include "Simulator/YuvConversion.h"
#include "Representations/Infrastructure/Image.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <vector>

namespace tessera
{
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

TEST(YuvConversion, ARenderedColourComesBackThroughTheDecoding)
{
  // Each colour fills a pixel pair, so that the pair's shared chroma is the colour's own.
  const std::vector<std::array<std::uint8_t, 3>> colours = {{255, 0, 0},     {0, 255, 0},    {0, 0, 255},
                                                            {40, 128, 46},   {200, 180, 20}, {10, 10, 10},
                                                            {240, 240, 250}, {90, 60, 160}};
  std::vector<std::uint8_t> rgba;
  for(const auto& c : colours)
    for(int k = 0; k < 2; ++k)
      rgba.insert(rgba.end(), {c[0], c[1], c[2], 255});
  const int width = static_cast<int>(2 * colours.size());
  Image image;
  rgbaToYuyv(rgba.data(), width, 1, width, false, image);
  std::vector<std::uint8_t> bgr(static_cast<std::size_t>(3 * width));
  yuyvToBgr(image.yuyv.data(), image.width, image.height, bgr.data());
  for(std::size_t i = 0; i < colours.size(); ++i)
    for(std::size_t k = 0; k < 2; ++k)
    {
      const std::uint8_t* pixel = &bgr[3 * (2 * i + k)];
      EXPECT_LE(std::abs(pixel[2] - colours[i][0]), 2) << "colour " << i;
      EXPECT_LE(std::abs(pixel[1] - colours[i][1]), 2) << "colour " << i;
      EXPECT_LE(std::abs(pixel[0] - colours[i][2]), 2) << "colour " << i;
    }
}
} // namespace tessera
