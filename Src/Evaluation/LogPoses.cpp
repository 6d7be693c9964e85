#include "Evaluation/LogPoses.h"

#include "Framework/CommandLine.h"
#include "Framework/Validation.h"
#include "Platform/Import/PoseTable.h"
#include "Platform/Log/LogFile.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Modeling/RobotPose.h"

#include <algorithm>

namespace tessera
{
void PoseTableSource::validate() const
{
  checkFinite("truthOffset", offset);
  checkPositive("truthGap", maxGap);
  checkFinite("headingOffset", options.headingOffset);
}

const char* poseTableUsage =
    "  --truth CSV  true poses over time (columns time,x,y,heading; others ignored, so an image table or\n"
    "               a motion-capture export serves), joined to the frames by time: a frame's FrameInfo\n"
    "               time is the table's plus --truth-offset S (default 0; 'epoch': the table's times are\n"
    "               seconds since 1970, joined by the epochAtStart that tessera --record writes into the\n"
    "               log's header), its pose interpolated between the rows around it when they are at most\n"
    "               --truth-gap S apart (default 0.1); --degrees, --flip-x, --flip-y, --heading-offset A as\n"
    "               logimport's. Without it: GroundTruthRobotPose, else the logged RobotPose\n";

PoseTableSource takePoseTableOptions(CommandLine& line)
{
  PoseTableSource source;
  source.table = line.value("--truth", "");
  if(const auto offset = line.option("--truth-offset"))
  {
    source.epoch = *offset == "epoch";
    source.offset = source.epoch ? 0.0 : toNumber("--truth-offset", *offset);
  }
  source.maxGap = line.number("--truth-gap", source.maxGap);
  source.options.degrees = line.flag("--degrees");
  source.options.flipX = line.flag("--flip-x");
  source.options.flipY = line.flag("--flip-y");
  source.options.headingOffset = line.number("--heading-offset", 0.0);
  const bool tableOptions = source.offset != 0.0 || source.epoch || source.maxGap != PoseTableSource{}.maxGap ||
                            source.options.degrees || source.options.flipX || source.options.flipY ||
                            source.options.headingOffset != 0.0;
  if(source.table.empty() && tableOptions)
    throw CommandLineError("--truth-offset, --truth-gap, --degrees, --flip-x, --flip-y and --heading-offset are "
                           "about the table of --truth CSV, which is missing");
  return source;
}

PosedFrames posedFrames(const LogReader& reader, const std::vector<std::string>& needed, const PoseTableSource& source)
{
  source.validate();
  PosedFrames result;
  std::vector<TimedPose> table;
  double offset = source.offset;
  if(!source.table.empty())
  {
    if(source.epoch)
    {
      const nlohmann::json& recorded = reader.header().recordedWith;
      if(!recorded.contains("epochAtStart") || !recorded.at("epochAtStart").is_number())
        throw LogError(source.table.string() + ": --truth-offset epoch needs the log's epochAtStart, which its header "
                                               "lacks (tessera --record writes it; others: give the offset in s)");
      offset = -recorded.at("epochAtStart").get<double>();
    }
    table = readPoseTable(source.table, source.options);
    result.truth = "table " + source.table.string();
  }
  else
  {
    const std::vector<std::string>& logged = reader.header().representations;
    result.truth = std::find(logged.begin(), logged.end(), "GroundTruthRobotPose") != logged.end()
                       ? "GroundTruthRobotPose"
                       : "RobotPose";
  }
  std::vector<std::string> required = needed;
  required.push_back(table.empty() ? result.truth : "FrameInfo");
  for(std::size_t i = 0; i < reader.frameCount(); ++i)
  {
    const LogFrame frame = reader.frame(i);
    const nlohmann::json& r = frame.representations;
    if(!std::all_of(required.begin(), required.end(), [&](const std::string& name) { return r.contains(name); }))
    {
      ++result.skipped;
      continue;
    }
    if(table.empty())
    {
      const Pose2f pose = result.truth == "GroundTruthRobotPose" ? r.at(result.truth).get<GroundTruthRobotPose>().pose
                                                                 : r.at(result.truth).get<RobotPose>().pose;
      result.frames.push_back({i, frame.frame, pose});
    }
    else if(const std::optional<Pose2f> pose =
                poseAt(table, r.at("FrameInfo").get<FrameInfo>().time - offset, source.maxGap))
      result.frames.push_back({i, frame.frame, *pose});
    else
      ++result.unposed;
  }
  return result;
}
} // namespace tessera
