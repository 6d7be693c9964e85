// RGB images to YUV422 as the NAO camera delivers it: YUYV, BT.601 full range (JPEG's
// YCbCr, Libs/Colour/FullRangeYuv.h), each pixel pair sharing the U and V of their mean colour.
#pragma once

#include "Libs/Colour/FullRangeYuv.h"

#include <cstdint>

namespace tessera
{
struct Image;

/**
 * Converts `width` x `height` RGBA pixels into `image` (resized to fit). `stride` is the
 * distance between rows in pixels; `bottomUp` says that the first row in memory is the
 * image's bottom row (as OpenGL stores it).
 */
void rgbaToYuyv(const std::uint8_t* rgba, int width, int height, int stride, bool bottomUp, Image& image);
} // namespace tessera
