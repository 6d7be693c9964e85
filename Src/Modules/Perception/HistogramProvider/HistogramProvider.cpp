#include "Modules/Perception/HistogramProvider/HistogramProvider.h"

#include "Framework/ConfigError.h"
#include "Tools/Colour/PolygonHistogram.h"

namespace tessera
{
void HistogramProvider::initialize()
{
  const std::optional<std::filesystem::path> file = config().find("histogramProvider.json");
  const std::string origin = file ? file->string() : std::string("histogramProvider parameters");
  if(parameters->pixelStep < 1)
    throw ConfigError(origin + ": 'pixelStep' must be >= 1, is " + std::to_string(parameters->pixelStep));
  try
  {
    classifier = std::make_unique<ColourClassifier>(parameters->thresholds);
  }
  catch(const std::invalid_argument& e)
  {
    throw ConfigError(origin + ": 'thresholds': " + e.what());
  }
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
