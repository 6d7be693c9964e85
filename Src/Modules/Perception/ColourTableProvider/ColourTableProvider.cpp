#include "Modules/Perception/ColourTableProvider/ColourTableProvider.h"

namespace tessera
{
void ColourTableProvider::initialize()
{
  colourTable->definitions = *parameters;
  buildColourTable(*colourTable);
}

MAKE_MODULE(ColourTableProvider)
} // namespace tessera
