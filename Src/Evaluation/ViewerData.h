// What the match viewer (report.html) shows of one match, as the JSON its page reads; a
// match process writes it as viewer.json beside match.json. In the global frame (team 1
// attacks +x; team 2's poses turned about the centre), as integers to keep the page small:
// lengths in mm, angles in mrad, times in ms, shares in per mille (in camera samples per cent).
//   seed, scene, scenario, duration (s), field (FieldDimensions), events (the referee's, each
//   with the text report.md gives it), backdropChanges [{from, to, photo}] (s), tileColours
//   (a CSS colour a wall tile index, as the PNG figures draw them),
//   time: the frames kept, the first of every trackInterval s (all robots share them),
//   ball {x, y}, and robots [{team, number, x, y, heading (truth), estimateX, estimateY,
//   estimateHeading, orientationError (estimate - truth; null without an estimate),
//   compassError (the OrientationPDF's peak - truth; null unless it used enough tiles),
//   side (SideConfidence), flags (ViewerFlags)}], each an array over `time`,
//   camera: samples (CameraSamples), in the order the match took them (by time, then robot).
#pragma once

#include "Evaluation/Match.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

namespace tessera
{
/** The bits of a robot's flags in a kept frame. */
struct ViewerFlags
{
  static constexpr int estimateValid = 1;
  static constexpr int flipped = 2; // the estimate is closer to the truth's mirror image (isFlipped)
  static constexpr int penalized = 4;
  static constexpr int fallen = 8;
  static constexpr int playing = 16; // the game is in PLAYING
};

/**
 * The viewer's camera samples, made compact as the match hands them over
 * (MatchSetup::cameraSample) and written to a spool file one a line, so that a match of
 * any length keeps neither images nor samples in memory (about 15 kB a sample as JSON
 * values: ten robots' samples grew a match by 8 MB a simulated minute). A sample is
 *   {robot, time, width, height, jpeg (base64 of the frame, scaled to at most imageWidth x
 *    height px), cameraWidth, cameraHeight (the frame's own size), tiles [[index, x0, y0,
 *    ..., x3, y3]] (the quad's corners in the frame's own pixels, by increasing bearing),
 *    seen and learned [[14 bins]] (per cent; learned [] where the tile is not learned),
 *    pdf [[bin, per cent of the peak]] (the density's 1-degree bins that are not 0; []
 *    unless valid), truth, estimate, peak (team frame), tilesUsed}.
 */
class CameraSamples
{
public:
  // 224 x 168 at JPEG quality 50: about 3 kB a frame (4 kB as base64), which keeps the
  // default match's report.html (4 robots, 180 s, a sample a robot a second) under 5 MB.
  /** Samples into `spool` (created or emptied; throws naming it if it cannot be written). */
  explicit CameraSamples(std::filesystem::path spool, int imageWidth = 224, int jpegQuality = 50);

  void add(const CameraSnapshot& snapshot);
  /** For MatchSetup::cameraSample: adds to this, which must outlive the match. */
  std::function<void(const CameraSnapshot&)> recorder();
  /** The spool file (each line a sample's JSON, in the order added), complete once flushed. */
  const std::filesystem::path& spool() const { return spool_; }
  void flush();
  /** One more than the highest tile index of any sample (0 without tiles). */
  int tileCount() const { return tileCount_; }

private:
  std::filesystem::path spool_;
  std::ofstream out_;
  int imageWidth_;
  int jpegQuality_;
  int tileCount_ = 0;
};

/** The viewer's data of `match` without its camera samples ("camera": []), with the tile colours up to `tileCount`;
 * frames kept every `trackInterval` s. */
nlohmann::json viewerData(const MatchResult& match, const StatisticsParameters& parameters, int tileCount,
                          double trackInterval = 0.1);

/** viewer.json: viewerData with `samples`' spool as its "camera", streamed so that the samples are never all in
 * memory; the same bytes as the whole object's dump(). Throws naming `file` if it cannot be written. */
void writeViewerData(const std::filesystem::path& file, const MatchResult& match,
                     const StatisticsParameters& parameters, CameraSamples& samples, double trackInterval = 0.1);

/** A colour as CSS "#rrggbb" from OpenCV's BGR (0 .. 255). */
std::string cssColour(double blue, double green, double red);
} // namespace tessera
