// Writes MCAP files (https://mcap.dev/spec, major version 0): schemas, channels and
// messages as bytes; what the bytes mean (JSON, a JSON schema) is the caller's business.
// The file is laid out as indexed readers (Foxglove, Lichtblick, @mcap/core) want it:
//   magic, Header, Chunks (uncompressed, each followed by its channels' Message Index
//   records), Data End (with the data section's CRC), the Summary (every Schema and
//   Channel again, Statistics, a Chunk Index per chunk), a Summary Offset per group of
//   the summary, Footer (with the summary's CRC), magic.
// Schema and Channel records are written into the chunk that is open when they are added,
// so a reader streaming through the file meets each before the messages that use it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tessera
{
class McapError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/** The record types of the MCAP spec (the first byte of each record). */
enum class McapOpcode : std::uint8_t
{
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  messageIndex = 0x07,
  chunkIndex = 0x08,
  statistics = 0x0B,
  summaryOffset = 0x0E,
  dataEnd = 0x0F
};

/** The eight bytes an MCAP file begins and ends with: 0x89 "MCAP" '0' "\r\n". */
inline constexpr std::string_view mcapMagic{"\x89MCAP0\r\n", 8};

class McapWriter
{
public:
  /**
   * Creates (truncates) `file` and writes the magic and the Header. A chunk is closed once
   * its records reach `chunkSize` bytes; `profile` is the spec's profile ("" for none).
   */
  explicit McapWriter(const std::filesystem::path& file, const std::string& profile = "",
                      std::size_t chunkSize = 1 << 20);
  /** Finishes the file if close() was not called (errors then go unreported). */
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /** A schema (ids count from 1); `encoding` e.g. "jsonschema", `data` its text. */
  std::uint16_t addSchema(const std::string& name, const std::string& encoding, std::string_view data);
  /** A channel on `schema` (0: no schema); `messageEncoding` e.g. "json". Ids count from 0. */
  std::uint16_t addChannel(std::uint16_t schema, const std::string& topic, const std::string& messageEncoding,
                           const std::map<std::string, std::string>& metadata = {});
  /** A message on `channel` at `logTime` (ns; also its publish time). */
  void write(std::uint16_t channel, std::uint64_t logTime, std::string_view data);
  /** Writes the last chunk, the summary and the footer; throws McapError if the file cannot be written. */
  void close();

  std::uint64_t messageCount() const { return messages; }

private:
  struct ChunkIndex
  {
    std::uint64_t start = 0, end = 0, offset = 0, length = 0, uncompressedSize = 0, messageIndexLength = 0;
    std::map<std::uint16_t, std::uint64_t> messageIndexOffsets;
  };

  void emit(const std::string& bytes); // to the file, counting position and data section CRC
  void flushChunk();

  std::filesystem::path file_;
  std::ofstream stream;
  std::size_t chunkSize;
  bool closed = false;
  std::uint64_t position = 0;
  std::uint32_t crc = 0; // of the data section, then of the summary
  std::vector<std::string> schemaRecords, channelRecords;
  std::map<std::uint16_t, std::uint32_t> sequences;     // next sequence number a channel
  std::map<std::uint16_t, std::uint64_t> channelCounts; // messages a channel
  std::uint64_t messages = 0, firstTime = 0, lastTime = 0;
  // The open chunk: its records, its time range and where each channel's messages are in it.
  std::string chunk;
  std::uint64_t chunkStart = 0, chunkEnd = 0;
  bool chunkHasMessages = false;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunkMessages;
  std::vector<ChunkIndex> chunks;
};
} // namespace tessera
