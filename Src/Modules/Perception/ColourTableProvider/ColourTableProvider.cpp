#include "Modules/Perception/ColourTableProvider/ColourTableProvider.h"

#include "Framework/ConfigError.h"

#include <stdexcept>

namespace tessera
{
void ColourTableProvider::initialize()
{
  colourTable->definitions = *parameters;
  try
  {
    buildColourTable(*colourTable);
  }
  catch(const std::invalid_argument& e)
  {
    const auto file = config().find("colourTableProvider.json");
    throw ConfigError((file ? file->string() : std::string("colourTableProvider parameters")) + ": " + e.what());
  }
}

MAKE_MODULE(ColourTableProvider)
} // namespace tessera
