// Which of the 14 histogram bins (ColourHistogram) a YCbCr pixel falls into, given the
// thresholds of Bader et al. (2012, Sec. 4.2): a pixel whose chroma radius
// sqrt((Cb-128)^2 + (Cr-128)^2) is below chromaRadius is achromatic, white if
// Y >= whiteMinY, else black; any other pixel goes to layer (Y >= middleLayerMinY) +
// (Y >= lightLayerMinY) and to the colour class of the signs of Cb-128 and Cr-128.
// The classifier keeps look-up tables so that a pixel costs two table reads.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Colour/ColourHistogram.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tessera
{
struct ColourThresholds
{
  float chromaRadius = 8.f; // achromatic below this chroma radius (of 128); camera noise is a few units
  int whiteMinY = 128;      // achromatic pixels at or above this Y are white
  int middleLayerMinY = 86; // chromatic pixels at or above this Y are at least in the middle layer
  int lightLayerMinY = 171; // ... and at or above this one in the light layer

  /** A chroma radius >= 0; Y thresholds in [0, 256], the light layer's not below the middle one's. */
  void validate() const;
};
TESSERA_SERIALIZE(ColourThresholds, chromaRadius, whiteMinY, middleLayerMinY, lightLayerMinY)

class ColourClassifier
{
public:
  /** Inconsistent thresholds (see ColourThresholds::validate) are a ValueError naming the threshold. */
  explicit ColourClassifier(const ColourThresholds& thresholds = {});

  /** The bin of a pixel, straight from the definition (no tables); what the tables hold. */
  static std::size_t classify(const ColourThresholds& thresholds, int y, int cb, int cr);

  /** The chroma code of a (Cb, Cr) pair: 0..3 the colour class, achromatic for the cylinder. */
  static constexpr std::uint8_t achromatic = 4;
  std::uint8_t chromaCode(int cb, int cr) const { return chromaCodes_[static_cast<std::size_t>(cb << 8 | cr)]; }
  /** The bin of a pixel of luma y whose chroma code is known. */
  std::uint8_t bin(std::uint8_t chromaCode, int y) const
  {
    return bins_[static_cast<std::size_t>(chromaCode << 8 | y)];
  }
  std::uint8_t operator()(int y, int cb, int cr) const { return bin(chromaCode(cb, cr), y); }

  const ColourThresholds& thresholds() const { return thresholds_; }
  /** Raw tables for inner loops: chroma codes indexed by cb << 8 | cr, bins by code << 8 | y. */
  const std::uint8_t* chromaCodeTable() const { return chromaCodes_.data(); }
  const std::uint8_t* binTable() const { return bins_.data(); }

  /**
   * The three Y thresholds cut Y into at most four luma classes, within each of which a
   * pixel's bin depends on its chroma code only: lumaClass(y) is the number of thresholds
   * at or below y, and bin(code, y) == lumaClassBin(code, lumaClass(y)).
   */
  static constexpr int lumaClasses = 4;
  const std::uint8_t* lumaClassTable() const { return lumaClasses_.data(); }
  std::uint8_t lumaClassBin(std::uint8_t chromaCode, int lumaClass) const
  {
    return lumaClassBins_[static_cast<std::size_t>(chromaCode * lumaClasses + lumaClass)];
  }

private:
  ColourThresholds thresholds_;
  std::vector<std::uint8_t> chromaCodes_;    // 256 * 256
  std::array<std::uint8_t, 5 * 256> bins_{}; // per chroma code and Y
  std::array<std::uint8_t, 256> lumaClasses_{};
  std::array<std::uint8_t, 5 * lumaClasses> lumaClassBins_{};
};
} // namespace tessera
