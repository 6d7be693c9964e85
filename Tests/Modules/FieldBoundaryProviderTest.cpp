// FieldBoundaryProvider on painted images seen by the horizontal test camera (f = 500 px,
// 0.5 m high, horizon at row 240): where each column's carpet ends, worked out by hand
// from the painted rows and the widths a 5 cm line has at them.
#include "PerceptionTestImage.h"

#include "Representations/Perception/FieldBoundary.h"

#include <gtest/gtest.h>

namespace tessera
{
using namespace perceptiontest;

namespace
{
float columnTop(const FieldBoundary& boundary, float x)
{
  for(const Eigen::Vector2f& c : boundary.columns)
    if(c.x() == x)
      return c.y();
  ADD_FAILURE() << "no column at " << x;
  return -1.f;
}
} // namespace

TEST(FieldBoundaryProvider, CarpetEndsWhereTheGreenEndsAndLinesAreBridged)
{
  Painter paint;
  paint.rect(0, 300, 639, 479, green); // the carpet's far edge at row 300
  // A line across the view, 6 rows thick at rows 350..355. At row 355 one row covers
  // 250/115.5 - 250/116.5 = 0.0186 m, so a 5 cm line is 2.7 rows thick there and
  // 2.5 * 2.7 + 4 = 10.7 rows are bridged.
  paint.rect(0, 350, 639, 355, white);
  // Something standing on the carpet: grey from row 320 down to 400, carpet below it.
  paint.rect(100, 320, 139, 400, grey);
  // A white block, 40 x 40 px at rows 330..369: down the column it is thicker than the
  // 2.5 * 0.05 / 0.0148 + 4 = 12.4 rows a line may be at row 369, and across, at its middle
  // row 349 (0.00457 m a pixel), wider than the 2.5 * 0.05 / 0.00457 + 4 = 31.4 pixels.
  paint.rect(400, 330, 439, 369, white);
  // A line along the view: 4 px wide, 160 rows long, thin across.
  paint.rect(500, 320, 503, 479, white);
  // Three rows of noise in one column.
  paint.rect(302, 310, 302, 312, grey);

  PerceptionCycle cycle(Providers{{"FieldBoundary", "FieldBoundaryProvider"}});
  cycle.run(paint.image);
  const FieldBoundary& boundary = cycle.get<FieldBoundary>();
  ASSERT_TRUE(boundary.isValid);
  ASSERT_EQ(boundary.columns.size(), 160u); // every 4 px from x = 2
  for(const Eigen::Vector2f& c : boundary.columns)
  {
    const float x = c.x() - 0.5f;
    const float expected = x >= 100.f && x <= 139.f ? 401.f : x >= 400.f && x <= 439.f ? 370.f : 300.f;
    EXPECT_EQ(c.y(), expected) << "column " << x;
  }
  EXPECT_EQ(columnTop(boundary, 502.5f), 300.f);
  EXPECT_EQ(columnTop(boundary, 302.5f), 300.f);
  // The hull bridges both obstacles: flat at the carpet's edge.
  ASSERT_EQ(boundary.hull.size(), 2u);
  EXPECT_FLOAT_EQ(boundary.yAt(120.f), 300.f);
  EXPECT_FLOAT_EQ(boundary.yAt(420.f), 300.f);
  // Beside the grey obstacle nothing is free of it down to its foot; away from it, to the carpet's edge.
  EXPECT_FLOAT_EQ(boundary.obstacleFreeYAt(120.f), 401.f);
  EXPECT_FLOAT_EQ(boundary.obstacleFreeYAt(141.f), 401.f); // between columns 138 and 142
  EXPECT_FLOAT_EQ(boundary.obstacleFreeYAt(145.f), 300.f);
  EXPECT_FLOAT_EQ(boundary.obstacleFreeYAt(150.f, 12.f), 401.f); // column 138 is within 12 px
}

TEST(FieldBoundaryProvider, NothingAboveTheHorizonIsCarpet)
{
  Painter paint(green);               // green everywhere, above the horizon too
  paint.rect(200, 0, 263, 479, grey); // and a column band with no carpet at all
  PerceptionCycle cycle(Providers{{"FieldBoundary", "FieldBoundaryProvider"}});
  cycle.run(paint.image);
  const FieldBoundary& boundary = cycle.get<FieldBoundary>();
  ASSERT_TRUE(boundary.isValid);
  for(const Eigen::Vector2f& c : boundary.columns)
    // Row 240's centre (240.5) is the first below the horizon (y = 240).
    EXPECT_EQ(c.y(), c.x() > 200.f && c.x() < 264.f ? 480.f : 240.f) << "column " << c.x();
  EXPECT_FLOAT_EQ(boundary.yAt(230.f), 240.f);
}

TEST(FieldBoundaryProvider, InvalidWithoutACameraMatrix)
{
  Painter paint(green);
  PerceptionCycle cycle(Providers{{"FieldBoundary", "FieldBoundaryProvider"}});
  cycle.cycle.blackboard().provide<Image>() = paint.image;
  cycle.cycle.blackboard().provide<CameraInfo>() = cameraInfo();
  cycle.cycle.blackboard().provide<CameraMatrix>() = CameraMatrix{}; // isValid false
  cycle.cycle.run();
  EXPECT_FALSE(cycle.get<FieldBoundary>().isValid);
  EXPECT_FLOAT_EQ(cycle.get<FieldBoundary>().yAt(100.f), 480.f);
}
} // namespace tessera
