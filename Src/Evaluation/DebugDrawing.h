// Pictures of the compass for people, drawn with OpenCV (BGR): the YUV422 camera image in
// colour, the projected background tiles on it, and 14-bin histograms as bar charts in
// the colours their bins stand for. Shared by simmatch's camera figure and tiledebug.
#pragma once

#include "Libs/Colour/ColourHistogram.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Perception/BackgroundTiles.h"

#include <opencv2/core.hpp>

namespace tessera
{
/** A YUV colour (BT.601 full range, as the camera delivers it) for drawing. */
cv::Scalar yuvToBgr(std::uint8_t y, std::uint8_t u, std::uint8_t v);
/** A colour standing for each of the 14 bins: the middle of its part of YCbCr. */
cv::Scalar histogramBinColour(std::size_t bin);
/** A distinct colour per wall tile index. */
cv::Scalar tileColour(int index);
/** The YUV422 image as 8-bit BGR, full range. */
cv::Mat imageToBgr(const Image& image);
/** Outlines and indices of the visible tiles on `bgr`, whose pixels are `scale` image pixels wide. */
void drawTiles(cv::Mat& bgr, const BackgroundTiles& tiles, int scale = 1);
/**
 * `histogram` as bars inside `area` of `canvas`, bar k in bin k's colour, the tallest
 * possible bar for a share of `fullScale`. Nothing is drawn for an empty histogram.
 */
void drawHistogram(cv::Mat& canvas, const cv::Rect& area, const ColourHistogram& histogram, float fullScale = 1.f);
} // namespace tessera
