// Provides OrientationPDF and BackgroundModel from TileHistograms, BackgroundTiles and
// BackgroundWall (Bader et al. 2012, Sec. 4.3-4.4): the background compass.
//
// Matching: the observed tiles of each wall row, ordered by bearing, are aligned against
// the learned ring by dynamic programming for every offset around the ring (see
// Libs/Matching/RingAlignment.h); an offset's cost becomes a likelihood, placed at the
// orientation the offset implies from the estimated position (and from its mirror image,
// the other hypothesis of the symmetric field), giving a density over 360 degrees.
// Learning: while the localization is confident (RobotPose, SideConfidence) and the
// matcher does not contradict the pose, what is seen updates the knowledge base, so it
// follows a background that changes during a game.
// Persistence: the knowledge base is loaded at start and saved, atomically, per location.
// Depth: on a wall of several depths, each column's depth is learned from parallax, and the
// ring's tiles follow it (Tools/Background/WallDepthLearning.h).
// Sharing: with takeTeammatesTiles, what teammates taught (SharedBackground) fills in the tiles
// not yet learned, before matching (Tools/Background/BackgroundSharing.h).
#pragma once

#include "Framework/Module.h"
#include "Libs/Colour/HistogramDistance.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundModelFile.h"
#include "Representations/Communication/SharedBackground.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BackgroundModel.h"
#include "Representations/Modeling/OrientationPDF.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/TileHistograms.h"
#include "Tools/Background/WallDepthLearning.h"

#include <filesystem>
#include <string>

namespace tessera
{
struct BackgroundMatcherParameters
{
  // Matching (costs are in units of the histogram distance).
  HistogramDistance distance = HistogramDistance::bhattacharyya;
  float occlusionPenalty = 0.5f; // an observed tile that matches nothing (occluded)
  float ringSkipPenalty = 0.1f;  // per ring tile a match drifts from the offset (parallax)
  int maxShift = 1;              // the most ring tiles a match may drift
  float temperature = 0.1f;      // a cost difference of this much is a likelihood factor e
  int minTiles = 3;              // fewer observed tiles: no density (flat, invalid)
  // Hierarchical matching: all offsets on tiles summed `coarseFactor` columns at a time,
  // then the fine alignment only near the best `coarseCandidates` coarse offsets.
  bool hierarchical = false;
  int coarseFactor = 2;
  int coarseCandidates = 3;
  float mirrorWindow = 1.5707964f; // rad either side of an orientation that counts as it

  // Learning.
  float learningRate = 0.05f; // of the running average, once a tile has been seen 1/rate times
  int learnedAfter = 5;       // observations before a tile is evidence
  float minPoseValidity = 0.5f;
  float minSideConfidence = 0.9f;
  // The matcher contradicts the pose if its density is informative enough and puts more
  // than this on the mirrored orientation, or its peak further than maxPeakDeviation away.
  float minInformativeness = 0.3f;
  float maxMirroredProbability = 0.2f;
  float maxPeakDeviation = 0.7853982f; // rad
  // People who stand in front of the background for a while must not become it; a lasting
  // change of the venue must. An observation farther than surpriseDistance from its learned
  // tile is a surprise and is not learned until the tile has surprised for lastingAfter
  // seconds without a break (an unsurprising look at it ends the stretch). 0: off.
  float surpriseDistance = 0.f;
  float lastingAfter = 120.f; // s
  // A learned tile is not taught an observation nearer its learned mirror tile (row, column +
  // columns / 2) than half the distance between the two: a robot that believes the mirror
  // image of its pose sees each tile's mirror tile where it expects the tile.
  bool mirrorGate = true;

  // Persistence. "" means Locations/<location>/backgroundModel.json below the config
  // root; a relative path is relative to the config root.
  std::string modelFile;
  bool loadModel = true;
  bool saveModel = false;    // on the robot: true; in simulations and tests the source tree stays clean
  float saveInterval = 30.f; // s between saves while learning; the last one is saved at the end

  // Sharing: teammates' tiles taken into the unlearned ones, from teachers this sure of their side.
  bool takeTeammatesTiles = false;
  float minTeacherSideConfidence = 0.95f;

  // On a wall of several depths (BackgroundWall::depthScales): learning where each column's
  // background stands (Tools/Background/WallDepthLearning.h).
  WallDepthLearningParameters depth;

  /** Penalties, windows and times >= 0, the temperature > 0, factors >= 1, probabilities in [0, 1]. */
  void validate() const;
};
TESSERA_SERIALIZE(BackgroundMatcherParameters, distance, occlusionPenalty, ringSkipPenalty, maxShift, temperature,
                  minTiles, hierarchical, coarseFactor, coarseCandidates, mirrorWindow, learningRate, learnedAfter,
                  minPoseValidity, minSideConfidence, minInformativeness, maxMirroredProbability, maxPeakDeviation,
                  surpriseDistance, lastingAfter, mirrorGate, modelFile, loadModel, saveModel, saveInterval,
                  takeTeammatesTiles, minTeacherSideConfidence, depth)

/**
 * The density over orientation that the observed tiles give against the model, seen from
 * tiles.robotPose, for valid parameters (BackgroundMatcherParameters::validate). Flat and
 * invalid with fewer than minTiles observed tiles; flat (and uninformative) where nothing
 * observed meets a learned tile.
 */
OrientationPDF matchBackground(const BackgroundModel& model, const BackgroundWall& wall, const BackgroundTiles& tiles,
                               const TileHistograms& histograms, const BackgroundMatcherParameters& parameters);

/** Whether `pdf` contradicts the pose estimate `orientation` (see the parameters). */
bool contradictsPose(const OrientationPDF& pdf, float orientation, const BackgroundMatcherParameters& parameters);

/**
 * Running average of every observed tile into the model tile it shows at tiles.robotPose,
 * except (with parameters.mirrorGate) where it looks like the tile's learned mirror tile.
 * With parameters.surpriseDistance, `surprisedSince` (one time a tile, negative: not
 * surprised; resized to the model) holds when each tile's current stretch of surprises began.
 */
void learnBackground(BackgroundModel& model, const BackgroundTiles& tiles, const TileHistograms& histograms,
                     double time, const BackgroundMatcherParameters& parameters,
                     std::vector<double>* surprisedSince = nullptr);

class BackgroundMatcher : public Module
{
  Requires<TileHistograms> tileHistograms{this};
  Requires<BackgroundTiles> backgroundTiles{this};
  Requires<BackgroundWall> backgroundWall{this};
  Requires<FrameInfo> frameInfo{this};
  Uses<RobotPose> robotPose{this};
  Uses<SideConfidence> sideConfidence{this};
  Uses<SharedBackground> sharedBackground{this};
  Provides<OrientationPDF> orientationPDF{this};
  Provides<BackgroundModel> backgroundModel{this};
  Parameters<BackgroundMatcherParameters> parameters{this};

public:
  ~BackgroundMatcher() override;
  void initialize() override;
  void update() override;

  /** Where the model is loaded from and saved to. */
  const std::filesystem::path& modelFile() const { return file; }

private:
  /** Once the wall is known: the loaded model if it fits the wall, else an empty one. */
  void startModel();
  bool mayLearn() const;
  void save();

  BackgroundModel model; // the knowledge base; copied to the blackboard when it changes
  std::filesystem::path file;
  BackgroundModelFile loaded;
  bool started = false;
  bool mayOverwrite = false; // a bad file found at start is never overwritten
  bool unsaved = false;
  std::vector<double> surprisedSince; // per tile, for the surprise gate (learnBackground)
  double lastSave = 0.0;
};
} // namespace tessera
