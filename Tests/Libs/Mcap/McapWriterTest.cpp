// The writer's bytes against the MCAP spec, counted by hand: the record layout, lengths,
// offsets and CRCs (an independent reader, @mcap/core, checks whole files in Tests/Tools).
#include "Libs/Mcap/McapWriter.h"
#include "Libs/Mcap/Crc32.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <unistd.h>

using namespace tessera;

namespace
{
std::string readAll(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint64_t le(const std::string& bytes, std::size_t at, int size)
{
  std::uint64_t v = 0;
  for(int i = size - 1; i >= 0; --i)
    v = (v << 8) | static_cast<std::uint8_t>(bytes.at(at + static_cast<std::size_t>(i)));
  return v;
}

std::uint32_t crcOf(const std::string& bytes, std::size_t from, std::size_t size)
{
  return crc32(reinterpret_cast<const std::uint8_t*>(bytes.data() + from), size);
}

struct Record
{
  int opcode;
  std::size_t offset;  // of the opcode
  std::size_t content; // offset of the content
  std::size_t length;  // of the content
};

/** The records of `bytes` from `from` to `to`, each checked to end inside that range. */
std::vector<Record> records(const std::string& bytes, std::size_t from, std::size_t to)
{
  std::vector<Record> result;
  for(std::size_t at = from; at < to;)
  {
    const Record r{static_cast<std::uint8_t>(bytes.at(at)), at, at + 9, le(bytes, at + 1, 8)};
    EXPECT_LE(r.content + r.length, to) << "record at " << at << " runs past its section";
    result.push_back(r);
    at = r.content + r.length;
  }
  return result;
}

std::vector<int> opcodes(const std::vector<Record>& rs)
{
  std::vector<int> o;
  for(const Record& r : rs)
    o.push_back(r.opcode);
  return o;
}

class McapWriterTest : public testing::Test
{
protected:
  std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("mcapWriterTest-" + std::to_string(getpid()) + ".mcap");
  void TearDown() override { std::filesystem::remove(file); }
};
} // namespace

TEST(Crc32, KnownCheckValueAndContinuation)
{
  const std::string digits = "123456789";
  const auto* data = reinterpret_cast<const std::uint8_t*>(digits.data());
  EXPECT_EQ(crc32(data, 9), 0xCBF43926u);
  EXPECT_EQ(crc32(data + 5, 4, crc32(data, 5)), 0xCBF43926u);
  EXPECT_EQ(crc32(data, 0), 0u);
}

TEST_F(McapWriterTest, EmptyFileIsHeaderDataEndStatisticsAndFooter)
{
  McapWriter(file).close();
  const std::string b = readAll(file);
  // magic 8 + Header (9 + 4 + 0 + 4 + 7) + Data End (9 + 4) + Statistics (9 + 46) + Summary Offset (9 + 17)
  // + Footer (9 + 20) + magic 8
  ASSERT_EQ(b.size(), 8u + 24 + 13 + 55 + 26 + 29 + 8);
  EXPECT_EQ(b.substr(0, 8), std::string("\x89MCAP0\r\n", 8));
  EXPECT_EQ(b.substr(b.size() - 8), std::string("\x89MCAP0\r\n", 8));
  EXPECT_EQ(b.substr(8, 9), std::string("\x01\x0F\0\0\0\0\0\0\0", 9));
  EXPECT_EQ(b.substr(17 + 4 + 4, 7), "tessera");
  EXPECT_EQ(opcodes(records(b, 8, b.size() - 8)), (std::vector<int>{0x01, 0x0F, 0x0B, 0x0E, 0x02}));
  EXPECT_EQ(le(b, 32 + 9, 4), crcOf(b, 0, 32)); // the data section's CRC: magic and Header
  const std::size_t footer = b.size() - 8 - 29;
  EXPECT_EQ(le(b, footer + 9, 8), 45u);   // summary start: the Statistics
  EXPECT_EQ(le(b, footer + 17, 8), 100u); // summary offset start
  EXPECT_EQ(le(b, footer + 25, 4), crcOf(b, 45, footer + 25 - 45));
  EXPECT_EQ(b[100 + 9], 0x0B); // the offset of the statistics group
  EXPECT_EQ(le(b, 100 + 10, 8), 45u);
  EXPECT_EQ(le(b, 100 + 18, 8), 55u);
}

TEST_F(McapWriterTest, OneMessageInAChunkWithItsIndexAndSummary)
{
  {
    McapWriter writer(file, "", 1 << 20);
    const std::uint16_t schema = writer.addSchema("S", "jsonschema", "{}");
    EXPECT_EQ(schema, 1);
    const std::uint16_t channel = writer.addChannel(schema, "/t", "json", {{"k", "v"}});
    EXPECT_EQ(channel, 0);
    writer.write(channel, 1000, "{}");
    EXPECT_EQ(writer.messageCount(), 1u);
    writer.close();
  }
  const std::string b = readAll(file);
  const std::vector<Record> top = records(b, 8, b.size() - 8);
  ASSERT_EQ(opcodes(top),
            (std::vector<int>{0x01, 0x06, 0x07, 0x0F, 0x03, 0x04, 0x0B, 0x08, 0x0E, 0x0E, 0x0E, 0x0E, 0x02}));
  // Schema: 2 + (4 + 1) + (4 + 10) + (4 + 2) = 27; Channel: 2 + 2 + (4 + 2) + (4 + 4) + (4 + 5 + 5) = 32;
  // Message: 2 + 4 + 8 + 8 + 2 = 24.
  const Record& chunk = top[1];
  EXPECT_EQ(chunk.offset, 32u);
  const std::size_t recordsAt = chunk.content + 8 + 8 + 8 + 4 + 4 + 8;
  const std::size_t size = (9 + 27) + (9 + 32) + (9 + 24);
  EXPECT_EQ(chunk.length, 40u + size);
  EXPECT_EQ(le(b, chunk.content, 8), 1000u);     // message start time
  EXPECT_EQ(le(b, chunk.content + 8, 8), 1000u); // message end time
  EXPECT_EQ(le(b, chunk.content + 16, 8), size); // uncompressed size
  EXPECT_EQ(le(b, chunk.content + 24, 4), crcOf(b, recordsAt, size));
  EXPECT_EQ(le(b, chunk.content + 28, 4), 0u); // compression "": none
  EXPECT_EQ(le(b, chunk.content + 32, 8), size);
  const std::vector<Record> inside = records(b, recordsAt, recordsAt + size);
  ASSERT_EQ(opcodes(inside), (std::vector<int>{0x03, 0x04, 0x05}));
  EXPECT_EQ(b.substr(inside[1].content + 4 + 4, 2), "/t");
  const Record& message = inside[2];
  EXPECT_EQ(le(b, message.content, 2), 0u);     // channel
  EXPECT_EQ(le(b, message.content + 2, 4), 0u); // sequence
  EXPECT_EQ(le(b, message.content + 6, 8), 1000u);
  EXPECT_EQ(le(b, message.content + 14, 8), 1000u);
  EXPECT_EQ(b.substr(message.content + 22, 2), "{}");

  // The Message Index: channel 0, one (time, offset in the chunk's records) pair.
  const Record& messageIndex = top[2];
  ASSERT_EQ(messageIndex.length, 2u + 4 + 16);
  EXPECT_EQ(le(b, messageIndex.content + 2, 4), 16u);
  EXPECT_EQ(le(b, messageIndex.content + 6, 8), 1000u);
  EXPECT_EQ(le(b, messageIndex.content + 14, 8), message.offset - recordsAt);
  EXPECT_EQ(le(b, top[3].content, 4), crcOf(b, 0, top[3].offset));

  // The Chunk Index points at the chunk and its message index.
  const Record& chunkIndex = top[7];
  EXPECT_EQ(le(b, chunkIndex.content + 16, 8), chunk.offset);
  EXPECT_EQ(le(b, chunkIndex.content + 24, 8), 9 + chunk.length);
  EXPECT_EQ(le(b, chunkIndex.content + 32, 4), 10u); // one (channel, offset) entry
  EXPECT_EQ(le(b, chunkIndex.content + 38, 8), messageIndex.offset);
  EXPECT_EQ(le(b, chunkIndex.content + 46, 8), 9 + messageIndex.length);
  // Statistics: 1 message, 1 schema, 1 channel, 1 chunk.
  const Record& statistics = top[6];
  EXPECT_EQ(le(b, statistics.content, 8), 1u);
  EXPECT_EQ(le(b, statistics.content + 8, 2), 1u);
  EXPECT_EQ(le(b, statistics.content + 10, 4), 1u);
  EXPECT_EQ(le(b, statistics.content + 22, 4), 1u);
  // The summary repeats the Schema record byte for byte.
  EXPECT_EQ(b.substr(top[4].offset, 9 + 27), b.substr(inside[0].offset, 9 + 27));
}

TEST_F(McapWriterTest, AFullChunkIsClosedAndTheNextOpened)
{
  {
    McapWriter writer(file, "", 1);
    const std::uint16_t channel = writer.addChannel(0, "/a", "json");
    for(std::uint64_t t : {30u, 10u, 20u})
      writer.write(channel, t, "1");
  }
  const std::string b = readAll(file);
  const std::vector<Record> top = records(b, 8, b.size() - 8);
  int chunks = 0, chunkIndexes = 0;
  for(const Record& r : top)
  {
    chunks += r.opcode == 0x06;
    chunkIndexes += r.opcode == 0x08;
  }
  EXPECT_EQ(chunks, 3);
  EXPECT_EQ(chunkIndexes, 3);
  for(const Record& r : top)
    if(r.opcode == 0x0B)
    {
      EXPECT_EQ(le(b, r.content + 22, 4), 3u);  // chunks
      EXPECT_EQ(le(b, r.content + 26, 8), 10u); // first message time
      EXPECT_EQ(le(b, r.content + 34, 8), 30u); // last
    }
}

TEST_F(McapWriterTest, AMessageOnAnUnknownChannelIsAnError)
{
  McapWriter writer(file);
  EXPECT_THROW(writer.write(0, 0, "x"), McapError);
  EXPECT_THROW(writer.addChannel(3, "/x", "json"), McapError);
}
