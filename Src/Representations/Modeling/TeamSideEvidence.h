// What the teammates say about this robot's playing direction: the log-odds that its pose
// estimate is the mirror image of the truth, from its ball against theirs (B-Human's way of
// resolving the symmetric field with a team). Provided by the TeamSideEvidenceProvider; the SelfLocator
// adds `mirroredLogOdds` to its side belief.
#pragma once

#include "Framework/Representation.h"

#include <cmath>

namespace tessera
{
struct TeamSideEvidence
{
  // > 0: the teammates' balls agree with this robot's mirrored; < 0: as it is; 0: no word. Already
  // weighted for one cycle (the module's gain), so the SelfLocator adds it as it is.
  float mirroredLogOdds = 0.f;
  int teammatesCounted = 0; // teammates sure of their side whose recent ball was compared
  int teammatesIgnored = 0; // heard from, but unsure of their side, fallen, without a valid pose or ball

  /** The probability that the estimate is mirrored, by this cycle's evidence alone. */
  float mirroredProbability() const { return 1.f / (1.f + std::exp(-mirroredLogOdds)); }
};
TESSERA_REPRESENTATION(TeamSideEvidence, mirroredLogOdds, teammatesCounted, teammatesIgnored)
} // namespace tessera
