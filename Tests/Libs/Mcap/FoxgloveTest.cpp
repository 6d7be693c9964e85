// Foxglove's JSON messages from our values, against numbers worked out by hand.
#include "Libs/Mcap/Foxglove.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <unistd.h>

using namespace tessera;

TEST(Foxglove, Base64OfTheRfc4648Vectors)
{
  const auto encode = [](const std::string& s)
  { return foxglove::base64(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()); };
  EXPECT_EQ(encode(""), "");
  EXPECT_EQ(encode("f"), "Zg==");
  EXPECT_EQ(encode("fo"), "Zm8=");
  EXPECT_EQ(encode("foo"), "Zm9v");
  EXPECT_EQ(encode("foobar"), "Zm9vYmFy");
  const std::vector<std::uint8_t> high = {0xFF, 0xFE, 0x00};
  EXPECT_EQ(foxglove::base64(high.data(), high.size()), "//4A");
}

TEST(Foxglove, TimesInSecondsAndNanoseconds)
{
  EXPECT_EQ(foxglove::nanoseconds(0.04), 40000000u);
  EXPECT_EQ(foxglove::nanoseconds(-1.0), 0u);
  EXPECT_EQ(foxglove::timestamp(61500000001u), (nlohmann::json{{"sec", 61}, {"nsec", 500000001}}));
}

TEST(Foxglove, APoseInThePlaneIsARotationAboutZ)
{
  const nlohmann::json m = foxglove::poseInFrame(2000000000u, "field", Pose2f(pi / 2.f, 1.5f, -2.f), 0.25f);
  EXPECT_EQ(m["frame_id"], "field");
  EXPECT_EQ(m["timestamp"]["sec"], 2);
  EXPECT_DOUBLE_EQ(m["pose"]["position"]["x"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(m["pose"]["position"]["y"].get<double>(), -2.0);
  EXPECT_DOUBLE_EQ(m["pose"]["position"]["z"].get<double>(), 0.25);
  // A quarter turn: (0, 0, sin 45°, cos 45°), to the micrometre.
  EXPECT_DOUBLE_EQ(m["pose"]["orientation"]["z"].get<double>(), 0.707107);
  EXPECT_DOUBLE_EQ(m["pose"]["orientation"]["w"].get<double>(), 0.707107);
  EXPECT_EQ(m["pose"]["orientation"]["x"], 0.0);
}

TEST(Foxglove, ALineListHoldsItsPointsInPairs)
{
  const nlohmann::json line = foxglove::lineList({{0.f, 0.f, 0.f}, {3.f, 0.f, 0.f}}, 0.05f, {1.f, 1.f, 1.f, 1.f});
  EXPECT_EQ(line["type"], 2); // LINE_LIST
  ASSERT_EQ(line["points"].size(), 2u);
  EXPECT_EQ(line["points"][1]["x"], 3.0);
}

TEST(Foxglove, EveryMessageTypeHasASchemaNamedAfterIt)
{
  for(const char* name :
      {"foxglove.PoseInFrame", "foxglove.RawImage", "foxglove.CompressedImage", "foxglove.Log", "foxglove.SceneUpdate"})
    EXPECT_EQ(foxglove::schema(name)["title"], name);
  EXPECT_THROW(foxglove::schema("foxglove.Nothing"), McapError);
  // The schema's fields are the message's.
  // (Held in variables: a range-for over a temporary's member would iterate freed memory.)
  const nlohmann::json schema = foxglove::schema("foxglove.Log"), log = foxglove::log(0, 2, "goal", "referee");
  nlohmann::json fields = nlohmann::json::array();
  for(const auto& item : schema["properties"].items())
    fields.push_back(item.key());
  nlohmann::json message = nlohmann::json::array();
  for(const auto& item : log.items())
    message.push_back(item.key());
  EXPECT_EQ(fields, message);
}

TEST(Foxglove, TopicsOfOneSchemaShareIt)
{
  const auto file = std::filesystem::temp_directory_path() / ("foxgloveTest-" + std::to_string(getpid()) + ".mcap");
  {
    McapWriter writer(file);
    foxglove::JsonMcap out(writer);
    out.write("/a", "foxglove.Log", 1, foxglove::log(1, 2, "x", "n"));
    out.write("/b", "foxglove.Log", 2, foxglove::log(2, 2, "y", "n"));
    out.write("/a", "foxglove.Log", 3, foxglove::log(3, 2, "z", "n"));
    EXPECT_EQ(writer.messageCount(), 3u);
  }
  std::ifstream in(file, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::filesystem::remove(file);
  // Two channels, one schema: its record (holding the name as its name and as its JSON's title) is in the chunk
  // and in the summary.
  std::size_t names = 0;
  for(std::size_t at = bytes.find("foxglove.Log"); at != std::string::npos; at = bytes.find("foxglove.Log", at + 1))
    ++names;
  EXPECT_EQ(names, 2u * 2u);
}
