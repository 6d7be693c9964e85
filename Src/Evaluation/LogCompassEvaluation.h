// The background compass on the images of a log (real ones imported by logimport, or a
// simulator's): k-fold cross-validation. The images are cut into K folds of consecutive
// images (neighbours in time look alike, so interleaving them would learn the very view it
// then judges); for each fold a fresh compass chain (the Replay scenario's graph) learns
// its ring from the other folds' images at their true poses, then judges each of the
// fold's images, learning nothing, with the belief right and mirrored. Each image's field
// lines are measured against the markings (px), and with `calibrate` each camera is first
// calibrated on them (Evaluation/LogCalibration.h) and the compass runs with that camera.
// compasseval --log.
#pragma once

#include "Evaluation/LogPoses.h"
#include "Evaluation/MatchStatistics.h"
#include "Tools/Calibration/CameraCalibrationFit.h"

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
struct LogCompassSetup
{
  std::filesystem::path log;
  std::filesystem::path configRoot = "Config";
  std::string robot, location; // Config/Robots/<robot>, Config/Locations/<location>; "": the log's
  nlohmann::json wall;         // replaces backgroundWallProvider.json; null: the location's
  int folds = 5;               // 0: leave one out (as many folds as images)
  int minTiles = 4;            // an image whose frame sees fewer tiles is not judged
  PoseTableSource truth;       // a table of true poses joined by time; none: the log's own
  bool calibrate = false;      // first calibrate each camera on the log's field lines, then judge with it
  CameraCalibrationSettings calibration;

  /** Ranges checked, the key named in the error. */
  void validate() const;
};

/** The fold (0-based) image `index` of `count` falls in: K blocks of consecutive images, sizes differing by at most
 * one. */
int foldOf(std::size_t index, std::size_t count, int folds);

struct ImageJudgement
{
  std::size_t image = 0;  // position among the log's images
  std::int64_t frame = 0; // the log frame's number
  int fold = 0;
  int tiles = 0;                 // seen with the belief right
  bool judged = false;           // its density valid and at least minTiles tiles
  double peakError = 0.0;        // deg, |peak - true orientation|, belief right
  bool mirrorRejected = false;   // belief right: mirroredProbability < 0.5
  bool mirrorRecognized = false; // belief mirrored: mirroredProbability > 0.5
  // The field-line points the perception found and their median distance (px) from the markings
  // under the configured camera and, with calibrate, the calibrated one (0 without points).
  int linePoints = 0;
  double markingsBefore = 0.0, markingsAfter = 0.0;
};
TESSERA_SERIALIZE(ImageJudgement, image, frame, fold, tiles, judged, peakError, mirrorRejected, mirrorRecognized,
                  linePoints, markingsBefore, markingsAfter)

/** Shares of the judged images. */
struct FoldSummary
{
  int images = 0, judged = 0;
  double withinTen = 0.0, withinTwenty = 0.0, mirrorRejected = 0.0, mirrorRecognized = 0.0;
  double tiles = 0.0;  // seen on average by the judged images
  Quantiles peakError; // deg
};
TESSERA_SERIALIZE(FoldSummary, images, judged, withinTen, withinTwenty, mirrorRejected, mirrorRecognized, tiles,
                  peakError)

/** A share's spread over the folds that judged any image. */
struct FoldSpread
{
  int folds = 0;
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0;
};
TESSERA_SERIALIZE(FoldSpread, folds, mean, sd, min, max)

struct LogCompassEvaluation
{
  std::string log, robot, location;
  nlohmann::json wall;
  std::string truth; // the representation taken as the true pose
  int folds = 0;
  int skippedFrames = 0;                             // frames without an image or camera data
  int unposedFrames = 0;                             // frames with them but outside the truth table (or in a gap of it)
  std::vector<CameraCalibrationResult> calibrations; // with calibrate: each camera's
  std::vector<ImageJudgement> images;
  std::vector<FoldSummary> perFold;
  FoldSummary all;
  FoldSpread withinTen, withinTwenty, mirrorRejected, mirrorRecognized;
};
TESSERA_SERIALIZE(LogCompassEvaluation, log, robot, location, wall, truth, folds, skippedFrames, unposedFrames,
                  calibrations, images, perFold, all, withinTen, withinTwenty, mirrorRejected, mirrorRecognized)

/** Cross-validates; an error names the key of a bad setup, the file of a bad log or configuration. */
LogCompassEvaluation evaluateCompassOnLog(const LogCompassSetup& setup);

/** A line an image, then the summary with its spread over the folds. */
std::string logCompassEvaluationText(const LogCompassEvaluation& evaluation);
} // namespace tessera
