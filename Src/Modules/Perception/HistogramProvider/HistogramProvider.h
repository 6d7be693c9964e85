// Provides TileHistograms: the 14-bin colour histogram (Bader et al. 2012, Sec. 4.2) of
// each visible background tile, computed directly on the YUV422 Image over the pixels
// whose centres lie inside the tile's quad, optionally on every pixelStep-th row and
// column only, normalized, and likewise of each probe tile (the wall seen at another depth).
// The thresholds of the colour classes are parameters.
#pragma once

#include "Framework/Module.h"
#include "Libs/Colour/ColourClassifier.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/TileHistograms.h"

#include <memory>

namespace tessera
{
struct HistogramProviderParameters
{
  ColourThresholds thresholds;
  int pixelStep = 1; // 1: every pixel; n: every n-th row and column

  /** Consistent thresholds, a step in [1, maxPixelStep]. */
  void validate() const;

  static constexpr int maxPixelStep = 64;
};
TESSERA_SERIALIZE(HistogramProviderParameters, thresholds, pixelStep)

class HistogramProvider : public Module
{
  Requires<Image> image{this};
  Requires<BackgroundTiles> backgroundTiles{this};
  Provides<TileHistograms> tileHistograms{this};
  Parameters<HistogramProviderParameters> parameters{this};

public:
  void initialize() override;
  void update() override;

private:
  std::unique_ptr<ColourClassifier> classifier; // its tables, built once from the thresholds
};
} // namespace tessera
