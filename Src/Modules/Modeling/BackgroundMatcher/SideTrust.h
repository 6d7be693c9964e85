// How far the learned ring can tell this frame's view from the view of the mirror image
// (the other hypothesis of the point-symmetric field). The mirrored pose sees, where the
// estimate expects wall tile i, the mirror tile of i (BackgroundWall::mirrorIndex), so
// the ring can only decide the side where both are learned and look different, by more
// than the observation differs from the better of them. A half-learned ring, a uniform or
// dark venue, or a background that changed (a crowd in front of it) all give little
// trust, and a compass without trust must not steer the side, however peaked its density.
#pragma once

#include "Libs/Colour/HistogramDistance.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Modeling/BackgroundModel.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/TileHistograms.h"

namespace tessera
{
struct SideTrust
{
  // Of the observed (non-empty) tiles, the share whose tile and mirror tile are both learned.
  float coverage = 0.f;
  // Over those pairs, the mean distance between the tile and its mirror tile as learned.
  float contrast = 0.f;
  // Over those pairs, the mean distance from the observation to the nearer of the two.
  float mismatch = 0.f;
  // coverage * max(0, (contrast - mismatch) / contrast): 0 with no pair or no contrast.
  float trust = 0.f;
};

/** The side trust of the observed `tiles` (seen as `histograms`) against `model`. */
SideTrust sideTrust(const BackgroundModel& model, const BackgroundWall& wall, const BackgroundTiles& tiles,
                    const TileHistograms& histograms, HistogramDistance distance);
} // namespace tessera
