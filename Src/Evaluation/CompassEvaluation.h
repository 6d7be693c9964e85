// The background compass on rendered frames of any scene and location: one robot's whole
// compass chain (CameraMatrixProvider, BackgroundWallProvider, TileProjector, HistogramProvider,
// BackgroundMatcher) learns the ring at a grid of known poses, then at random poses with random
// head yaw, learning nothing more, its density is judged against the simulator's ground truth
// with three beliefs: the truth, the truth turned by up to turnRange, and the mirror image.
// compasseval and the BackgroundMatcher evaluation tests run on it.
#pragma once

#include "Evaluation/MatchStatistics.h"
#include "Framework/Config.h"
#include "Libs/Math/Pose2f.h"

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
struct CompassEvaluationSetup
{
  std::filesystem::path scene = "Scenes/Lab2012.json";
  std::filesystem::path configRoot = "Config";
  std::string location;                        // Config/Locations/<location>; "": the scene's
  nlohmann::json wall;                         // replaces backgroundWallProvider.json; null: the location's
  int team = 1, number = 1;                    // the scene's robot that looks
  std::vector<Eigen::Vector2f> learningPlaces; // m, field frame; empty: learningGrid() of the scene's field
  int learningTurns = 18;                      // body orientations at each place, evenly spaced over 360 deg
  std::vector<float> learningHeadYaws = {-0.5f, 0.f, 0.5f}; // rad, at each place and orientation
  int learningLooks = 1;                                    // frames in a row at each learning view
  int poses = 200;                                          // random poses judged
  std::uint32_t seed = 2012;                                // of the random poses
  float headYawRange = 1.5f;                                // rad, head yaw uniform in +-range
  float turnRange = 0.785f;                                 // rad, the turned belief: truth + uniform in +-range
  int minTiles = 4;                                         // a frame with fewer tiles seen is not judged

  /** Ranges checked, the key named in the error. */
  void validate() const;
};

/** What one belief's frames say; shares of the judged frames, errors in degrees. */
struct BeliefResult
{
  double withinTen = 0.0;      // peak within 10 deg of the true orientation
  double withinTwenty = 0.0;   // within 20 deg
  double mirrorRejected = 0.0; // truth, turned: mirroredProbability < 0.5; mirror image: > 0.5 (recognized)
  Quantiles peakError;         // deg, |peak - true orientation|
};
TESSERA_SERIALIZE(BeliefResult, withinTen, withinTwenty, mirrorRejected, peakError)

struct CompassEvaluation
{
  std::string scene, location;
  nlohmann::json wall;                 // the BackgroundWall parameters used
  int learnedTiles = 0, ringTiles = 0; // of the ring after learning
  std::vector<float> depthScales;      // of the wall (BackgroundWall::depthScales)
  std::vector<int> columnsAtDepth;     // after learning, how many columns stand at each depth
  int poses = 0;
  int frames = 0;     // of the poses, those whose frame (belief = truth) is valid with >= minTiles tiles
  double tiles = 0.0; // seen on average in those frames
  BeliefResult truth, turned, mirrored;
};
TESSERA_SERIALIZE(CompassEvaluation, scene, location, wall, learnedTiles, ringTiles, depthScales, columnsAtDepth, poses,
                  frames, tiles, truth, turned, mirrored)

/** The field centre and, at a quarter of the length and a fifth of the width from it, four places round it (m). */
std::vector<Eigen::Vector2f> learningGrid(float fieldLength, float fieldWidth);

/**
 * The configuration a compass evaluation runs: `selection` under `configRoot` (an unknown
 * location is an error listing them), the ring starting empty and never saved, `wall` (if not
 * null) over backgroundWallProvider.json.
 */
Config compassConfig(const std::filesystem::path& configRoot, const ConfigSelection& selection,
                     const nlohmann::json& wall);
/** The wall's parameters `config` runs with: `wall` if not null, else its backgroundWallProvider.json. */
nlohmann::json wallParameters(const Config& config, const nlohmann::json& wall);

/** Learns, then judges; an error naming the key for a bad setup, the file for a bad scene or location. */
CompassEvaluation evaluateCompass(const CompassEvaluationSetup& setup);

/** A few lines of text: frames, and for each belief its shares and peak error. */
std::string compassEvaluationText(const CompassEvaluation& evaluation);
} // namespace tessera
