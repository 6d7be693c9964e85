// Provides the ColourTable: the location's colour class definitions (its parameters,
// colourTableProvider.json, one file a location since the light differs) turned into
// the look-up table the perceptors classify pixels with. Built once, at initialization.
#pragma once

#include "Framework/Module.h"
#include "Representations/Perception/ColourTable.h"

namespace tessera
{
class ColourTableProvider : public Module
{
  Provides<ColourTable> colourTable{this};
  Parameters<ColourClassDefinitions> parameters{this};

public:
  void initialize() override;
  void update() override {}
};
} // namespace tessera
