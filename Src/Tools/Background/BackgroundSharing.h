// The background shared in a team (Bader et al. 2012 name it their open question:
// "distributing and finding a common background"): which run of its ring a robot teaches
// next, and how a robot takes what its teammates taught into its knowledge base.
//
// Teaching: runs of columns round the ring, in turn, each starting at the next column with a
// learned tile, as many columns as fit the message (Libs/Network/SharedTiles.h).
// Taking ("merged by confidence"): a taught tile counts only if its teacher had learned it and
// was sure of its side (minTeacherSideConfidence: a robot unsure of its side may have learned
// the mirror image, and must not spread it). What this robot learned itself is kept; an
// unlearned tile becomes the observation-weighted mean of its own few observations and the
// teacher's tile, learned, with learnedAfter observations, so that its own sight of the tile
// soon outweighs the teacher's. A teacher's tiles that fit this robot's own learned tiles
// (two or more compared) better at the mirrored columns than at theirs (the two rings are each other's mirror image)
// are refused altogether: one of the two learned the wrong side, and merging would spread it.
#pragma once

#include "Libs/Colour/HistogramDistance.h"
#include "Libs/Network/SharedTiles.h"
#include "Representations/Communication/SharedBackground.h"
#include "Representations/Modeling/BackgroundModel.h"

#include <optional>

namespace tessera
{
struct BackgroundTaking
{
  float minTeacherSideConfidence = 0.95f; // a teacher less sure of its side teaches nothing
  int learnedAfter = 5;                   // observations a taken tile counts as (BackgroundMatcher's learnedAfter)
  HistogramDistance distance = HistogramDistance::bhattacharyya; // for the mirror check
};

struct TakenTiles
{
  int taken = 0;   // unlearned tiles filled in
  int kept = 0;    // taught tiles this robot had learned itself
  int refused = 0; // taught tiles of unsure teachers, of another wall, or of a mirrored ring
};

/**
 * The next run to teach of `model` from column `next` on (advanced past it), within `bytes`
 * bytes of block; none if the model has learned nothing or nothing fits.
 */
std::optional<team::SharedTilesBlock> nextTeachingRun(const BackgroundModel& model, int& next, std::size_t bytes);

/** Takes `shared` into `model` (see above); `time` becomes the taken tiles' lastSeen. */
TakenTiles takeSharedTiles(BackgroundModel& model, const SharedBackground& shared, const BackgroundTaking& rules,
                           double time);
} // namespace tessera
