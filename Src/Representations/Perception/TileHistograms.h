// One 14-bin colour histogram per visible background tile (Bader et al. 2012, Sec. 4.2).
#pragma once

#include "Framework/Representation.h"
#include "Libs/Colour/ColourHistogram.h"

#include <vector>

namespace tessera
{
struct TileHistograms
{
  bool isValid = false;
  std::vector<ColourHistogram> histograms;      // histograms[i] belongs to BackgroundTiles::tiles[i]
  std::vector<ColourHistogram> probeHistograms; // probeHistograms[i] to BackgroundTiles::probes[i]
};
TESSERA_REPRESENTATION(TileHistograms, isValid, histograms, probeHistograms)
} // namespace tessera
