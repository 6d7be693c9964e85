// The colour histogram of the pixels inside a quad (or any small polygon) of a YUV422
// image, computed directly on the YUYV bytes: the polygon is scan-converted into row
// spans (Libs/Geometry/PolygonScan.h) and each pixel is classified by table look-up.
#pragma once

#include "Libs/Colour/ColourClassifier.h"
#include "Libs/Colour/ColourHistogram.h"
#include "Representations/Infrastructure/Image.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>

namespace tessera
{
using BinCounts = std::array<std::uint32_t, ColourHistogram::numberOfBins>;

/**
 * Adds to `counts` the bins of the pixels of `image` inside `polygon`. With pixelStep > 1
 * only the pixels whose column and row are both multiples of pixelStep are counted.
 */
void countPolygon(const Image& image, std::span<const Eigen::Vector2f> polygon, const ColourClassifier& classifier,
                  int pixelStep, BinCounts& counts);

/** The histogram of counts: normalized bins, and the total as pixelCount. */
ColourHistogram toHistogram(const BinCounts& counts);

/** countPolygon then toHistogram. */
ColourHistogram polygonHistogram(const Image& image, std::span<const Eigen::Vector2f> polygon,
                                 const ColourClassifier& classifier, int pixelStep = 1);
} // namespace tessera
