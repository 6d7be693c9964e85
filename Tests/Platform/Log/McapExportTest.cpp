// A log into MCAP: which messages on which topics, at which times, in which form.
#include "Platform/Log/McapExport.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <unistd.h>

using namespace tessera;

namespace
{
class McapExportTest : public ::testing::Test
{
protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mcapExport-" + std::to_string(getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }

  /** Two frames: at 0.5 s a RobotPose and a 2 x 1 image, at 1.25 s a SideConfidence. */
  LogReader twoFrames()
  {
    LogHeader header;
    header.representations = {"FrameInfo", "RobotPose", "Image", "SideConfidence"};
    LogWriter writer(dir / "two.log", header);
    const nlohmann::json pose = {{"pose", {{"rotation", 0.5}, {"translation", {1.0, 2.0}}}}, {"isValid", true}};
    const nlohmann::json image = {{"camera", "upper"},
                                  {"width", 2},
                                  {"height", 1},
                                  {"timestamp", 0.5},
                                  {"yuyv", nlohmann::json::binary({'f', 'o', 'o', 'b'})}};
    writer.write({0, {{"FrameInfo", {{"time", 0.5}, {"frame", 0}}}, {"RobotPose", pose}, {"Image", image}}});
    writer.write({1, {{"FrameInfo", {{"time", 1.25}, {"frame", 1}}}, {"SideConfidence", {{"confidence", 0.75}}}}});
    return LogReader(dir / "two.log");
  }

  static std::string bytesOf(const std::filesystem::path& file)
  {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
};
} // namespace

TEST_F(McapExportTest, EveryRepresentationAMessageAndThePoseAlsoForFoxglove)
{
  const LogReader log = twoFrames();
  // Frame 0: FrameInfo, RobotPose (+ its PoseInFrame), Image; frame 1: FrameInfo, SideConfidence.
  EXPECT_EQ(exportLog(log, dir / "two.mcap"), 4u + 2u);
  const std::string bytes = bytesOf(dir / "two.mcap");
  for(const char* topic : {"/FrameInfo", "/RobotPose", "/RobotPose/pose", "/Image", "/SideConfidence"})
    EXPECT_NE(bytes.find(topic), std::string::npos) << topic;
  // The image as Foxglove's RawImage, its pixels "foob" in base64; the pose in the frame "field".
  EXPECT_NE(bytes.find(R"("data":"Zm9vYg==","encoding":"yuyv","frame_id":"upper","height":1,"step":4)"),
            std::string::npos);
  EXPECT_NE(bytes.find(R"("frame_id":"field","pose":{"orientation":{"w":0.968912,"x":0.0,"y":0.0,"z":0.247404})"),
            std::string::npos); // cos 0.25, sin 0.25
  EXPECT_NE(bytes.find(R"({"confidence":0.75})"), std::string::npos);
}

TEST_F(McapExportTest, AnEncoderTurnsImagesIntoCompressedImages)
{
  const LogReader log = twoFrames();
  McapWriter writer(dir / "encoded.mcap");
  foxglove::JsonMcap out(writer);
  std::vector<std::uint64_t> times;
  const McapImageEncoder encoder = [&](std::uint64_t ns, const Image& image)
  {
    times.push_back(ns);
    EXPECT_EQ(image.width, 2);
    return foxglove::compressedImage(ns, "upper", "png", image.yuyv);
  };
  EXPECT_EQ(exportLog(log, out, {"/team2-1", "team2/field"}, encoder), 6u);
  writer.close();
  EXPECT_EQ(times, std::vector<std::uint64_t>{500000000u});
  const std::string bytes = bytesOf(dir / "encoded.mcap");
  EXPECT_NE(bytes.find("/team2-1/Image"), std::string::npos);
  EXPECT_NE(bytes.find("foxglove.CompressedImage"), std::string::npos);
  EXPECT_EQ(bytes.find("foxglove.RawImage"), std::string::npos);
  EXPECT_NE(bytes.find(R"("frame_id":"team2/field")"), std::string::npos);
}
