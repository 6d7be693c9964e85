#include "Platform/Log/Expectations.h"
#include "Representations/Modeling/RobotPose.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <random>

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

TEST(Expectations, RoundTripAndFrameCheck)
{
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("tessera-expect-" + std::to_string(std::random_device{}()) + ".json");
  Blackboard blackboard;
  Expectations expectations({"RobotPose"}, 1e-4, "x.log");
  for(int f = 0; f < 3; ++f)
  {
    blackboard.provide<RobotPose>().pose = Pose2f(0.1f * f, 1.f, 0.f);
    expectations.add(f, blackboard);
  }
  expectations.save(file);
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
