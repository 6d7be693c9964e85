// BT.601 full range both ways, against values worked out by hand from
// Y = 0.299 R + 0.587 G + 0.114 B, U = 128 - 0.168736 R - 0.331264 G + 0.5 B,
// V = 128 + 0.5 R - 0.418688 G - 0.081312 B and back R = Y + 1.402 (V - 128),
// G = Y - 0.344136 (U - 128) - 0.714136 (V - 128), B = Y + 1.772 (U - 128), each rounded and
// clamped to [0, 255].
#include "Libs/Colour/FullRangeYuv.h"

#include <gtest/gtest.h>

#include <cstdlib>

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
    {0, 0, 0, 0, 128, 128},      {255, 255, 255, 255, 128, 128}, {128, 128, 128, 128, 128, 128},
    {255, 0, 0, 76, 85, 255},    {0, 255, 0, 150, 44, 21},       {0, 0, 255, 29, 255, 107},
    {255, 128, 0, 151, 43, 202}, {40, 128, 46, 92, 102, 91},
};
} // namespace

TEST(FullRangeYuv, KnownColoursGiveBt601Values)
{
  for(const Known& k : known)
  {
    const Yuv yuv = rgbToYuv(k.r, k.g, k.b);
    EXPECT_EQ(yuv.y, k.y) << int(k.r) << "," << int(k.g) << "," << int(k.b);
    EXPECT_EQ(yuv.u, k.u) << int(k.r) << "," << int(k.g) << "," << int(k.b);
    EXPECT_EQ(yuv.v, k.v) << int(k.r) << "," << int(k.g) << "," << int(k.b);
  }
}

TEST(FullRangeYuv, KnownYuvGivesItsRgb)
{
  // Red's YUV: R = 76 + 1.402 * 127 = 254.05 -> 254, G = 76 + 0.344136 * 43 - 0.714136 * 127 = 0.10 -> 0,
  // B = 76 - 1.772 * 43 = -0.20 -> 0.
  const Rgb red = yuvToRgb(76, 85, 255);
  EXPECT_EQ(red.r, 254);
  EXPECT_EQ(red.g, 0);
  EXPECT_EQ(red.b, 0);
  // Green's: R = 150 - 1.402 * 107 = -0.01 -> 0, G = 150 + 0.344136 * 84 + 0.714136 * 107 = 255.3 -> 255,
  // B = 150 - 1.772 * 84 = 1.15 -> 1.
  const Rgb green = yuvToRgb(150, 44, 21);
  EXPECT_EQ(green.r, 0);
  EXPECT_EQ(green.g, 255);
  EXPECT_EQ(green.b, 1);
  // Greys stay grey; a Y 16..235 (video range) reading would have made 30 darker and 220 lighter.
  for(const std::uint8_t y : {0, 30, 128, 220, 255})
  {
    const Rgb grey = yuvToRgb(y, 128, 128);
    EXPECT_EQ(grey.r, y);
    EXPECT_EQ(grey.g, y);
    EXPECT_EQ(grey.b, y);
  }
}

TEST(FullRangeYuv, ColoursComeBackWithinTwoLevels)
{
  // Rounding Y, U and V loses up to half a level each, which the inverse scales by up to 1.772.
  int worst = 0;
  for(int r = 0; r < 256; r += 5)
    for(int g = 0; g < 256; g += 5)
      for(int b = 0; b < 256; b += 5)
      {
        const Yuv yuv =
            rgbToYuv(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b));
        const Rgb back = yuvToRgb(yuv.y, yuv.u, yuv.v);
        worst = std::max({worst, std::abs(back.r - r), std::abs(back.g - g), std::abs(back.b - b)});
      }
  EXPECT_LE(worst, 2);
}

TEST(FullRangeYuv, YuyvPairsShareTheirChroma)
{
  // Two pixels: Y 76 and 150 with red's U and V; then black and white with grey chroma.
  const std::uint8_t yuyv[] = {76, 85, 150, 255, 0, 128, 255, 128};
  std::uint8_t bgr[12];
  yuyvToBgr(yuyv, 2, 2, bgr);
  const Rgb first = yuvToRgb(76, 85, 255), second = yuvToRgb(150, 85, 255);
  EXPECT_EQ(bgr[0], first.b);
  EXPECT_EQ(bgr[1], first.g);
  EXPECT_EQ(bgr[2], first.r);
  EXPECT_EQ(bgr[3], second.b);
  EXPECT_EQ(bgr[4], second.g);
  EXPECT_EQ(bgr[5], second.r);
  for(int k = 6; k < 9; ++k)
    EXPECT_EQ(bgr[k], 0);
  for(int k = 9; k < 12; ++k)
    EXPECT_EQ(bgr[k], 255);
}
} // namespace tessera

namespace tessera
{
// The importer's OpenCV rows (BGR) through the row conversion. A pair red, blue: Y 76 and
// 0.114 * 255 = 29.07 -> 29; the pair's mean (127.5, 0, 127.5):
// U = 128 - 0.168736 * 127.5 + 0.5 * 127.5 = 170.24 -> 170, V = 128 + 63.75 - 0.081312 * 127.5 = 181.38 -> 181.
// A pair of one grey 100 twice: Y 100, U = V = 128.
TEST(FullRangeYuv, ABgrRowBecomesYuyvWithEachPairSharingItsMeanChroma)
{
  const std::uint8_t bgr[] = {0, 0, 255, 255, 0, 0, 100, 100, 100, 100, 100, 100};
  std::uint8_t yuyv[8] = {};
  rgbRowToYuyv(bgr, 4, bgrLayout, yuyv);
  const std::uint8_t expected[8] = {76, 170, 29, 181, 100, 128, 100, 128};
  for(int i = 0; i < 8; ++i)
    EXPECT_EQ(yuyv[i], expected[i]) << "byte " << i;
}

TEST(FullRangeYuv, ThePixelsLayoutOnlySaysWhereTheChannelsAre)
{
  // The same two colours as RGBA and as BGR give the same bytes.
  const std::uint8_t rgba[] = {40, 128, 46, 255, 200, 180, 20, 255};
  const std::uint8_t bgr[] = {46, 128, 40, 20, 180, 200};
  std::uint8_t fromRgba[4] = {}, fromBgr[4] = {};
  rgbRowToYuyv(rgba, 2, rgbaLayout, fromRgba);
  rgbRowToYuyv(bgr, 2, bgrLayout, fromBgr);
  for(int i = 0; i < 4; ++i)
    EXPECT_EQ(fromRgba[i], fromBgr[i]) << "byte " << i;
  // (40, 128, 46): Y = 11.96 + 75.14 + 5.24 = 92.34 -> 92, as the single colour's table says.
  EXPECT_EQ(fromBgr[0], 92);
}
} // namespace tessera
