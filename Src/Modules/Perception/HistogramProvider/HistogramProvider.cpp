#include "Modules/Perception/HistogramProvider/HistogramProvider.h"

#include "Tools/Colour/PolygonHistogram.h"

namespace tessera
{
void HistogramProviderParameters::validate() const
{
  checkPart("thresholds", thresholds);
  // A step wider than a tile leaves tiles without a pixel; 64 still samples a 640 x 480
  // image at 10 x 7 points.
  checkCount("pixelStep", pixelStep, 1, maxPixelStep);
}

void HistogramProvider::initialize()
{
  classifier = std::make_unique<ColourClassifier>(parameters->thresholds);
}

void HistogramProvider::update()
{
  TileHistograms& out = *tileHistograms;
  out.histograms.clear();
  out.probeHistograms.clear();
  // Tiles projected for the other camera's image would cover the wrong pixels.
  out.isValid = backgroundTiles->isValid && !image->empty() && image->camera == backgroundTiles->camera;
  if(!out.isValid)
    return;
  out.histograms.reserve(backgroundTiles->tiles.size());
  bool anyPixel = false;
  for(const VisibleTile& tile : backgroundTiles->tiles)
  {
    out.histograms.push_back(polygonHistogram(*image, tile.quad, *classifier, parameters->pixelStep));
    anyPixel = anyPixel || out.histograms.back().pixelCount > 0.f;
  }
  // Tiles seen but none of their pixels sampled: nothing was measured.
  out.isValid = anyPixel || out.histograms.empty();
  out.probeHistograms.reserve(backgroundTiles->probes.size());
  for(const VisibleTile& tile : backgroundTiles->probes)
    out.probeHistograms.push_back(polygonHistogram(*image, tile.quad, *classifier, parameters->pixelStep));
}

MAKE_MODULE(HistogramProvider)
} // namespace tessera
