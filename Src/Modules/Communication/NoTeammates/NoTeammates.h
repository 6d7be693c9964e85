// Provides an empty SharedBackground: a robot that hears no team. For the graphs of the
// compass alone (Oracle, Replay), whose BackgroundMatcher reads what teammates taught.
#pragma once

#include "Framework/Module.h"
#include "Representations/Communication/SharedBackground.h"

namespace tessera
{
class NoTeammates : public Module
{
  Provides<SharedBackground> sharedBackground{this};

public:
  void update() override { sharedBackground->tiles.clear(); }
};
} // namespace tessera
