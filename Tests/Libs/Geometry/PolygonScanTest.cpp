// Scan conversion: pixel-centre coverage worked out by hand, the half-open edge rule, clipping,
// and equality with a pixel-by-pixel reference on random polygons.
#include "Libs/Geometry/PolygonScan.h"

#include "PolygonReference.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace tessera;

namespace
{
/** The coverage of a polygon as a width x height mask (counts, to see double coverage). */
std::vector<int> coverage(const std::vector<Eigen::Vector2f>& polygon, int width, int height)
{
  std::vector<int> mask(static_cast<std::size_t>(width * height), 0);
  int lastRow = -1;
  scanPolygon(polygon, width, height,
              [&](int row, int begin, int end)
              {
                EXPECT_GE(row, lastRow);
                lastRow = row;
                EXPECT_GE(begin, 0);
                EXPECT_LE(end, width);
                EXPECT_LT(begin, end);
                for(int x = begin; x < end; ++x)
                  ++mask[static_cast<std::size_t>(row * width + x)];
              });
  return mask;
}

int total(const std::vector<int>& mask)
{
  int sum = 0;
  for(int m : mask)
    sum += m;
  return sum;
}
} // namespace

TEST(PolygonScan, AxisAlignedRectangleOnPixelEdges)
{
  // [10, 30) x [20, 25): pixel columns 10..29, rows 20..24.
  const auto mask = coverage({{10.f, 20.f}, {30.f, 20.f}, {30.f, 25.f}, {10.f, 25.f}}, 64, 48);
  EXPECT_EQ(total(mask), 20 * 5);
  EXPECT_EQ(mask[20 * 64 + 10], 1);
  EXPECT_EQ(mask[24 * 64 + 29], 1);
  EXPECT_EQ(mask[20 * 64 + 30], 0);
  EXPECT_EQ(mask[25 * 64 + 10], 0);
  EXPECT_EQ(mask[19 * 64 + 10], 0);
  EXPECT_EQ(mask[20 * 64 + 9], 0);
}

TEST(PolygonScan, CentresOnTheEdgesFollowTheHalfOpenRule)
{
  // [10.5, 12.5) x [20.5, 22.5): the centres 10.5 and 11.5 (columns 10, 11) and rows 20, 21
  // are in; centre 12.5 on the right edge and 22.5 on the bottom edge are out.
  const auto mask = coverage({{10.5f, 20.5f}, {12.5f, 20.5f}, {12.5f, 22.5f}, {10.5f, 22.5f}}, 64, 48);
  EXPECT_EQ(total(mask), 4);
  EXPECT_EQ(mask[20 * 64 + 10], 1);
  EXPECT_EQ(mask[21 * 64 + 11], 1);
}

TEST(PolygonScan, ClockwiseAndCounterClockwiseAgree)
{
  const std::vector<Eigen::Vector2f> ccw{{3.2f, 4.1f}, {40.7f, 9.9f}, {35.3f, 30.2f}, {5.5f, 27.f}};
  const std::vector<Eigen::Vector2f> cw{ccw[3], ccw[2], ccw[1], ccw[0]};
  EXPECT_EQ(coverage(ccw, 64, 48), coverage(cw, 64, 48));
}

TEST(PolygonScan, ShapesSharingEdgesShareNoPixel)
{
  // A quad cut along both diagonals into four triangles: every pixel of the quad is
  // covered exactly once by the triangles.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> coordinate(-5.f, 69.f);
  for(int k = 0; k < 50; ++k)
  {
    // Corners near those of [0, 60] x [0, 40]: a convex quad, star-shaped about its centre.
    const Eigen::Vector2f a(coordinate(rng) * 0.1f, coordinate(rng) * 0.1f);
    const Eigen::Vector2f b(60.f + coordinate(rng) * 0.1f, coordinate(rng) * 0.1f);
    const Eigen::Vector2f c(60.f + coordinate(rng) * 0.1f, 40.f + coordinate(rng) * 0.1f);
    const Eigen::Vector2f d(coordinate(rng) * 0.1f, 40.f + coordinate(rng) * 0.1f);
    const Eigen::Vector2f centre = 0.25f * (a + b + c + d);
    const auto whole = coverage({a, b, c, d}, 64, 48);
    std::vector<int> pieces(whole.size(), 0);
    for(const auto& triangle : {std::vector<Eigen::Vector2f>{a, b, centre}, std::vector<Eigen::Vector2f>{b, c, centre},
                                std::vector<Eigen::Vector2f>{c, d, centre}, std::vector<Eigen::Vector2f>{d, a, centre}})
    {
      const auto part = coverage(triangle, 64, 48);
      for(std::size_t i = 0; i < part.size(); ++i)
        pieces[i] += part[i];
    }
    EXPECT_EQ(pieces, whole);
  }
}

TEST(PolygonScan, ClipsToTheImage)
{
  // [-10, 20) x [-5, 100) in a 16 x 12 image: columns 0..15, rows 0..11.
  const auto mask = coverage({{-10.f, -5.f}, {20.f, -5.f}, {20.f, 100.f}, {-10.f, 100.f}}, 16, 12);
  EXPECT_EQ(total(mask), 16 * 12);
  EXPECT_EQ(total(coverage({{-10.f, -5.f}, {-1.f, -5.f}, {-1.f, 100.f}}, 16, 12)), 0);
}

TEST(PolygonScan, CountApproachesArea)
{
  // A convex quad of area 0.5 |d1 x d2| covers that many pixels, give or take its perimeter.
  const std::vector<Eigen::Vector2f> quad{{100.3f, 50.2f}, {400.8f, 80.1f}, {380.4f, 300.7f}, {90.1f, 260.6f}};
  const Eigen::Vector2f d1 = quad[2] - quad[0], d2 = quad[3] - quad[1];
  const float area = 0.5f * std::abs(d1.x() * d2.y() - d1.y() * d2.x());
  const int count = total(coverage(quad, 640, 480));
  EXPECT_NEAR(static_cast<float>(count), area, 0.02f * area);
}

namespace
{
/** The coverage by definition (PolygonReference.h), pixel by pixel. */
std::vector<int> referenceCoverage(const std::vector<Eigen::Vector2f>& polygon, int width, int height)
{
  std::vector<int> mask(static_cast<std::size_t>(width * height), 0);
  for(int y = 0; y < height; ++y)
    for(int x = 0; x < width; ++x)
      mask[static_cast<std::size_t>(y * width + x)] = test::referenceInside(polygon, x, y) ? 1 : 0;
  return mask;
}
} // namespace

TEST(PolygonScan, EqualsThePixelByPixelDefinitionOnRandomPolygons)
{
  // Convex and self-intersecting polygons of 3 to 16 corners, partly or wholly outside the
  // image, with corners on the pixel grid or at pixel centres (the tie rules), degenerate
  // ones (repeated corners, all on a line, zero height) and nearly horizontal edges far
  // beyond the image (the row-to-row stepping of a steep crossing).
  std::mt19937 rng(20);
  for(int trial = 0; trial < 400; ++trial)
  {
    const int width = std::uniform_int_distribution<int>(1, 70)(rng);
    const int height = std::uniform_int_distribution<int>(1, 50)(rng);
    const int corners = std::uniform_int_distribution<int>(3, 16)(rng);
    std::uniform_real_distribution<float> x(-0.5f * width, 1.5f * width), y(-0.5f * height, 1.5f * height);
    std::vector<Eigen::Vector2f> polygon;
    for(int k = 0; k < corners; ++k)
    {
      Eigen::Vector2f corner(x(rng), y(rng));
      switch(trial % 8)
      {
      case 1:
        corner = corner.array().round();
        break;
      case 2:
        corner = corner.array().floor() + 0.5f;
        break;
      case 3: // a sliver: every corner within a tenth of a pixel of one row
        corner.y() = 0.37f * height + 0.1f * static_cast<float>(k % 2);
        break;
      case 4: // on a line
        corner = Eigen::Vector2f(0.3f, 0.7f) + (corner.x() / width) * Eigen::Vector2f(width, 0.6f * height);
        break;
      case 5: // corners far away, edges nearly horizontal across the image
        if(k % 2 == 0)
          corner.x() += (k % 4 == 0 ? 1.f : -1.f) * 1e5f;
        break;
      case 6: // repeated corners
        if(k > 0 && k % 2 == 1)
          corner = polygon.back();
        break;
      default:
        break;
      }
      polygon.push_back(corner);
    }
    ASSERT_EQ(coverage(polygon, width, height), referenceCoverage(polygon, width, height)) << "trial " << trial;
  }
}
