#include "Platform/Log/LogFile.h"
#include "Libs/Mcap/Crc32.h"
#include "Platform/Log/Logger.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Perception/BackgroundTiles.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <random>

using namespace tessera;
using ::testing::HasSubstr;

namespace
{
class LogFileTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir = std::filesystem::temp_directory_path() / ("tessera-log-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  /** A blackboard with a few representations of every kind of field, changing with `frame`. */
  static void fill(Blackboard& blackboard, int frame)
  {
    blackboard.provide<FrameInfo>() = {0.033 * frame, frame};
    Image& image = blackboard.provide<Image>();
    image.resize(8, 4);
    for(std::size_t i = 0; i < image.yuyv.size(); ++i)
      image.yuyv[i] = static_cast<std::uint8_t>(i + frame);
    RobotPose& pose = blackboard.provide<RobotPose>();
    pose.pose = Pose2f(0.1f * frame, 1.f, -0.5f * frame);
    pose.isValid = frame % 2 == 0;
    BackgroundTiles& tiles = blackboard.provide<BackgroundTiles>();
    tiles.tiles.assign(static_cast<std::size_t>(frame % 3), VisibleTile{});
    tiles.isValid = true;
  }

  std::filesystem::path writeLog(int frames)
  {
    const std::filesystem::path file = dir / "test.log";
    const Config config = Config::fromRoot(dir);
    Logger logger({"FrameInfo", "Image", "RobotPose", "BackgroundTiles"}, config, file, {{"app", "test"}});
    Blackboard blackboard;
    for(int f = 0; f < frames; ++f)
    {
      fill(blackboard, f);
      logger.record(blackboard, f);
    }
    return file;
  }

  static std::vector<std::uint8_t> bytesOf(const std::filesystem::path& file)
  {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
  }

  std::filesystem::path dir;
};
} // namespace

TEST_F(LogFileTest, EveryLoggedRepresentationRoundTrips)
{
  const LogReader reader(writeLog(5));
  EXPECT_EQ(reader.frameCount(), 5u);
  EXPECT_TRUE(reader.damage().empty());
  EXPECT_EQ(reader.header().representations,
            (std::vector<std::string>{"FrameInfo", "Image", "RobotPose", "BackgroundTiles"}));
  EXPECT_EQ(reader.header().recordedWith["app"], "test");
  EXPECT_EQ(reader.header().settings["robot"], "Default");

  for(int f = 0; f < 5; ++f)
  {
    Blackboard expected, replayed;
    fill(expected, f);
    fill(replayed, 99); // different everywhere before the frame is applied
    const LogFrame frame = reader.frame(static_cast<std::size_t>(f));
    EXPECT_EQ(frame.frame, f);
    applyLogFrame(frame, reader.header().representations, replayed, "test.log");
    for(const std::string& name : reader.header().representations)
      EXPECT_EQ(replayed.entry(name).toJson(), expected.entry(name).toJson()) << name << " in frame " << f;
    EXPECT_EQ(replayed.get<Image>().yuyv, expected.get<Image>().yuyv);
  }
}

TEST_F(LogFileTest, ValueSizeAgreesWithTheEncoder)
{
  // The encoder knows how long each value it writes is; the size scanner must agree
  // for every MessagePack type nlohmann emits, including binary and large containers.
  std::mt19937 random(7);
  std::vector<nlohmann::json> values = {nullptr,
                                        true,
                                        false,
                                        0,
                                        127,
                                        128,
                                        -1,
                                        -33,
                                        65536,
                                        -70000,
                                        5000000000LL,
                                        1.5,
                                        std::string(31, 'a'),
                                        std::string(32, 'b'),
                                        std::string(300, 'c'),
                                        std::string(70000, 'd'),
                                        nlohmann::json::binary(std::vector<std::uint8_t>(10, 1)),
                                        nlohmann::json::binary(std::vector<std::uint8_t>(300, 2)),
                                        nlohmann::json::binary(std::vector<std::uint8_t>(70000, 3)),
                                        nlohmann::json::binary(std::vector<std::uint8_t>(4, 4), 42)};
  nlohmann::json big = nlohmann::json::array();
  for(int i = 0; i < 70000; ++i)
    big.push_back(static_cast<int>(random() % 1000) - 500);
  values.push_back(big);
  nlohmann::json map;
  for(int i = 0; i < 20; ++i)
    map["key" + std::to_string(i)] = {{"nested", values[static_cast<std::size_t>(i)]}, {"list", {1, 2.5, "x"}}};
  values.push_back(map);
  for(const nlohmann::json& value : values)
  {
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_msgpack(value);
    EXPECT_EQ(messagePackValueSize(bytes.data(), bytes.size()), bytes.size()) << value.dump().substr(0, 60);
    // Any shorter prefix is a truncated value.
    EXPECT_EQ(messagePackValueSize(bytes.data(), bytes.size() - 1), std::nullopt);
  }
}

TEST_F(LogFileTest, TruncatedLogKeepsTheWholeFramesBeforeTheCut)
{
  const std::filesystem::path file = writeLog(5);
  std::vector<std::uint8_t> bytes = bytesOf(file);
  const LogReader whole(file);
  bytes.resize(bytes.size() - 200); // the last frame is larger than 200 bytes: frame 4 is cut
  const LogReader cut(bytes, "cut.log");
  EXPECT_EQ(cut.frameCount(), 4u);
  EXPECT_THAT(cut.damage(), HasSubstr("cut.log: frame 4"));
  EXPECT_THAT(cut.damage(), HasSubstr("is truncated"));
  EXPECT_THAT(cut.damage(), HasSubstr("; 4 whole frames before it"));
  EXPECT_EQ(cut.frame(3).representations, whole.frame(3).representations);
  EXPECT_THROW(cut.frame(4), LogError);
}

TEST_F(LogFileTest, CorruptedFrameIsReportedAndEarlierFramesStayReadable)
{
  const std::filesystem::path file = writeLog(3);
  std::vector<std::uint8_t> bytes = bytesOf(file);
  const std::size_t headerAndTwoFrames = [&]
  {
    std::size_t position = *messagePackValueSize(bytes.data(), bytes.size());
    for(int i = 0; i < 2; ++i)
      position += *messagePackValueSize(bytes.data() + position, bytes.size() - position);
    return position;
  }();
  bytes[headerAndTwoFrames] = 0xc1; // the never-used MessagePack byte, where frame 2 begins
  const LogReader reader(bytes, "bad.log");
  EXPECT_EQ(reader.frameCount(), 2u);
  EXPECT_THAT(reader.damage(), HasSubstr("bad.log: frame 2"));
  EXPECT_THAT(reader.damage(), HasSubstr("corrupted"));
  EXPECT_NO_THROW(reader.frame(1));
}

TEST_F(LogFileTest, FrameOfTheWrongShapeIsCorrupted)
{
  const std::filesystem::path file = dir / "shape.log";
  {
    LogWriter writer(file, LogHeader{});
  }
  // A whole record (its head: [crc, bin 32 of 4 bytes]) whose frame is [1, 2, 3].
  const std::uint8_t payload[4] = {0x93, 0x01, 0x02, 0x03};
  const std::uint32_t crc = crc32(payload, 4);
  std::string record = {'\x92', '\xce'};
  for(int i = 3; i >= 0; --i)
    record += static_cast<char>(crc >> (8 * i));
  record += std::string("\xc6\x00\x00\x00\x04", 5) + std::string(reinterpret_cast<const char*>(payload), 4);
  std::ofstream(file, std::ios::binary | std::ios::app) << record;
  const LogReader reader(file);
  ASSERT_EQ(reader.frameCount(), 1u);
  try
  {
    reader.frame(0);
    FAIL() << "expected a LogError";
  }
  catch(const LogError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("shape.log: frame 0 (byte "));
    EXPECT_THAT(e.what(), HasSubstr(") is corrupted"));
  }
}

TEST_F(LogFileTest, NewerFormatVersionIsRefused)
{
  const std::filesystem::path file = dir / "future.log";
  {
    const auto header = nlohmann::json::to_msgpack(
        {{"format", "tessera-log"}, {"version", logFormatVersion + 1}, {"representations", nlohmann::json::array()}});
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(header.data()), static_cast<std::streamsize>(header.size()));
  }
  try
  {
    LogReader reader(file);
    FAIL() << "expected a LogError";
  }
  catch(const LogError& e)
  {
    EXPECT_THAT(e.what(),
                HasSubstr(file.string() + ": written in log format version 3, newer than this build reads (2)"));
  }
}

TEST_F(LogFileTest, NotALogIsRefused)
{
  EXPECT_THROW(LogReader(std::vector<std::uint8_t>{}, "empty.log"), LogError);
  EXPECT_THROW(LogReader(nlohmann::json::to_msgpack({{"format", "other"}}), "other.log"), LogError);
  EXPECT_THROW(LogReader(std::vector<std::uint8_t>{0xc1, 0, 0}, "garbage.log"), LogError);
  EXPECT_THROW(LogReader(dir / "missing.log"), LogError);
  // Found by Make/fuzz.sh: a header whose "format" is not a string.
  EXPECT_THROW(LogReader(nlohmann::json::to_msgpack({{"format", {1}}, {"version", 1}}), "fuzz.log"), LogError);
  EXPECT_THROW(LogReader(nlohmann::json::to_msgpack({{"format", "tessera-log"}, {"version", "1"}}), "v.log"), LogError);
}

TEST_F(LogFileTest, UnknownRepresentationIsAnError)
{
  LogFrame frame;
  frame.frame = 3;
  frame.representations["NoSuchThing"] = {{"x", 1}};
  Blackboard blackboard;
  try
  {
    applyLogFrame(frame, {"NoSuchThing"}, blackboard, "x.log");
    FAIL() << "expected a LogError";
  }
  catch(const LogError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("x.log: frame 3: unknown representation NoSuchThing"));
  }
}

TEST_F(LogFileTest, RepresentationThatDoesNotFitItsTypeIsAnError)
{
  LogFrame frame;
  frame.representations["Image"] = {{"width", 2}};
  Blackboard blackboard;
  blackboard.provide<Image>();
  EXPECT_THROW(applyLogFrame(frame, {"Image"}, blackboard, "x.log"), LogError);
}

TEST_F(LogFileTest, CutKeepsARangeOfFrames)
{
  const std::filesystem::path file = writeLog(6);
  EXPECT_EQ(cutLog(file, dir / "cut.log", 2, 4), 3u);
  const LogReader cut(dir / "cut.log");
  EXPECT_EQ(cut.frameCount(), 3u);
  EXPECT_EQ(cut.frame(0).frame, 2);
  EXPECT_EQ(cut.frame(2).frame, 4);
  EXPECT_EQ(cut.header().representations, LogReader(file).header().representations);
}

TEST_F(LogFileTest, LoggingWhatIsNotOnTheBlackboardNamesIt)
{
  Logger logger({"RobotPos"}, Config::fromRoot(dir), dir / "x.log");
  Blackboard blackboard;
  blackboard.provide<RobotPose>();
  try
  {
    logger.record(blackboard, 0);
    FAIL() << "expected a LogError";
  }
  catch(const LogError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("logs RobotPos, which is not on the blackboard (did you mean RobotPose?)"));
  }
}
