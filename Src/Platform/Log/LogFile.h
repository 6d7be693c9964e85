// The Tessera log format, written and read here and nowhere else.
//
// A log file is a plain sequence of MessagePack values, readable by any MessagePack
// library as a stream:
//   1. the header, a map:
//        {"format": "tessera-log", "version": 2,
//         "representations": [names logged],
//         "settings": {"robot": ..., "location": ..., "scenario": ..., "replayScenario": ...},
//         "recordedWith": {...free-form: app, scene, seed...}}
//   2. then one record a frame (version 2): the array [crc, payload], where payload is a
//      binary (bin 32) holding the frame as MessagePack and crc its CRC-32 (uint 32), so
//      that the record's 11-byte head says how long it is and a reader can index a log
//      by seeking from head to head:
//        {"frame": <integer>, "representations": {<name>: <value>, ...}}
//      Each value is the representation as its JSON serialization says, encoded as
//      MessagePack; a camera image's pixels (an object with "width", "height" and the
//      binary "yuyv") are stored compressed, as MessagePack ext type 1 holding the blob
//      of ImageCompression.h. Version 1 logs wrote the frame map itself, pixels raw; they
//      are still read.
// Reading never trusts the file: a truncated or corrupted frame, a newer version or an
// unknown representation is an error naming the file, the frame, its byte offset and what
// is wrong, and the frames before it stay readable. The reader keeps the index (an offset
// a frame) and reads one frame at a time, so its memory does not grow with the log.
#pragma once

#include "Platform/Log/ImageCompression.h"
#include "Platform/Log/LogError.h"
#include "Platform/Log/MessagePackScan.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
constexpr int logFormatVersion = 2;
constexpr const char* logFormatName = "tessera-log";
/** The MessagePack ext type of a compressed image's pixels. */
constexpr std::uint8_t compressedImageType = 1;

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

class LogWriter
{
public:
  /**
   * Creates (truncates) `file` and writes the header, always in the current version.
   * Images are compressed at zstd `compressionLevel` (0: stored raw; so are all where this
   * build has no zstd).
   */
  LogWriter(const std::filesystem::path& file, const LogHeader& header,
            int compressionLevel = defaultImageCompressionLevel);

  void write(const LogFrame& frame);
  std::int64_t framesWritten() const { return frames; }
  const std::filesystem::path& path() const { return file_; }

private:
  std::filesystem::path file_;
  std::ofstream stream;
  std::unique_ptr<ImageCompressor> compressor; // null: images raw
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
  LogReader(const std::vector<std::uint8_t>& bytes, std::string name);

  const LogHeader& header() const { return header_; }
  std::size_t frameCount() const { return records.size(); }
  /** Empty if the whole file was readable; otherwise file, frame and what. */
  const std::string& damage() const { return damage_; }
  /** The size of the file in bytes. */
  std::uint64_t fileSize() const { return size; }

  /**
   * Frame `index` (0-based position in the file, not its frame number), its images
   * decompressed. Throws LogError naming the file, the frame and its offset. Reads the file:
   * one reader serves one thread.
   */
  LogFrame frame(std::size_t index) const;

private:
  struct Record
  {
    std::uint64_t begin = 0, size = 0; // of the frame's MessagePack
    std::uint32_t crc = 0;             // version 2
  };

  void readHeader();
  void index();
  void indexVersion1(std::uint64_t position);
  /** `count` bytes from `offset`, or fewer at the end of the file. */
  std::vector<std::uint8_t> read(std::uint64_t offset, std::uint64_t count) const;
  std::string where(std::size_t frame, std::uint64_t offset) const;

  std::string name;
  mutable std::unique_ptr<std::istream> stream;
  std::uint64_t size = 0;
  LogHeader header_;
  std::uint64_t headerSize = 0;
  std::vector<Record> records;
  std::string damage_;
};

/**
 * Throws LogError if `output` is `input` (the same file, also through a symbolic or hard
 * link): a tool that writes a log must not truncate the one it reads.
 */
void refuseToOverwrite(const std::filesystem::path& input, const std::filesystem::path& output);

/**
 * Writes frames [first, last] of `input` to `output` with the same header, in the current
 * version (so `cut LOG OUT 0 N` also converts an old log), images compressed at
 * `compressionLevel`. Returns how many.
 */
std::size_t cutLog(const std::filesystem::path& input, const std::filesystem::path& output, std::size_t first,
                   std::size_t last, int compressionLevel = defaultImageCompressionLevel);
} // namespace tessera
