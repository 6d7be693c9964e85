// A log as MCAP channels that Foxglove and Lichtblick open: every logged representation as
// JSON on the topic /<Representation> (binary blobs as base64 strings), stamped with the
// frame's FrameInfo time; images (values with YUYV pixels) as foxglove.RawImage, and the
// poses (RobotPose, GroundTruthRobotPose) also as foxglove.PoseInFrame on
// /<Representation>/pose in the frame "field" (the robot's own team's field frame; when
// several robots share a file, a frame of their team's, see exportLog).
// RobotPose, GroundTruthRobotPose and FrameInfo get JSON schemas of their fields; the other
// representations the generic {"type": "object"}.
#pragma once

#include "Libs/Mcap/Foxglove.h"
#include "Platform/Log/LogFile.h"
#include "Representations/Infrastructure/Image.h"

#include <cstdint>
#include <functional>
#include <string>

namespace tessera
{
/** An image as a foxglove.CompressedImage message (at ns); the log layer has no image codec, its callers may. */
using McapImageEncoder = std::function<nlohmann::json(std::uint64_t ns, const Image& image)>;

/** Where a log goes in an MCAP file shared with others. */
struct McapLogPlace
{
  std::string topicPrefix;          // e.g. "/team1-2"
  std::string fieldFrame = "field"; // the frame id of the robot's team's field frame
};

/**
 * Writes the frames of `log` into `out` at `place`; images as foxglove.RawImage, or as
 * foxglove.CompressedImage by `encoder` if it is given. Returns the messages written.
 */
std::uint64_t exportLog(const LogReader& log, foxglove::JsonMcap& out, const McapLogPlace& place = {},
                        const McapImageEncoder& encoder = {});

/** `log` alone into the MCAP file `file`; returns the messages written. */
std::uint64_t exportLog(const LogReader& log, const std::filesystem::path& file);
} // namespace tessera
