#include "Tools/Colour/PolygonHistogram.h"

#include "Libs/Geometry/PolygonScan.h"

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

  // A YUYV pair shares its chroma code, and within a luma class the bin depends on the
  // code only, so a pair is counted at once by (code, luma class of each pixel): one
  // increment per two pixels. Two sets of counters, for alternate pairs, so that
  // consecutive increments of the same counter do not wait for each other.
  const std::uint8_t* const lumaClass = classifier.lumaClassTable();
  constexpr int classes = ColourClassifier::lumaClasses;
  constexpr int pairKeys = (ColourClassifier::achromatic + 1) * classes * classes;
  std::array<std::uint32_t, pairKeys> pairsA{}, pairsB{};
  std::array<std::uint32_t, 16> singles{}; // pixels counted alone: span ends and subsampled pixels
  // Unsigned arithmetic throughout: no sign extension of the indices in the inner loop.
  const auto pairKey = [&](const std::uint8_t* p) -> std::size_t
  {
    const std::size_t code = chroma[std::size_t{p[1]} << 8 | p[3]];
    return (code * classes + lumaClass[p[0]]) * classes + lumaClass[p[2]];
  };
  const auto single = [&](const std::uint8_t* pair, std::size_t luma)
  { ++singles[bins[std::size_t{chroma[std::size_t{pair[1]} << 8 | pair[3]]} << 8 | pair[luma]]]; };
  if(pixelStep == 1)
    scanPolygon(polygon, image.width, image.height,
                [&](int row, int begin, int end)
                {
                  const std::uint8_t* const line = pixels + static_cast<std::size_t>(row) * rowBytes;
                  const std::uint8_t* p = line + 2 * static_cast<std::size_t>(begin & ~1);
                  const std::uint8_t* const pairsEnd = line + 2 * static_cast<std::size_t>(end & ~1);
                  if(begin & 1) // the span starts with the second pixel of a pair: Y at byte 2
                  {
                    single(p, 2);
                    p += 4;
                  }
                  for(; p + 4 < pairsEnd; p += 8)
                  {
                    ++pairsA[pairKey(p)];
                    ++pairsB[pairKey(p + 4)];
                  }
                  if(p < pairsEnd)
                  {
                    ++pairsA[pairKey(p)];
                    p += 4;
                  }
                  if(end & 1) // ... and ends with the first pixel of a pair: Y at byte 0
                    single(p, 0);
                });
  else
    scanPolygon(polygon, image.width, image.height,
                [&](int row, int begin, int end)
                {
                  if(row % pixelStep != 0)
                    return;
                  const std::uint8_t* const line = pixels + static_cast<std::size_t>(row) * rowBytes;
                  for(int x = (begin + pixelStep - 1) / pixelStep * pixelStep; x < end; x += pixelStep)
                    single(line + 2 * static_cast<std::size_t>(x & ~1), static_cast<std::size_t>(x & 1) * 2);
                });
  for(int key = 0; key < pairKeys; ++key)
  {
    const std::uint32_t n = pairsA[static_cast<std::size_t>(key)] + pairsB[static_cast<std::size_t>(key)];
    if(n == 0)
      continue;
    const std::uint8_t code = static_cast<std::uint8_t>(key / (classes * classes));
    counts[classifier.lumaClassBin(code, key / classes % classes)] += n;
    counts[classifier.lumaClassBin(code, key % classes)] += n;
  }
  for(std::size_t bin = 0; bin < ColourHistogram::numberOfBins; ++bin)
    counts[bin] += singles[bin];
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
