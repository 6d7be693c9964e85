// The background compass on rendered frames of Scenes/Lab2012.json (issue 5), through the
// evaluation compasseval runs (Evaluation/CompassEvaluation.h): the whole chain learns the
// ring at known poses (the field centre and four places round it, the body turning in 20
// degree steps, the head ahead and to both sides), then at 200 random poses with random head
// yaw its density is checked against the simulator's ground truth.
#include "Evaluation/CompassEvaluation.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace tessera
{
namespace
{
CompassEvaluation evaluate(const nlohmann::json& wall, const char* name)
{
  CompassEvaluationSetup setup;
  setup.scene = TESSERA_SOURCE_DIR "/Scenes/Lab2012.json";
  setup.configRoot = TESSERA_SOURCE_DIR "/Config";
  setup.location = "Default"; // the wall is the test's: the override, or Locations/Default's
  setup.wall = wall;
  const CompassEvaluation e = evaluateCompass(setup);
  std::printf("Lab2012, %s:\n%s", name, compassEvaluationText(e).c_str());
  EXPECT_EQ(e.learnedTiles, e.ringTiles) << name;
  // The grid of learning places of the 6 x 4 m field: the centre and (+-1.5, +-0.8) m.
  const std::vector<Eigen::Vector2f> grid = learningGrid(6.f, 4.f);
  EXPECT_EQ(grid.size(), 5u);
  EXPECT_FLOAT_EQ(grid[1].x(), -1.5f);
  EXPECT_FLOAT_EQ(grid[1].y(), 0.8f);
  return e;
}
} // namespace

TEST(BackgroundMatcherLab2012, FindsTheOrientationAndRejectsTheMirrorImage)
{
  // The virtual wall where the background is: Lab2012's panorama hangs on a sphere of 8 m
  // around the field centre, so the wall is a circle of 8 m. Then a tile shows the same
  // part of the background from wherever on the field it is seen.
  const CompassEvaluation e =
      evaluate(nlohmann::json::parse(
                   R"({"shape": "circle", "radius": 8.0, "tileWidth": 0.5, "rows": [{"bottom": 0.2, "top": 1.2}]})"),
               "wall on the backdrop (circle, 8 m)");
  EXPECT_GE(e.frames, 100);
  EXPECT_GE(e.truth.withinTen, 0.90);
  EXPECT_GE(e.truth.withinTwenty, e.truth.withinTen); // a wider window holds at least as many
  EXPECT_GE(e.truth.mirrorRejected, 0.99);
  EXPECT_GE(e.mirrored.mirrorRejected, 0.99);
  EXPECT_LE(e.truth.peakError.median, 10.0);
}

TEST(BackgroundMatcherLab2012, WallInFrontOfTheBackdropSuffersFromParallax)
{
  // The location's default wall, a rectangle 0.5 m beyond the carpet, stands 4 to 6 m in
  // front of the panorama: what a tile shows depends on where it is seen from, and a
  // model learned at a few places fits the others less well. Recorded, not a target:
  // the compass still beats chance by far.
  const CompassEvaluation e = evaluate(nullptr, "default wall (rectangle 0.5 m beyond the carpet)");
  EXPECT_GE(e.truth.withinTen, 0.30);
  EXPECT_GE(e.truth.mirrorRejected, 0.75);
}
TEST(BackgroundMatcherLab2012, AWallOfSeveralDepthsLearnsWhereTheBackdropStands)
{
  // A circle of 5 m, 3 m in front of the panorama's sphere of 8 m, that may stand at 1, 1.6
  // (8 m: where the photo is) or 2.4 times its distance: most columns learn to stand at 8 m,
  // where a tile shows the same background from everywhere (a column whose background looks
  // alike at every depth has no reason to move), and the compass gains what the wall on the
  // backdrop gives: the same circle without depths finds the orientation within 10 deg in
  // about 70 % of frames.
  const nlohmann::json circle = nlohmann::json::parse(R"({"shape": "circle", "radius": 5.0})");
  nlohmann::json depths = circle;
  depths["depthScales"] = {1.0, 1.6, 2.4};
  const CompassEvaluation e = evaluate(depths, "circle of 5 m, depths 5, 8 and 12 m");
  ASSERT_EQ(e.columnsAtDepth.size(), 3u);
  EXPECT_GT(e.columnsAtDepth[1], e.columnsAtDepth[0] + e.columnsAtDepth[2]);
  EXPECT_GE(e.truth.withinTen, 0.90);
  EXPECT_GE(e.truth.mirrorRejected, 0.99);
  EXPECT_GE(e.mirrored.mirrorRejected, 0.98); // 197 of 199 frames, as the wall of one depth's
  const CompassEvaluation fixed = evaluate(circle, "circle of 5 m, one depth");
  EXPECT_LE(fixed.truth.withinTen, e.truth.withinTen - 0.1);
}
} // namespace tessera
