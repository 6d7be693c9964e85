// Where the robot stood when it took each image of a log: the true pose that compasseval
// --log and the camera calibration judge by. A table of true poses (motion capture; joined
// to the frames by time, Platform/Import/PoseTable.h) wins; else the log's own
// GroundTruthRobotPose (an imported or simulated log); else the RobotPose it logged (a
// robot's recording: its own estimate, the best it knew).
#pragma once

#include "Libs/Math/Pose2f.h"
#include "Platform/Import/ImageTable.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tessera
{
class CommandLine;
class LogReader;

struct PoseTableSource
{
  std::filesystem::path table; // "": none
  ImageTableOptions options;   // the table's units and frame
  double offset = 0.0;         // s: a frame's FrameInfo time is the table's time plus this
  bool epoch = false;          // the table's times are seconds since 1970: the offset is minus the log's
                               // epochAtStart (tessera --record writes it into the header)
  double maxGap = 0.1;         // s: rows farther apart than this are not interpolated between

  /** The offset finite, the gap > 0; the key named in the error. */
  void validate() const;
};

struct PosedFrame
{
  std::size_t index = 0;  // in the log
  std::int64_t frame = 0; // its number
  Pose2f pose;
};

struct PosedFrames
{
  std::string truth; // "GroundTruthRobotPose", "RobotPose" or "table <file>"
  std::vector<PosedFrame> frames;
  int skipped = 0; // frames without a representation of `needed`
  int unposed = 0; // frames with them but no true pose (outside the table or in a gap of it)
};

/** --truth CSV [--truth-offset S|epoch] [--truth-gap S] [--degrees] [--flip-x] [--flip-y] [--heading-offset A]. */
PoseTableSource takePoseTableOptions(CommandLine& line);
/** Those options' lines of an app's usage. */
extern const char* poseTableUsage;

/** The frames holding every representation `needed`, with their true pose; a bad table is an error naming it. */
PosedFrames posedFrames(const LogReader& reader, const std::vector<std::string>& needed, const PoseTableSource& source);
} // namespace tessera
