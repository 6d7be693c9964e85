#include "Modules/Perception/HistogramProvider/HistogramProvider.h"

#include "Tools/Colour/PolygonHistogram.h"

namespace tessera
{
void HistogramProviderParameters::validate() const
{
  checkPart("thresholds", thresholds);
  checkAtLeast("pixelStep", pixelStep, 1);
}

void HistogramProvider::initialize()
{
  classifier = std::make_unique<ColourClassifier>(parameters->thresholds);
}

void HistogramProvider::update()
{
  TileHistograms& out = *tileHistograms;
  out.histograms.clear();
  // Tiles projected for the other camera's image would cover the wrong pixels.
  out.isValid = backgroundTiles->isValid && !image->empty() && image->camera == backgroundTiles->camera;
  if(!out.isValid)
    return;
  out.histograms.reserve(backgroundTiles->tiles.size());
  for(const VisibleTile& tile : backgroundTiles->tiles)
    out.histograms.push_back(polygonHistogram(*image, tile.quad, *classifier, parameters->pixelStep));
}

MAKE_MODULE(HistogramProvider)
} // namespace tessera
