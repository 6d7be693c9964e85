// The paper's 14-bin colour histogram in YCbCr (Bader et al. 2012, Sec. 4.2):
// an inner cylinder around the Y axis holds the achromatic pixels, split into black and
// white by Y; the rest of the space is cut into three Y layers, each into four colour
// classes by the signs of Cb-128 and Cr-128.
#pragma once

#include "Framework/Representation.h"

#include <array>
#include <cstddef>

namespace tessera
{
struct ColourHistogram
{
  static constexpr std::size_t numberOfBins = 14;
  // Bin layout: 0 black, 1 white, then 2 + 4 * layer + colourClass with layer 0 (dark)
  // to 2 (light) and colourClass = 2 * (Cr >= 128) + (Cb >= 128).
  static constexpr std::size_t black = 0;
  static constexpr std::size_t white = 1;
  static constexpr std::size_t colourBin(std::size_t layer, bool crPositive, bool cbPositive)
  {
    return 2 + 4 * layer + 2 * (crPositive ? 1 : 0) + (cbPositive ? 1 : 0);
  }

  std::array<float, numberOfBins> bins{}; // normalized: sums to 1 unless empty
  float pixelCount = 0.f;                 // how many pixels were counted (before normalizing)

  float& operator[](std::size_t i) { return bins[i]; }
  float operator[](std::size_t i) const { return bins[i]; }
};
TESSERA_SERIALIZE(ColourHistogram, bins, pixelCount)
} // namespace tessera
