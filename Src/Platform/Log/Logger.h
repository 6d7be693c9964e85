// Records the representations that `logger.json` selects from a robot's blackboard, one
// log frame per cycle. Used by every platform that records (Sim, the robot binary, replay).
#pragma once

#include "Framework/Blackboard.h"
#include "Framework/Config.h"
#include "Platform/Log/LogFile.h"

#include <memory>

namespace tessera
{
struct LoggerParameters
{
  std::vector<std::string> representations = {"Image", "CameraInfo", "JointAngles", "FrameInfo"};

  void validate() const {} // the names are checked against the blackboard when a frame is recorded
};
TESSERA_SERIALIZE(LoggerParameters, representations)

class Logger
{
public:
  /** Opens `file` for the representations that `logger.json` along `config`'s search path names. */
  Logger(const Config& config, const std::filesystem::path& file, const nlohmann::json& recordedWith = {});
  /** Records `representations` explicitly. */
  Logger(const std::vector<std::string>& representations, const Config& config, const std::filesystem::path& file,
         const nlohmann::json& recordedWith = {});

  /** One frame. A selected representation that is not on the blackboard is an error naming it. */
  void record(const Blackboard& blackboard, std::int64_t frame);

  const std::vector<std::string>& representations() const { return selected; }
  const LogWriter& writer() const { return *writer_; }

private:
  std::vector<std::string> selected;
  std::string source;
  std::unique_ptr<LogWriter> writer_;
};

/**
 * Writes the logged values of `frame` into the blackboard for each name in `names` that the
 * frame holds. A name the blackboard does not know is an unknown representation: an error.
 */
void applyLogFrame(const LogFrame& frame, const std::vector<std::string>& names, Blackboard& blackboard,
                   const std::string& logName);
} // namespace tessera
