// Version 2 of the log format: compressed images, the record heads the reader indexes by,
// checksums, old logs, header integers and outputs that must not overwrite their input.
#include "Libs/Mcap/Crc32.h"
#include "Platform/Log/LogFile.h"
#include "Platform/Log/Logger.h"
#include "Representations/Infrastructure/JointAngles.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <zstd.h>

using namespace tessera;
using ::testing::HasSubstr;

namespace
{
const std::filesystem::path fixtures = TESSERA_SOURCE_DIR "/Tests/Platform/Log/Fixtures";

class LogFormatTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir = std::filesystem::temp_directory_path() / ("tessera-format-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  /** A 64 x 48 image: a gradient with noise, so that it compresses, but not to nothing. */
  static nlohmann::json image(int frame)
  {
    std::mt19937 random(static_cast<unsigned>(frame));
    std::vector<std::uint8_t> yuyv(64 * 48 * 2);
    for(std::size_t i = 0; i < yuyv.size(); ++i)
      yuyv[i] = static_cast<std::uint8_t>((i % 128) / 2 + random() % 8);
    return {
        {"camera", "upper"}, {"width", 64}, {"height", 48}, {"timestamp", 0.0}, {"yuyv", nlohmann::json::binary(yuyv)}};
  }

  std::filesystem::path writeLog(int frames, const std::string& fileName = "v2.log")
  {
    const std::filesystem::path file = dir / fileName;
    LogHeader header;
    header.representations = {"Image", "FrameInfo"};
    LogWriter writer(file, header);
    for(int f = 0; f < frames; ++f)
      writer.write({f, {{"Image", image(f)}, {"FrameInfo", {{"time", f / 30.0}, {"frame", f}}}}});
    return file;
  }

  static std::vector<std::uint8_t> bytesOf(const std::filesystem::path& file)
  {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
  }

  /** Where frame `index`'s record begins: after the header and the records before it, by their heads. */
  static std::size_t recordOffset(const std::vector<std::uint8_t>& bytes, int index)
  {
    std::size_t position = *messagePackValueSize(bytes.data(), bytes.size());
    for(int i = 0; i < index; ++i)
      position += 11 + (std::size_t(bytes[position + 7]) << 24 | std::size_t(bytes[position + 8]) << 16 |
                        std::size_t(bytes[position + 9]) << 8 | bytes[position + 10]);
    return position;
  }

  std::filesystem::path dir;
};
} // namespace

TEST_F(LogFormatTest, AnImageIsStoredAsPlanesOfLeftDifferencesInOneZstdFrame)
{
  // 4 x 1 pixels, YUYV: Y 10 12 15 15, U 100 101, V 200 199. By hand: the Y plane's left
  // differences are 10 2 3 0, U's 100 1, V's 200 255 (199 - 200 modulo 256).
  ImageCompressor compressor(3);
  const std::vector<std::uint8_t> blob = compressor.compress({10, 100, 12, 200, 15, 101, 15, 199}, 4, 1);
  ASSERT_GT(blob.size(), 12u);
  EXPECT_EQ(std::string(blob.begin(), blob.begin() + 4), "TYZ1");
  EXPECT_EQ(blob[4], 4); // width, little-endian
  EXPECT_EQ(blob[8], 1); // height
  std::vector<std::uint8_t> planes(8);
  ASSERT_EQ(ZSTD_decompress(planes.data(), planes.size(), blob.data() + 12, blob.size() - 12), 8u);
  EXPECT_EQ(planes, (std::vector<std::uint8_t>{10, 2, 3, 0, 100, 1, 200, 255}));
  EXPECT_EQ(decompressImage(blob), (std::vector<std::uint8_t>{10, 100, 12, 200, 15, 101, 15, 199}));
}

TEST_F(LogFormatTest, ImagesComeBackBitIdenticalAndTheLogIsSmallerThanTheirPixels)
{
  const LogReader reader(writeLog(4));
  ASSERT_EQ(reader.frameCount(), 4u);
  EXPECT_TRUE(reader.damage().empty()) << reader.damage();
  EXPECT_EQ(reader.header().version, 2);
  for(int f = 0; f < 4; ++f)
  {
    const LogFrame frame = reader.frame(static_cast<std::size_t>(f));
    EXPECT_EQ(frame.frame, f);
    EXPECT_EQ(frame.representations["Image"], image(f)) << "frame " << f;
  }
  EXPECT_LT(reader.fileSize(), 4u * 64 * 48 * 2);
}

TEST_F(LogFormatTest, AFrameIsAnArrayOfItsChecksumAndItsMessagePack)
{
  // Any MessagePack reader reads a record: [crc32, binary]; the binary is the frame's map,
  // its image an ext value of type 1.
  const std::vector<std::uint8_t> bytes = bytesOf(writeLog(2));
  const std::size_t first = recordOffset(bytes, 0), second = recordOffset(bytes, 1);
  const nlohmann::json record =
      nlohmann::json::from_msgpack(bytes.begin() + static_cast<long>(first), bytes.begin() + static_cast<long>(second));
  ASSERT_TRUE(record.is_array());
  ASSERT_EQ(record.size(), 2u);
  const std::vector<std::uint8_t>& payload = record[1].get_binary();
  EXPECT_EQ(record[0].get<std::uint32_t>(), crc32(payload.data(), payload.size()));
  const nlohmann::json frame = nlohmann::json::from_msgpack(payload);
  EXPECT_EQ(frame["frame"], 0);
  EXPECT_EQ(frame["representations"]["Image"]["yuyv"].get_binary().subtype(), compressedImageType);
}

TEST_F(LogFormatTest, ATruncatedCompressedLogKeepsEveryWholeFrameBeforeTheCut)
{
  const std::vector<std::uint8_t> bytes = bytesOf(writeLog(5));
  const std::size_t last = recordOffset(bytes, 4);
  // Cut inside the last record's head, just after it and in the middle of its payload.
  for(const std::size_t cut : {last + 1, last + 11, (last + bytes.size()) / 2, bytes.size() - 1})
  {
    const LogReader reader(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + static_cast<long>(cut)), "cut.log");
    EXPECT_EQ(reader.frameCount(), 4u) << "cut at " << cut;
    EXPECT_THAT(reader.damage(), HasSubstr("cut.log: frame 4 (byte " + std::to_string(last) + ") is truncated"));
    EXPECT_THAT(reader.damage(), HasSubstr("4 whole frames before it"));
    EXPECT_EQ(reader.frame(3).representations["Image"], image(3));
  }
}

TEST_F(LogFormatTest, AFlippedBitInAFrameIsAnErrorNamingTheFrameAndItsOffset)
{
  std::vector<std::uint8_t> bytes = bytesOf(writeLog(3));
  const std::size_t second = recordOffset(bytes, 1);
  bytes[second + 40] ^= 0x10; // inside frame 1's payload
  const LogReader reader(bytes, "flipped.log");
  ASSERT_EQ(reader.frameCount(), 3u);
  EXPECT_NO_THROW(reader.frame(0));
  EXPECT_NO_THROW(reader.frame(2));
  try
  {
    reader.frame(1);
    FAIL() << "expected a LogError";
  }
  catch(const LogError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("flipped.log: frame 1 (byte " + std::to_string(second) + ") is corrupted"));
  }
}

TEST_F(LogFormatTest, ARecordHeadThatIsNoneIsCorruption)
{
  std::vector<std::uint8_t> bytes = bytesOf(writeLog(3));
  const std::size_t third = recordOffset(bytes, 2);
  bytes[third] = 0xc1;
  const LogReader reader(bytes, "bad.log");
  EXPECT_EQ(reader.frameCount(), 2u);
  EXPECT_THAT(reader.damage(), HasSubstr("bad.log: frame 2 (byte " + std::to_string(third) + ") is corrupted"));
}

TEST_F(LogFormatTest, AVersion1LogWrittenByTheOldCodeIsStillRead)
{
  // Fixtures/version1.log: frames 0 and 1 of Tests/Regression/Logs/labStanding.log, cut with
  // the logtool of log format version 1 (raw pixels, no record heads).
  const LogReader old(fixtures / "version1.log");
  EXPECT_EQ(old.header().version, 1);
  ASSERT_EQ(old.frameCount(), 2u);
  EXPECT_TRUE(old.damage().empty()) << old.damage();
  EXPECT_EQ(old.header().settings["robot"], "Regression");
  const LogFrame frame = old.frame(1);
  EXPECT_EQ(frame.frame, 1);
  EXPECT_DOUBLE_EQ(frame.representations["FrameInfo"]["time"].get<double>(), 0.04);
  EXPECT_EQ(frame.representations["Image"]["width"], 320);
  EXPECT_EQ(frame.representations["Image"]["yuyv"].get_binary().size(), 320u * 240 * 2);

  // Cut into the current version: the same frames, in fewer bytes.
  EXPECT_EQ(cutLog(fixtures / "version1.log", dir / "converted.log", 0, 1), 2u);
  const LogReader converted(dir / "converted.log");
  EXPECT_EQ(converted.header().version, logFormatVersion);
  EXPECT_EQ(converted.header().representations, old.header().representations);
  for(std::size_t i = 0; i < 2; ++i)
    EXPECT_EQ(converted.frame(i).representations, old.frame(i).representations) << "frame " << i;
  EXPECT_LT(converted.fileSize(), old.fileSize());
}

TEST_F(LogFormatTest, AHeaderVersionOf2To31IsRefusedNotWrappedIntoANegativeNumber)
{
  for(const nlohmann::json& version :
      {nlohmann::json(2147483648u), nlohmann::json(4294967297u), nlohmann::json(-1), nlohmann::json(0)})
  {
    const auto bytes = nlohmann::json::to_msgpack(
        {{"format", "tessera-log"}, {"version", version}, {"representations", nlohmann::json::array()}});
    try
    {
      LogReader reader(bytes, "v.log");
      FAIL() << "version " << version << " was accepted";
    }
    catch(const LogError& e)
    {
      EXPECT_THAT(e.what(), HasSubstr("v.log:"));
      EXPECT_THAT(e.what(), HasSubstr(version.dump()));
    }
  }
}

TEST_F(LogFormatTest, NaNJointAnglesInALogAreAnErrorNamingTheField)
{
  LogFrame frame;
  frame.frame = 7;
  frame.representations["JointAngles"] = {
      {"headYaw", 0.1}, {"headPitch", std::numeric_limits<double>::quiet_NaN()}, {"timestamp", 0.2}};
  // Through the file, as a log holds it: MessagePack keeps the NaN.
  {
    LogHeader header;
    header.representations = {"JointAngles"};
    LogWriter(dir / "nan.log", header).write(frame);
  }
  const LogFrame read = LogReader(dir / "nan.log").frame(0);
  Blackboard blackboard;
  blackboard.provide<JointAngles>();
  try
  {
    applyLogFrame(read, {"JointAngles"}, blackboard, "nan.log");
    FAIL() << "expected a LogError";
  }
  catch(const LogError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("nan.log: frame 7: JointAngles holds a NaN or infinity at headPitch"));
  }
}

TEST_F(LogFormatTest, ACutNeverOverwritesItsInputNotEvenThroughALink)
{
  const std::filesystem::path file = writeLog(4);
  const std::uintmax_t size = std::filesystem::file_size(file);
  std::filesystem::create_symlink(file, dir / "symlink.log");
  std::filesystem::create_hard_link(file, dir / "hardlink.log");
  for(const std::filesystem::path& output : {file, dir / "symlink.log", dir / "hardlink.log", dir / "./v2.log"})
  {
    try
    {
      cutLog(file, output, 0, 1);
      FAIL() << output << " was written";
    }
    catch(const LogError& e)
    {
      EXPECT_THAT(e.what(), HasSubstr("is the log being read"));
    }
    EXPECT_THROW(refuseToOverwrite(dir / "symlink.log", output), LogError);
  }
  EXPECT_EQ(std::filesystem::file_size(file), size);
  EXPECT_EQ(LogReader(file).frameCount(), 4u);
  EXPECT_NO_THROW(refuseToOverwrite(file, dir / "other.log"));
}

TEST_F(LogFormatTest, ImagesWithoutCompressionAreStoredRawAndReadTheSame)
{
  LogHeader header;
  header.representations = {"Image"};
  {
    LogWriter writer(dir / "raw.log", header, 0);
    writer.write({0, {{"Image", image(0)}}});
  }
  const LogReader reader(dir / "raw.log");
  EXPECT_EQ(reader.frame(0).representations["Image"], image(0));
  EXPECT_GT(reader.fileSize(), 64u * 48 * 2);
  EXPECT_THROW(LogWriter(dir / "bad.log", header, 20), LogError);
}
