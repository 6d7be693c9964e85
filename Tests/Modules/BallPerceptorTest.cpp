// BallPerceptor on painted images seen by the horizontal test camera (f = 500 px, 0.5 m
// high): a 2012 ball (radius 3.25 cm) at (1.5, 0.2) has its centre 0.4675 m below the
// camera, so it projects to column 320 - 500 * 0.2 / 1.5 = 253.33 and row
// 240 + 500 * 0.4675 / 1.5 = 395.83; seen from sqrt(1.5^2 + 0.2^2 + 0.4675^2) = 1.5839 m it
// has a radius of 500 * 0.0325 / sqrt(1.5839^2 - 0.0325^2) = 10.26 px.
#include "PerceptionTestImage.h"

#include "Representations/Perception/BallPercept.h"

#include <gtest/gtest.h>

namespace tessera
{
using namespace perceptiontest;

namespace
{
void disc(Painter& paint, const Eigen::Vector2f& centre, float radius, Yuv colour)
{
  // Whole pixel pairs, so that no pair mixes two chromas; a pair is in if its left pixel's centre is.
  for(int y = 0; y < 480; ++y)
    for(int x = 0; x < 640; x += 2)
      if((Eigen::Vector2f(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f) - centre).norm() <= radius)
        paint.rect(x, y, x + 1, y, colour);
}

PerceptionCycle ballCycle(const std::map<std::string, nlohmann::json>& overrides = {})
{
  return PerceptionCycle(Providers{{"FieldBoundary", "FieldBoundaryProvider"}, {"BallPercept", "BallPerceptor"}},
                         overrides);
}

const Eigen::Vector2f ballPixel(320.f - 500.f * 0.2f / 1.5f, 240.f + 500.f * 0.4675f / 1.5f);
const float ballRadius = 500.f * 0.0325f / std::sqrt(1.5f * 1.5f + 0.04f + 0.4675f * 0.4675f - 0.0325f * 0.0325f);
} // namespace

TEST(BallPerceptor, BallWhereItsCentresRayMeetsThePlaneOfBallCentres)
{
  Painter paint;
  paint.rect(0, 260, 639, 479, green);
  disc(paint, ballPixel, ballRadius, orange);
  PerceptionCycle cycle = ballCycle();
  cycle.run(paint.image);
  const BallPercept& ball = cycle.get<BallPercept>();
  ASSERT_TRUE(ball.seen);
  EXPECT_NEAR(ball.positionInImage.x(), ballPixel.x(), 0.7f);
  EXPECT_NEAR(ball.positionInImage.y(), ballPixel.y(), 0.7f);
  EXPECT_NEAR(ball.radiusInImage, ballRadius, 1.f);
  // Half a pixel at 1.5 m is 1.5 mm across and 5 mm along the view.
  EXPECT_NEAR(ball.position.x(), 1.5f, 0.01f);
  EXPECT_NEAR(ball.position.y(), 0.2f, 0.005f);
}

TEST(BallPerceptor, OrangeOfTheWrongSizeOrAboveTheFieldIsNoBall)
{
  Painter paint;
  paint.rect(0, 260, 639, 479, green);
  // 30 px where a ball would be 4 px: its centre ray meets the ball plane ~4 m away.
  disc(paint, {500.f, 300.f}, 30.f, orange);
  // Ball-sized, but above the field's boundary (row 260).
  disc(paint, {100.f, 250.f}, 4.f, orange);
  PerceptionCycle cycle = ballCycle();
  cycle.run(paint.image);
  EXPECT_FALSE(cycle.get<BallPercept>().seen);
}

TEST(BallPerceptor, OnlyTheOrangeBallIsLookedFor)
{
  Painter paint;
  paint.rect(0, 260, 639, 479, green);
  disc(paint, ballPixel, ballRadius, orange);
  PerceptionCycle cycle = ballCycle({{"fieldDimensions", {{"ballColour", "blackWhite"}}}});
  cycle.run(paint.image);
  EXPECT_FALSE(cycle.get<BallPercept>().seen);
}
} // namespace tessera
