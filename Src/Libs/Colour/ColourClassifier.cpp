#include "Libs/Colour/ColourClassifier.h"

#include "Framework/Validation.h"

#include <cmath>

namespace tessera
{
namespace
{
bool isAchromatic(float chromaRadius, int cb, int cr)
{
  const int dcb = cb - 128;
  const int dcr = cr - 128;
  // In double, the square of a float is exact, so this is exactly "radius < chromaRadius".
  const double radius = static_cast<double>(chromaRadius);
  return static_cast<double>(dcb * dcb + dcr * dcr) < radius * radius;
}

std::uint8_t colourClass(int cb, int cr)
{
  return static_cast<std::uint8_t>(2 * (cr >= 128) + (cb >= 128));
}
} // namespace

void ColourThresholds::validate() const
{
  checkNonNegative("chromaRadius", chromaRadius);
  checkRange("whiteMinY", whiteMinY, 0, 256);
  checkRange("middleLayerMinY", middleLayerMinY, 0, 256);
  checkRange("lightLayerMinY", lightLayerMinY, 0, 256);
  checkNotBelow("lightLayerMinY", lightLayerMinY, "middleLayerMinY", middleLayerMinY);
}

ColourClassifier::ColourClassifier(const ColourThresholds& thresholds) : thresholds_(thresholds), chromaCodes_(65536)
{
  thresholds.validate();
  for(int cb = 0; cb < 256; ++cb)
    for(int cr = 0; cr < 256; ++cr)
      chromaCodes_[static_cast<std::size_t>(cb << 8 | cr)] =
          isAchromatic(thresholds.chromaRadius, cb, cr) ? achromatic : colourClass(cb, cr);
  for(int y = 0; y < 256; ++y)
  {
    const int layer = (y >= thresholds.middleLayerMinY) + (y >= thresholds.lightLayerMinY);
    for(std::uint8_t code = 0; code < 4; ++code)
      bins_[static_cast<std::size_t>(code << 8 | y)] = static_cast<std::uint8_t>(2 + 4 * layer + code);
    bins_[static_cast<std::size_t>(achromatic << 8 | y)] =
        static_cast<std::uint8_t>(y >= thresholds.whiteMinY ? ColourHistogram::white : ColourHistogram::black);
  }
  // Every threshold is a step of one of the luma class's flags (white, layer >= 1,
  // layer 2), so the bin is constant within a class; any member of it stands for it.
  for(int y = 0; y < 256; ++y)
  {
    const int lumaClass =
        (y >= thresholds.whiteMinY) + (y >= thresholds.middleLayerMinY) + (y >= thresholds.lightLayerMinY);
    lumaClasses_[static_cast<std::size_t>(y)] = static_cast<std::uint8_t>(lumaClass);
    for(std::uint8_t code = 0; code <= achromatic; ++code)
      lumaClassBins_[static_cast<std::size_t>(code * lumaClasses + lumaClass)] =
          bins_[static_cast<std::size_t>(code << 8 | y)];
  }
}

std::size_t ColourClassifier::classify(const ColourThresholds& thresholds, int y, int cb, int cr)
{
  if(isAchromatic(thresholds.chromaRadius, cb, cr))
    return y >= thresholds.whiteMinY ? ColourHistogram::white : ColourHistogram::black;
  const std::size_t layer = (y >= thresholds.middleLayerMinY ? 1 : 0) + (y >= thresholds.lightLayerMinY ? 1 : 0);
  return ColourHistogram::colourBin(layer, cr >= 128, cb >= 128);
}
} // namespace tessera
