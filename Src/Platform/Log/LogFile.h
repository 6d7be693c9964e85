// The Tessera log format, written and read here and nowhere else.
//
// A log file is a plain sequence of MessagePack values, readable by any MessagePack
// library as a stream:
//   1. the header, a map:
//        {"format": "tessera-log", "version": 1,
//         "representations": [names logged],
//         "settings": {"robot": ..., "location": ..., "scenario": ...},
//         "recordedWith": {...free-form: app, scene, seed...}}
//   2. then one map a frame:
//        {"frame": <integer>, "representations": {<name>: <value>, ...}}
//      where each value is the representation as its JSON serialization says, encoded
//      as MessagePack (images carry their pixels as one binary blob).
// Reading never trusts the file: a truncated or corrupted frame, a newer version or an
// unknown representation is an error naming the file, the frame and what is wrong, and
// the frames before it stay readable.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera
{
constexpr int logFormatVersion = 1;
constexpr const char* logFormatName = "tessera-log";

class LogError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct LogHeader
{
  int version = logFormatVersion;
  std::vector<std::string> representations;
  nlohmann::json settings = nlohmann::json::object();
  nlohmann::json recordedWith = nlohmann::json::object();
};

struct LogFrame
{
  std::int64_t frame = 0;
  nlohmann::json representations = nlohmann::json::object(); // name -> value
};

/**
 * The size in bytes of the MessagePack value that starts at data[0], or nullopt if the
 * value runs past `size` (a truncated value). Throws LogError on a byte that begins no
 * MessagePack value. Nesting deeper than `maxDepth` is treated as corruption.
 */
std::optional<std::size_t> messagePackValueSize(const std::uint8_t* data, std::size_t size, int maxDepth = 64);

class LogWriter
{
public:
  /** Creates (truncates) `file` and writes the header. */
  LogWriter(const std::filesystem::path& file, const LogHeader& header);

  void write(const LogFrame& frame);
  std::int64_t framesWritten() const { return frames; }
  const std::filesystem::path& path() const { return file_; }

private:
  std::filesystem::path file_;
  std::ofstream stream;
  std::int64_t frames = 0;
};

class LogReader
{
public:
  /**
   * Reads the header and indexes the frames. A damaged tail does not throw here: the
   * frames before it are indexed and `damage()` says what is wrong and where.
   */
  explicit LogReader(const std::filesystem::path& file);
  /** The same for a log in memory (fuzzing, tests); `name` is used in messages. */
  LogReader(std::vector<std::uint8_t> bytes, std::string name);

  const LogHeader& header() const { return header_; }
  std::size_t frameCount() const { return offsets.size(); }
  /** Empty if the whole file was readable; otherwise file, frame and what. */
  const std::string& damage() const { return damage_; }

  /** Frame `index` (0-based position in the file, not its frame number). Throws LogError. */
  LogFrame frame(std::size_t index) const;

private:
  void index();

  std::string name;
  std::vector<std::uint8_t> bytes;
  LogHeader header_;
  std::vector<std::pair<std::size_t, std::size_t>> offsets; // (begin, size) of each frame
  std::string damage_;
};

/** Writes frames [first, last] of `input` to `output` with the same header. Returns how many. */
std::size_t cutLog(const std::filesystem::path& input, const std::filesystem::path& output, std::size_t first,
                   std::size_t last);
} // namespace tessera
