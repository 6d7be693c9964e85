#include "Libs/Mcap/McapWriter.h"

#include "Libs/Mcap/Crc32.h"

#include <algorithm>

namespace tessera
{
namespace
{
/** Record fields as the spec lays them out: little-endian integers, strings and byte runs prefixed by their length. */
struct Fields
{
  std::string bytes;

  template <typename T> Fields& integer(T value)
  {
    for(std::size_t i = 0; i < sizeof(T); ++i)
      bytes.push_back(static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xFFu));
    return *this;
  }
  Fields& u8(std::uint8_t v) { return integer(v); }
  Fields& u16(std::uint16_t v) { return integer(v); }
  Fields& u32(std::uint32_t v) { return integer(v); }
  Fields& u64(std::uint64_t v) { return integer(v); }
  /** A string or a Schema's data: uint32 length, then the bytes. */
  Fields& text(std::string_view s)
  {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes.append(s);
    return *this;
  }
  /** A map or an array: uint32 length in bytes, then the encoded entries. */
  Fields& group(const Fields& entries) { return text(entries.bytes); }
};

std::string record(McapOpcode opcode, const Fields& content)
{
  Fields r;
  r.u8(static_cast<std::uint8_t>(opcode)).u64(content.bytes.size());
  return r.bytes + content.bytes;
}

std::uint32_t crcOf(const std::string& bytes, std::uint32_t previous = 0)
{
  return crc32(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), previous);
}
} // namespace

McapWriter::McapWriter(const std::filesystem::path& file, const std::string& profile, std::size_t chunkSize)
    : file_(file), stream(file, std::ios::binary | std::ios::trunc), chunkSize(chunkSize)
{
  if(!stream)
    throw McapError(file.string() + ": cannot be created");
  emit(std::string(mcapMagic));
  emit(record(McapOpcode::header, Fields().text(profile).text("tessera")));
}

McapWriter::~McapWriter()
{
  try
  {
    close();
  }
  catch(const std::exception&)
  {
    // Destructors do not throw; who needs to know calls close().
  }
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding, std::string_view data)
{
  if(schemaRecords.size() >= 0xFFFFu)
    throw McapError(file_.string() + ": too many schemas");
  const auto id = static_cast<std::uint16_t>(schemaRecords.size() + 1);
  schemaRecords.push_back(record(McapOpcode::schema, Fields().u16(id).text(name).text(encoding).text(data)));
  chunk += schemaRecords.back();
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema, const std::string& topic, const std::string& messageEncoding,
                                     const std::map<std::string, std::string>& metadata)
{
  if(schema > schemaRecords.size())
    throw McapError(file_.string() + ": channel " + topic + " names schema " + std::to_string(schema) +
                    ", which was not added");
  if(channelRecords.size() >= 0xFFFFu)
    throw McapError(file_.string() + ": too many channels");
  const auto id = static_cast<std::uint16_t>(channelRecords.size());
  Fields entries;
  for(const auto& [key, value] : metadata)
    entries.text(key).text(value);
  channelRecords.push_back(
      record(McapOpcode::channel, Fields().u16(id).u16(schema).text(topic).text(messageEncoding).group(entries)));
  chunk += channelRecords.back();
  channelCounts[id] = 0;
  return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t logTime, std::string_view data)
{
  if(channel >= channelRecords.size())
    throw McapError(file_.string() + ": message on channel " + std::to_string(channel) + ", which was not added");
  chunkMessages[channel].emplace_back(logTime, chunk.size());
  Fields content;
  content.u16(channel).u32(sequences[channel]++).u64(logTime).u64(logTime);
  content.bytes.append(data);
  chunk += record(McapOpcode::message, content);
  chunkStart = chunkHasMessages ? std::min(chunkStart, logTime) : logTime;
  chunkEnd = chunkHasMessages ? std::max(chunkEnd, logTime) : logTime;
  firstTime = messages > 0 ? std::min(firstTime, logTime) : logTime;
  lastTime = messages > 0 ? std::max(lastTime, logTime) : logTime;
  chunkHasMessages = true;
  ++messages;
  ++channelCounts[channel];
  if(chunk.size() >= chunkSize)
    flushChunk();
}

void McapWriter::emit(const std::string& bytes)
{
  stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  position += bytes.size();
  crc = crcOf(bytes, crc);
}

void McapWriter::flushChunk()
{
  if(chunk.empty())
    return;
  ChunkIndex index;
  index.start = chunkStart;
  index.end = chunkEnd;
  index.offset = position;
  index.uncompressedSize = chunk.size();
  Fields content;
  content.u64(chunkStart).u64(chunkEnd).u64(chunk.size()).u32(crcOf(chunk)).text("").u64(chunk.size());
  content.bytes += chunk;
  const std::string chunkRecord = record(McapOpcode::chunk, content);
  index.length = chunkRecord.size();
  emit(chunkRecord);
  const std::uint64_t indexesStart = position;
  for(const auto& [channel, entries] : chunkMessages)
  {
    Fields array;
    for(const auto& [time, offset] : entries)
      array.u64(time).u64(offset);
    index.messageIndexOffsets[channel] = position;
    emit(record(McapOpcode::messageIndex, Fields().u16(channel).group(array)));
  }
  index.messageIndexLength = position - indexesStart;
  chunks.push_back(index);
  chunk.clear();
  chunkMessages.clear();
  chunkHasMessages = false;
  chunkStart = chunkEnd = 0;
}

void McapWriter::close()
{
  if(closed)
    return;
  closed = true;
  flushChunk();
  emit(record(McapOpcode::dataEnd, Fields().u32(crc)));

  // The summary: one group of records each, every group found through its Summary Offset.
  crc = 0;
  const std::uint64_t summaryStart = position;
  std::vector<std::pair<McapOpcode, std::pair<std::uint64_t, std::uint64_t>>> groups; // opcode, (start, length)
  const auto writeGroup = [&](McapOpcode opcode, const std::vector<std::string>& records)
  {
    if(records.empty())
      return;
    const std::uint64_t start = position;
    for(const std::string& r : records)
      emit(r);
    groups.push_back({opcode, {start, position - start}});
  };
  writeGroup(McapOpcode::schema, schemaRecords);
  writeGroup(McapOpcode::channel, channelRecords);
  Fields counts;
  for(const auto& [channel, count] : channelCounts)
    counts.u16(channel).u64(count);
  Fields statistics;
  statistics.u64(messages).u16(static_cast<std::uint16_t>(schemaRecords.size()));
  statistics.u32(static_cast<std::uint32_t>(channelRecords.size())).u32(0).u32(0);
  statistics.u32(static_cast<std::uint32_t>(chunks.size())).u64(firstTime).u64(lastTime).group(counts);
  writeGroup(McapOpcode::statistics, {record(McapOpcode::statistics, statistics)});
  std::vector<std::string> chunkIndexes;
  for(const ChunkIndex& c : chunks)
  {
    Fields offsets;
    for(const auto& [channel, offset] : c.messageIndexOffsets)
      offsets.u16(channel).u64(offset);
    Fields content;
    content.u64(c.start).u64(c.end).u64(c.offset).u64(c.length).group(offsets).u64(c.messageIndexLength).text("");
    content.u64(c.uncompressedSize).u64(c.uncompressedSize);
    chunkIndexes.push_back(record(McapOpcode::chunkIndex, content));
  }
  writeGroup(McapOpcode::chunkIndex, chunkIndexes);

  const std::uint64_t summaryOffsetStart = position;
  for(const auto& [opcode, range] : groups)
    emit(record(McapOpcode::summaryOffset,
                Fields().u8(static_cast<std::uint8_t>(opcode)).u64(range.first).u64(range.second)));
  // The footer's CRC covers the summary, the summary offsets and the footer up to the CRC itself.
  Fields footer;
  footer.u64(summaryStart).u64(summaryOffsetStart);
  std::string footerRecord = record(McapOpcode::footer, footer.u32(0));
  footerRecord.resize(footerRecord.size() - 4);
  footerRecord += Fields().u32(crcOf(footerRecord, crc)).bytes;
  emit(footerRecord);
  emit(std::string(mcapMagic));
  stream.close();
  if(!stream)
    throw McapError(file_.string() + ": cannot be written");
}
} // namespace tessera
