// The background tiles teammates taught in the team messages that arrived this cycle
// (Libs/Network/SharedTiles.h), each with what its teacher said of its own side: the
// BackgroundMatcher takes them into the tiles of its knowledge base it has not learned.
// Provided by the TeamMessageReceiver (empty where no team is heard: NoTeammates).
#pragma once

#include "Framework/Representation.h"
#include "Libs/Colour/ColourHistogram.h"

#include <vector>

namespace tessera
{
struct SharedTile
{
  int teacher = 0;  // its player number
  int wallRows = 0; // of the wall it was learned on
  int wallColumns = 0;
  int row = 0, column = 0;   // on that wall
  int timesSeen = 0;         // by the teacher (saturated at 255); >= 1: learned there
  ColourHistogram histogram; // as the message carries it (coarse, renormalized)
  float teacherSideConfidence = 0.5f;
};
TESSERA_SERIALIZE(SharedTile, teacher, wallRows, wallColumns, row, column, timesSeen, histogram, teacherSideConfidence)

struct SharedBackground
{
  std::vector<SharedTile> tiles; // this cycle's, in the order the messages arrived
};
TESSERA_REPRESENTATION(SharedBackground, tiles)
} // namespace tessera
