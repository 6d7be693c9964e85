// A table of true poses over time (motion capture, a referee's tracker, or an image table):
// CSV with a header naming at least the columns time (s), x, y (m) and heading, in the
// conventions and with the options of the image table (ImageTable.h); other columns are
// ignored, so an image table or a motion-capture export with more columns serves as it is.
// A log's frame is joined to it by time: the log's FrameInfo time is the table's time plus
// an offset (the two clocks' difference), and the pose is interpolated between the rows
// before and after it (position linearly, heading along the shorter way), when they are at
// most a gap apart; a frame outside the table or in a longer gap has no true pose.
#pragma once

#include "Platform/Import/ImageTable.h"

#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace tessera
{
struct TimedPose
{
  int line = 0;      // in the table, 1-based
  double time = 0.0; // s, the table's clock
  Pose2f pose;       // field frame, the options applied
};

/** The rows in time order (an error names a row that goes back in time); errors name file, line and column. */
std::vector<TimedPose> readPoseTable(const std::filesystem::path& csv, const ImageTableOptions& options = {});
/** The same from a stream, `name` in messages. */
std::vector<TimedPose> parsePoseTable(std::istream& text, const std::string& name,
                                      const ImageTableOptions& options = {});

/** The pose at `time` (the table's clock), interpolated between rows at most `maxGap` s apart; else nothing. */
std::optional<Pose2f> poseAt(const std::vector<TimedPose>& table, double time, double maxGap);
} // namespace tessera
