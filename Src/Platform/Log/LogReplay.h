// Replays a log through a robot's module graph: the log stands in for the platform and
// for any module named in `feed`, and the remaining modules run on what it provides.
// This is how a recorded match is rerun with one module changed.
#pragma once

#include "Framework/Cycle.h"
#include "Platform/Log/LogFile.h"

#include <memory>

namespace tessera
{
/**
 * `modules` with everything the log provides moved to the platform: the platform's own
 * representations, and those of each entry in `feed` (a module: all it provides; or a
 * representation). What must come from the log but is not in it is an error.
 */
ModulesConfig feedFromLog(ModulesConfig modules, const std::vector<std::string>& logged,
                          const std::vector<std::string>& feed, const std::string& logName);

/**
 * The configuration a replay of a log with `header` runs in: `options` (a command line's
 * --config, --robot, --location and --scenario) over the robot, location and scenario the
 * log was recorded with. Without a --scenario, a log that does not hold the platform of the
 * scenario it was recorded in (a match's: no odometry) replays in the scenario its header
 * names for that, "replayScenario"; `note` then says so.
 */
Config replayConfig(const LogHeader& header, const std::vector<std::string>& options, std::string* note = nullptr);

class LogReplay
{
public:
  LogReplay(const std::filesystem::path& log, Config config, const std::vector<std::string>& feed = {});

  std::size_t frameCount() const { return reader.frameCount(); }
  /** The position (0-based) of the frame the next step() plays. */
  std::size_t position() const { return next; }
  void seek(std::size_t index);
  /** Provides the next frame's logged representations and runs the cycle; false at the end. */
  bool step();

  const LogReader& log() const { return reader; }
  const LogFrame& currentFrame() const { return current; }
  Cycle& cycle() { return *cycle_; }
  /** What the log provides to the cycle. */
  const std::vector<std::string>& fed() const { return fed_; }
  /** What the log would provide but no module reads, so it is left out. */
  const std::vector<std::string>& unread() const { return unread_; }

private:
  LogReader reader;
  std::unique_ptr<Cycle> cycle_;
  std::vector<std::string> fed_, unread_;
  std::size_t next = 0;
  LogFrame current;
};
} // namespace tessera
