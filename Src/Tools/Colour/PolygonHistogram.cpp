#include "Tools/Colour/PolygonHistogram.h"

#include "Tools/Geometry/PolygonScan.h"

#include <stdexcept>
#include <string>

namespace tessera
{
void countPolygon(const Image& image, std::span<const Eigen::Vector2f> polygon, const ColourClassifier& classifier,
                  int pixelStep, BinCounts& counts)
{
  if(pixelStep < 1)
    throw std::invalid_argument("countPolygon: pixelStep must be >= 1, is " + std::to_string(pixelStep));
  if(image.width % 2 != 0 || image.yuyv.size() != static_cast<std::size_t>(image.width) * image.height * 2)
    throw std::invalid_argument("countPolygon: the image is not a YUYV image of even width");
  const std::uint8_t* const chroma = classifier.chromaCodeTable();
  const std::uint8_t* const bins = classifier.binTable();
  const std::uint8_t* const pixels = image.yuyv.data();
  const std::size_t rowBytes = static_cast<std::size_t>(image.width) * 2;

  // Two sets of counters, for the two pixels of a YUYV pair, so that consecutive
  // increments of the same bin do not wait for each other.
  std::array<std::uint32_t, 16> even{}, odd{};
  scanPolygon(polygon, image.width, image.height, [&](int row, int begin, int end) {
    if(row % pixelStep != 0)
      return;
    const std::uint8_t* const line = pixels + static_cast<std::size_t>(row) * rowBytes;
    if(pixelStep == 1)
    {
      int x = begin;
      if(x & 1) // the second pixel of a pair: Y at 2x, Cb at 2x - 1, Cr at 2x + 1
      {
        const std::uint8_t* p = line + 2 * x - 2;
        ++odd[bins[chroma[p[1] << 8 | p[3]] << 8 | p[2]]];
        ++x;
      }
      for(; x + 1 < end; x += 2)
      {
        const std::uint8_t* p = line + 2 * x;
        const unsigned code = chroma[p[1] << 8 | p[3]];
        ++even[bins[code << 8 | p[0]]];
        ++odd[bins[code << 8 | p[2]]];
      }
      if(x < end) // the first pixel of a pair
      {
        const std::uint8_t* p = line + 2 * x;
        ++even[bins[chroma[p[1] << 8 | p[3]] << 8 | p[0]]];
      }
      return;
    }
    for(int x = (begin + pixelStep - 1) / pixelStep * pixelStep; x < end; x += pixelStep)
    {
      const std::uint8_t* pair = line + 2 * (x & ~1);
      ++even[bins[chroma[pair[1] << 8 | pair[3]] << 8 | pair[(x & 1) * 2]]];
    }
  });
  for(std::size_t bin = 0; bin < ColourHistogram::numberOfBins; ++bin)
    counts[bin] += even[bin] + odd[bin];
}

ColourHistogram toHistogram(const BinCounts& counts)
{
  ColourHistogram histogram;
  std::uint64_t total = 0;
  for(std::uint32_t count : counts)
    total += count;
  histogram.pixelCount = static_cast<float>(total);
  if(total > 0)
    for(std::size_t bin = 0; bin < ColourHistogram::numberOfBins; ++bin)
      histogram.bins[bin] = static_cast<float>(static_cast<double>(counts[bin]) / static_cast<double>(total));
  return histogram;
}

ColourHistogram polygonHistogram(const Image& image, std::span<const Eigen::Vector2f> polygon,
                                 const ColourClassifier& classifier, int pixelStep)
{
  BinCounts counts{};
  countPolygon(image, polygon, classifier, pixelStep, counts);
  return toHistogram(counts);
}
} // namespace tessera
