// Where the background of each wall column really stands, learned from parallax: a column
// is seen at every candidate depth (BackgroundWall::depthScales) in turn, each depth's view
// learned side by side (BackgroundModel::depthTiles). At the right depth a tile shows the
// same background from everywhere on the field; at a wrong one the view slides along the
// background as the robot moves, as a wrong disparity does in stereo matching. So each depth
// is scored by how far a view taken away from where the tile was learned lies from what was
// learned, and a column moves to the depth that predicts its views clearly best; its ring
// tiles then become what was learned at that depth.
#pragma once

#include "Libs/Colour/HistogramDistance.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Modeling/BackgroundModel.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/TileHistograms.h"

namespace tessera
{
struct WallDepthLearningParameters
{
  float baseline = 1.f;     // m: a view this far from where a tile was learned weighs fully (nearer: in proportion)
  float forgetting = 0.01f; // of the error sums per view, so that the depth follows a changing venue
  float margin = 0.15f;     // a column moves when another depth's mean error is this fraction below its own
  float minWeight = 5.f;    // error weight (views from a baseline away) each depth needs before a move
  bool mirrorGate = true;   // as BackgroundMatcher's: no depth tile learns a view nearer its mirror tile

  /** Lengths and weights >= 0, fractions in [0, 1]. */
  void validate() const;
};
TESSERA_SERIALIZE(WallDepthLearningParameters, baseline, forgetting, margin, minWeight, mirrorGate)

struct DepthLearningRules
{
  HistogramDistance distance = HistogramDistance::bhattacharyya;
  float learningRate = 0.05f; // BackgroundMatcher's, for the depth tiles' running averages
  int learnedAfter = 5;       // BackgroundMatcher's: a ring tile taken from a depth tile is learned after as many views
};

/**
 * On a probe frame (tiles.probeDepths not empty): teaches the depth tiles at each probed depth
 * what the probes and the tiles of columns already at that depth show, seen from `position`, then
 * moves each column seen to its best depth (see above); how many moved. Nothing without depth tiles.
 */
int learnWallDepths(BackgroundModel& model, const BackgroundTiles& tiles, const TileHistograms& histograms,
                    const Eigen::Vector2f& position, double time, const WallDepthLearningParameters& parameters,
                    const DepthLearningRules& rules);

/** Blends `seen` into `learned` by `rate` (bins renormalized); the pixel count likewise. */
void blendHistogram(ColourHistogram& learned, const ColourHistogram& seen, float rate);

/** Whether `seen` lies nearer `opposite` than half the distance between `own` and `opposite`. */
bool nearerTheMirror(const ColourHistogram& seen, const ColourHistogram& own, const ColourHistogram& opposite,
                     HistogramDistance distance);
} // namespace tessera
