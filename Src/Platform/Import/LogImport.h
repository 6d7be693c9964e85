// A folder of camera images and its table (ImageTable.h) into a Tessera log that replay,
// logtool and compasseval read: a frame an image, holding what a NAO's platform would have
// delivered with it (Image, CameraInfo, JointAngles, InertialData, TorsoMatrix, FrameInfo)
// and the table's pose as the ground truth (GroundTruthRobotPose) and as the RobotPose the
// Replay scenario's compass runs on (with SideConfidence 1: the pose is known).
#pragma once

#include "Framework/Config.h"
#include "Platform/Import/ImageTable.h"
#include "Platform/Log/LogFile.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/Image.h"

#include <filesystem>
#include <string>

namespace tessera
{
struct LogImportSetup
{
  std::filesystem::path table;                 // the CSV
  std::filesystem::path out;                   // the log written
  std::filesystem::path configRoot = "Config"; // where the camera models are
  ImageTableOptions options;
  std::string robot;                // Config/Robots/<robot>; "": the table's NAO version's camera model
  std::string location = "Default"; // recorded in the log's header, the replay's default
  int compressionLevel = defaultImageCompressionLevel;

  /** Files named, the heading offset finite, the compression level in 0..19; the key named in the error. */
  void validate() const;
};

struct LogImportResult
{
  std::size_t frames = 0;
  std::string robot; // the camera model used
};

/**
 * What a NAO with `intrinsics` and `dimensions` would have logged with `image` taken as `row`
 * says, as log frame `frame`. The importer and the simulator's image sets (which log their
 * rendered frames so) share it, so that the two differ in nothing but the pixels.
 */
LogFrame importedFrame(const ImageRow& row, Image image, const CameraInfo& model, const RobotDimensions& dimensions,
                       std::int64_t frame);
/** The header of such a log; `robot` and `location` as the replay will configure itself. */
LogHeader importedLogHeader(const std::string& robot, const std::string& location, const nlohmann::json& recordedWith);

/**
 * Reads the table and every image and writes the log, atomically (a failed import leaves
 * no log). One log holds one robot: rows of different NAO versions are an error naming the line.
 */
LogImportResult importImageLog(const LogImportSetup& setup);
} // namespace tessera
