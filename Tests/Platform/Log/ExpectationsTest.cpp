#include "Platform/Log/Expectations.h"
#include "Representations/Modeling/RobotPose.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

using namespace tessera;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(Expectations, DifferencesNameTheFieldAndHowMuch)
{
  const nlohmann::json expected = {{"pose", {{"rotation", 0.5}, {"translation", {1.0, 2.0}}}}, {"isValid", true}};
  nlohmann::json actual = expected;
  EXPECT_TRUE(compareJson(expected, actual, 1e-3, "RobotPose").empty());
  actual["pose"]["translation"][1] = 2.0005; // within tolerance
  EXPECT_TRUE(compareJson(expected, actual, 1e-3, "RobotPose").empty());
  actual["pose"]["translation"][1] = 2.25;
  actual["isValid"] = false;
  EXPECT_THAT(compareJson(expected, actual, 1e-3, "RobotPose"),
              ElementsAre("RobotPose.isValid: expected true, got false",
                          "RobotPose.pose.translation[1]: expected 2, got 2.25 (off by 0.25, tolerance 0.001)"));
}

TEST(Expectations, ShapeChangesAreDifferences)
{
  EXPECT_THAT(compareJson({{"a", {1, 2}}}, {{"a", {1}}}, 0, "X"), ElementsAre("X.a: expected 2 elements, got 1"));
  EXPECT_THAT(compareJson({{"a", 1}}, {{"b", 1}}, 0, "X"), ElementsAre("X.a: missing", "X.b: not expected"));
  EXPECT_THAT(compareJson({{"a", 1}}, {{"a", "1"}}, 0, "X"), ElementsAre("X.a: expected 1, got \"1\""));
}

namespace
{
/** Expectations of RobotPose in `frames` frames, frame f's rotation f * `step`, saved to a new file (returned). */
std::filesystem::path saveExpectations(int frames, float step, Blackboard& blackboard)
{
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("tessera-expect-" + std::to_string(std::random_device{}()) + ".json");
  Expectations expectations({"RobotPose"}, 1e-4, "x.log");
  for(int f = 0; f < frames; ++f)
  {
    blackboard.provide<RobotPose>().pose = Pose2f(step * f, 1.f, 0.f);
    expectations.add(f, blackboard);
  }
  expectations.save(file);
  return file;
}
} // namespace

TEST(Expectations, RoundTripAndFrameCheck)
{
  Blackboard blackboard;
  const std::filesystem::path file = saveExpectations(3, 0.1f, blackboard);
  const Expectations loaded = Expectations::load(file);
  std::filesystem::remove(file);
  EXPECT_EQ(loaded.frameCount(), 3u);
  EXPECT_TRUE(loaded.check(2, 2, blackboard).empty());
  blackboard.provide<RobotPose>().pose.rotation = 0.25f;
  const std::vector<std::string> differences = loaded.check(2, 2, blackboard);
  ASSERT_EQ(differences.size(), 1u);
  EXPECT_THAT(differences[0], HasSubstr("frame 2: RobotPose.pose.rotation: expected 0.200000003, got 0.25"));
  EXPECT_THAT(loaded.check(1, 2, blackboard)[0], HasSubstr("frame 2: the expectation is of frame 1"));
}

TEST(Expectations, ACheckedReplayReportsEachDifferenceAndPassesOrFails)
{
  Blackboard blackboard;
  const std::filesystem::path file = saveExpectations(2, 0.5f, blackboard);
  ExpectationCheck agreeing(file.string());
  std::ostringstream out;
  for(int f = 0; f < 2; ++f)
  {
    blackboard.provide<RobotPose>().pose = Pose2f(0.5f * f, 1.f, 0.f);
    agreeing.check(static_cast<std::size_t>(f), f, blackboard, out);
  }
  EXPECT_TRUE(agreeing.finish(2, out));
  EXPECT_EQ(out.str(), "PASSED: 2 frames against " + file.string() + ", 0 differences\n");

  // One frame off by 0.25 rad, and one frame fewer than expected: two differences.
  ExpectationCheck differing(file.string());
  std::ostringstream report;
  blackboard.provide<RobotPose>().pose = Pose2f(0.25f, 1.f, 0.f);
  differing.check(0, 0, blackboard, report);
  EXPECT_FALSE(differing.finish(1, report));
  std::filesystem::remove(file);
  EXPECT_EQ(report.str(), "DIFFERS frame 0: RobotPose.pose.rotation: expected 0, got 0.25 (off by 0.25, tolerance "
                          "0.0001)\nDIFFERS: replayed 1 frames, the expectations hold 2\nFAILED: 1 frames against " +
                              file.string() + ", 2 differences\n");
}
