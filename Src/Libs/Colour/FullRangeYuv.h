// The NAO camera's colour space, BT.601 full range (JPEG's YCbCr, as JFIF defines it), both
// ways: the simulator encodes what it renders with it, the image importer encodes photos with
// it, the tools decode images with it to show them. (OpenCV's YUV conversions are BT.601
// video range, Y 16..235: they would stretch the contrast.)
#pragma once

#include <cstdint>

namespace tessera
{
struct Yuv
{
  std::uint8_t y, u, v;
};

struct Rgb
{
  std::uint8_t r, g, b;
};

namespace fullRangeYuv
{
// RGB -> YUV, scaled by 2^16; each row of the chroma ones sums to 0 and the luma ones to
// 2^16, so greys map to U = V = 128 and white to Y = 255 exactly.
constexpr int yr = 19595, yg = 38470, yb = 7471;
constexpr int ur = -11059, ug = -21709, ub = 32768;
constexpr int vr = 32768, vg = -27439, vb = -5329;
// YUV -> RGB, the inverse, scaled by 2^16: R = Y + 1.402 V', G = Y - 0.344136 U' - 0.714136 V',
// B = Y + 1.772 U' with U' = U - 128, V' = V - 128.
constexpr int rv = 91881, gu = -22554, gv = -46802, bu = 116130;
} // namespace fullRangeYuv

/** One colour to YUV, rounded (integer arithmetic, exact to the rounding). */
Yuv rgbToYuv(std::uint8_t r, std::uint8_t g, std::uint8_t b);
/** One colour back to RGB, rounded and clamped: within a level or two of the colour rgbToYuv had. */
Rgb yuvToRgb(std::uint8_t y, std::uint8_t u, std::uint8_t v);
/** Where a row of RGB pixels keeps its channels: bytes a pixel and each channel's offset in it. */
struct PixelLayout
{
  int bytesPerPixel = 3;
  int red = 0, green = 1, blue = 2;
};
constexpr PixelLayout rgbaLayout{4, 0, 1, 2};
constexpr PixelLayout bgrLayout{3, 2, 1, 0}; // OpenCV's order

/**
 * One row of `width` (even) pixels to YUYV, `width * 2` bytes: each pixel its own Y, each pair
 * the U and V of the pair's mean colour (the simulator's camera and the importer share it, so
 * a photo of a rendered frame imports to the very bytes the simulator delivered).
 */
void rgbRowToYuyv(const std::uint8_t* pixels, int width, PixelLayout layout, std::uint8_t* yuyv);
/** `width` x `height` YUYV pixels (each pair sharing one U and V) to packed BGR, OpenCV's order. */
void yuyvToBgr(const std::uint8_t* yuyv, int width, int height, std::uint8_t* bgr);
} // namespace tessera
