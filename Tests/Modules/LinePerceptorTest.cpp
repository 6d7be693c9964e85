// LinePerceptor on painted images seen by the horizontal test camera (f = 500 px, 0.5 m
// high): points and segments where the painted lines lie on the ground, worked out by
// hand from the rows and columns they were painted at; the centre circle from an image
// painted by the ground point each pixel sees.
#include "PerceptionTestImage.h"

#include "Representations/Perception/LinePercept.h"

#include <gtest/gtest.h>

namespace tessera
{
using namespace perceptiontest;

namespace
{
PerceptionCycle lineCycle()
{
  return PerceptionCycle(Providers{{"FieldBoundary", "FieldBoundaryProvider"}, {"LinePercept", "LinePerceptor"}});
}
} // namespace

TEST(LinePerceptor, LineAcrossTheViewGivesPointsAtItsDistanceAndOneSegment)
{
  Painter paint;
  paint.rect(0, 300, 639, 479, green);
  // Rows 340 and 341: edges at y = 340 and 342 see the ground 250 / 100 = 2.5 m and
  // 250 / 102 = 2.451 m ahead: a 4.9 cm line whose middle is 2.4755 m ahead.
  paint.rect(0, 340, 639, 341, white);
  PerceptionCycle cycle = lineCycle();
  cycle.run(paint.image);
  const LinePercept& percept = cycle.get<LinePercept>();
  // One point a vertical scanline (every 8 px from x = 4) except where the run touches no
  // green beside: none here, so 80.
  ASSERT_EQ(percept.points.size(), 80u);
  const float middle = 0.5f * (2.5f + 250.f / 102.f);
  for(const Eigen::Vector2f& p : percept.points)
    EXPECT_NEAR(p.x(), middle, 1e-3f);
  ASSERT_EQ(percept.segments.size(), 1u);
  const LineSegment& s = percept.segments[0];
  EXPECT_NEAR(s.from.x(), middle, 2e-3f);
  EXPECT_NEAR(s.to.x(), middle, 2e-3f);
  // From column 4.5 to 636.5: lateral (320 - x) / 500 * 2.4755 m.
  EXPECT_NEAR(std::abs(s.from.y() - s.to.y()), 632.f / 500.f * middle, 0.01f);
  EXPECT_FALSE(percept.centreCircleSeen);
}

TEST(LinePerceptor, LineAlongTheViewGivesPointsOnItsRay)
{
  Painter paint;
  paint.rect(0, 300, 639, 479, green);
  // Columns 160..163 from row 320 down: pixels whose centres' ground points lie on the
  // ray at bearing atan((320 - 162) / 500) = 17.54 deg through the point below the camera.
  paint.rect(160, 320, 163, 479, white);
  PerceptionCycle cycle = lineCycle();
  cycle.run(paint.image);
  const LinePercept& percept = cycle.get<LinePercept>();
  // Horizontal scanlines every 8 rows from row 475 up to the boundary's top (300), on the
  // line from row 320: rows 475, 467, ..., 323, i.e. 20.
  ASSERT_EQ(percept.points.size(), 20u);
  for(const Eigen::Vector2f& p : percept.points)
    EXPECT_NEAR(std::atan2(p.y(), p.x()), std::atan2(158.f, 500.f), 1e-3f);
  ASSERT_EQ(percept.segments.size(), 1u);
}

TEST(LinePerceptor, WideWhiteIsNoLine)
{
  Painter paint;
  paint.rect(0, 300, 639, 479, green);
  // 80 x 40 px at rows 400..439, 1.25..1.56 m ahead: 31 cm deep, 22 cm wide.
  paint.rect(300, 400, 379, 439, white);
  PerceptionCycle cycle = lineCycle();
  cycle.run(paint.image);
  EXPECT_TRUE(cycle.get<LinePercept>().points.empty());
}

TEST(LinePerceptor, CentreCircleWhereItWasPainted)
{
  const Eigen::Vector2f centre(1.8f, 0.3f);
  const float radius = 0.6f, halfWidth = 0.025f; // the 2012 field's circle
  Painter paint;
  paint.ground([&](const Eigen::Vector2f& g)
               { return std::abs((g - centre).norm() - radius) <= halfWidth ? white : green; });
  PerceptionCycle cycle = lineCycle();
  cycle.run(paint.image);
  const LinePercept& percept = cycle.get<LinePercept>();
  ASSERT_TRUE(percept.centreCircleSeen);
  EXPECT_LT((percept.centreCircle - centre).norm(), 0.03f) << percept.centreCircle.transpose();
  ASSERT_GE(percept.points.size(), 30u);
  for(const Eigen::Vector2f& p : percept.points)
    EXPECT_LT(std::abs((p - centre).norm() - radius), 0.03f) << p.transpose();
  EXPECT_TRUE(percept.segments.empty());
}

TEST(LinePerceptor, SameImageSameSegments)
{
  Painter paint;
  paint.ground(
      [&](const Eigen::Vector2f& g)
      {
        const bool line =
            std::abs(g.x() - 2.f) <= 0.025f || std::abs(g.y() - 0.5f) <= 0.025f || std::abs(g.norm() - 1.2f) <= 0.025f;
        return line ? white : green;
      });
  PerceptionCycle one = lineCycle(), two = lineCycle();
  one.run(paint.image);
  two.run(paint.image);
  one.run(paint.image);
  EXPECT_EQ(nlohmann::json(one.get<LinePercept>()), nlohmann::json(two.get<LinePercept>()));
  EXPECT_GE(one.get<LinePercept>().segments.size(), 2u);
}
} // namespace tessera
