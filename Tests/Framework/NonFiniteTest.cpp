#include "Framework/NonFinite.h"
#include "TestModules.h"

#include <gtest/gtest.h>
#include <limits>

using namespace tessera;

namespace
{
const double notANumber = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();
} // namespace

TEST(NonFinite, FiniteValuesHaveNoPath)
{
  EXPECT_EQ(nonFinitePath({{"a", 1}, {"b", {1.5, -2.0, 1e308}}, {"c", "NaN"}, {"d", nullptr}}), "");
  EXPECT_EQ(nonFinitePath(nlohmann::json::binary({0xff, 0xff, 0xf8, 0x7f})), ""); // a blob holds no numbers
}

TEST(NonFinite, ThePathLeadsFromTheOutsideIn)
{
  EXPECT_EQ(nonFinitePath({{"a", 1}, {"b", {1.5, notANumber}}}), "b[1]");
  EXPECT_EQ(nonFinitePath({{"pose", {{"rotation", -infinity}, {"translation", {0, 0}}}}}), "pose.rotation");
  EXPECT_EQ(nonFinitePath(nlohmann::json::array({{{"x", 1.0}}, {{"x", infinity}}})), "[1].x");
  EXPECT_EQ(nonFinitePath({{"m", {{1.0, 2.0}, {3.0, notANumber}}}}), "m[1][1]");
  EXPECT_EQ(nonFinitePath(notANumber), "(the value itself)");
}

TEST(NonFinite, TheBlackboardNamesTheRepresentation)
{
  Blackboard blackboard;
  blackboard.provide<SensorData>().reading = 2;
  EXPECT_EQ(nonFiniteOnBlackboard(blackboard), "");
  blackboard.provide<SensorData>().reading = notANumber;
  EXPECT_EQ(nonFiniteOnBlackboard(blackboard), "SensorData.reading");
}
