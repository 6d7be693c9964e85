// The table of true poses on hand-made tables: columns by name with others ignored, the
// image table's options, the pose between rows interpolated as worked out by hand (heading
// the shorter way round), frames outside the table or in a gap without a pose, and malformed
// tables named by line and column.
#include "Platform/Import/PoseTable.h"

#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <sstream>

namespace tessera
{
namespace
{
std::vector<TimedPose> parse(const std::string& text, const ImageTableOptions& options = {})
{
  std::istringstream stream(text);
  return parsePoseTable(stream, "truth.csv", options);
}

std::string errorOf(const std::string& text)
{
  try
  {
    parse(text);
  }
  catch(const ImportError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(PoseTable, ReadsTheNamedColumnsInAnyOrderAndIgnoresOthers)
{
  const auto rows = parse("# motion capture\nmarker,heading,y,time,x\nnao,90,0.5,10.0,-1\nnao,180,1,10.5,-2\n",
                          ImageTableOptions{true, false, false, 0.0});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].line, 3);
  EXPECT_DOUBLE_EQ(rows[0].time, 10.0);
  EXPECT_FLOAT_EQ(rows[0].pose.translation.x(), -1.f);
  EXPECT_FLOAT_EQ(rows[0].pose.translation.y(), 0.5f);
  EXPECT_FLOAT_EQ(rows[0].pose.rotation, pi / 2.f); // degrees
  // Flipped at x: (-2, 1) becomes (2, 1), the heading pi - pi = 0.
  const auto flipped = parse("time,x,y,heading\n0,-2,1,3.14159265\n", ImageTableOptions{false, true, false, 0.0});
  EXPECT_FLOAT_EQ(flipped[0].pose.translation.x(), 2.f);
  EXPECT_NEAR(flipped[0].pose.rotation, 0.f, 1e-6f);
}

TEST(PoseTable, PosesBetweenRowsAreInterpolatedTheShorterWayRound)
{
  // From (0, 0) heading 170 deg to (1, -2) heading -170 deg in 0.1 s: at 0.025 s a quarter of
  // the way, (0.25, -0.5), and the heading a quarter of the 20 deg through 180: 175 deg.
  const auto table = parse("time,x,y,heading\n1.0,0,0,2.967059728\n1.1,1,-2,-2.967059728\n");
  const std::optional<Pose2f> between = poseAt(table, 1.025, 0.2);
  ASSERT_TRUE(between);
  EXPECT_NEAR(between->translation.x(), 0.25f, 1e-5f);
  EXPECT_NEAR(between->translation.y(), -0.5f, 1e-5f);
  EXPECT_NEAR(radToDeg(between->rotation), 175.f, 1e-3f);
  // On a row: that row's pose; outside the table or across a gap longer than allowed: none.
  EXPECT_FLOAT_EQ(poseAt(table, 1.1, 0.2)->translation.x(), 1.f);
  EXPECT_FALSE(poseAt(table, 0.99, 0.2));
  EXPECT_FALSE(poseAt(table, 1.11, 0.2));
  EXPECT_FALSE(poseAt(table, 1.05, 0.05));
}

TEST(PoseTable, MalformedTablesAreErrorsNamingTheLineAndColumn)
{
  EXPECT_EQ(errorOf("time,x,heading\n0,1,2\n"),
            "truth.csv:1: the header has no column 'y' (a pose table needs time, x, y and heading; other columns "
            "are ignored)");
  EXPECT_EQ(errorOf("time,x,y,heading\n0,1,2,0\n0.5,1,abc,0\n"), "truth.csv:3: column 'y' (3): 'abc' is not a number");
  EXPECT_EQ(errorOf("time,x,y,heading\n2,0,0,0\n1,0,0,0\n"),
            "truth.csv:3: column 'time' (1): 1 s is before line 2's; the rows must be in time order");
  EXPECT_EQ(errorOf("time,x,y,heading\n0,0,0\n"), "truth.csv:2: 3 fields, but the header names 4 columns");
  EXPECT_EQ(errorOf("time,x,y,time,heading\n"), "truth.csv:1: column 'time' is named twice (columns 1 and 4)");
  EXPECT_EQ(errorOf("time,x,y,heading\n"), "truth.csv: the header is followed by no pose");
  EXPECT_EQ(errorOf("# nothing\n"), "truth.csv: no header line (a pose table needs the columns time, x, y, heading)");
}
} // namespace tessera
