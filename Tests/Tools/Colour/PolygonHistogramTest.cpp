// Histograms over polygons of YUV422 images: pure colours, normalization, and exact
// equality of the counts with a slow, independent reference that tests every pixel
// centre against the polygon (crossing number, exact integers) and classifies every
// pixel straight from the paper's definition.
#include "Tools/Colour/PolygonHistogram.h"

#include "../../Libs/Geometry/PolygonReference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace tessera;

namespace
{
Image uniformImage(int width, int height, std::uint8_t y, std::uint8_t u, std::uint8_t v)
{
  Image image;
  image.resize(width, height);
  for(std::size_t i = 0; i < image.yuyv.size(); i += 4)
  {
    image.yuyv[i] = y;
    image.yuyv[i + 1] = u;
    image.yuyv[i + 2] = y;
    image.yuyv[i + 3] = v;
  }
  return image;
}

/** The bin by the paper's words, written independently of ColourClassifier. */
std::size_t referenceBin(const ColourThresholds& t, int y, int cb, int cr)
{
  const double chroma = std::sqrt(double((cb - 128) * (cb - 128) + (cr - 128) * (cr - 128)));
  if(chroma < t.chromaRadius)
    return y >= t.whiteMinY ? 1 : 0;
  const int layer = y < t.middleLayerMinY ? 0 : y < t.lightLayerMinY ? 1 : 2;
  return static_cast<std::size_t>(2 + 4 * layer + (cr >= 128 ? 2 : 0) + (cb >= 128 ? 1 : 0));
}

BinCounts referenceCounts(const Image& image, const std::vector<Eigen::Vector2f>& polygon, const ColourThresholds& t,
                          int step)
{
  BinCounts counts{};
  for(int y = 0; y < image.height; y += step)
    for(int x = 0; x < image.width; x += step)
      if(test::referenceInside(polygon, x, y))
        ++counts[referenceBin(t, image.y(x, y), image.u(x, y), image.v(x, y))];
  return counts;
}
} // namespace

TEST(PolygonHistogram, PureColoursLandInTheirBin)
{
  const ColourClassifier classifier;
  const std::vector<Eigen::Vector2f> quad{{10.f, 10.f}, {50.f, 12.f}, {48.f, 40.f}, {8.f, 35.f}};
  struct Case
  {
    std::uint8_t y, u, v;
    std::size_t bin;
  };
  for(const Case& c : {Case{200, 128, 128, 1}, Case{50, 128, 128, 0}, Case{50, 200, 60, 3}, Case{128, 60, 200, 8},
                       Case{230, 200, 200, 13}})
  {
    const ColourHistogram h = polygonHistogram(uniformImage(64, 48, c.y, c.u, c.v), quad, classifier);
    EXPECT_GT(h.pixelCount, 1000.f);
    for(std::size_t bin = 0; bin < ColourHistogram::numberOfBins; ++bin)
      EXPECT_EQ(h[bin], bin == c.bin ? 1.f : 0.f) << "bin " << bin << " for Y " << int(c.y);
  }
}

TEST(PolygonHistogram, HalvesOfTwoColours)
{
  // Left half white, right half dark red-ish (Cr positive, Cb negative): a rectangle
  // [10, 30) x [0, 10) over the middle column 20 holds 100 pixels of each.
  Image image = uniformImage(40, 10, 220, 128, 128);
  for(int y = 0; y < 10; ++y)
    for(int x = 20; x < 40; x += 2)
    {
      std::uint8_t* p = &image.yuyv[static_cast<std::size_t>((y * 40 + x) * 2)];
      p[0] = p[2] = 40;
      p[1] = 90;
      p[3] = 200;
    }
  const ColourHistogram h = polygonHistogram(
      image, std::vector<Eigen::Vector2f>{{10.f, 0.f}, {30.f, 0.f}, {30.f, 10.f}, {10.f, 10.f}}, ColourClassifier());
  EXPECT_EQ(h.pixelCount, 200.f);
  EXPECT_FLOAT_EQ(h[ColourHistogram::white], 0.5f);
  EXPECT_FLOAT_EQ(h[ColourHistogram::colourBin(0, true, false)], 0.5f);
}

TEST(PolygonHistogram, PixelsOfAPairShareChroma)
{
  // YUYV: in the pair (x = 4, 5), pixel 5 is bright and pixel 4 dark; both carry the pair's chroma.
  Image image = uniformImage(8, 2, 100, 128, 128);
  std::uint8_t* p = &image.yuyv[static_cast<std::size_t>(4 * 2)];
  p[0] = 30;  // Y of pixel 4
  p[1] = 220; // Cb of the pair
  p[2] = 250; // Y of pixel 5
  p[3] = 20;  // Cr of the pair
  const ColourClassifier c;
  const std::vector<Eigen::Vector2f> pixel5{{5.f, 0.f}, {6.f, 0.f}, {6.f, 1.f}, {5.f, 1.f}};
  const ColourHistogram h5 = polygonHistogram(image, pixel5, c);
  EXPECT_EQ(h5.pixelCount, 1.f);
  EXPECT_EQ(h5[ColourHistogram::colourBin(2, false, true)], 1.f);
  const std::vector<Eigen::Vector2f> pixel4{{4.f, 0.f}, {5.f, 0.f}, {5.f, 1.f}, {4.f, 1.f}};
  EXPECT_EQ(polygonHistogram(image, pixel4, c)[ColourHistogram::colourBin(0, false, true)], 1.f);
}

TEST(PolygonHistogram, EmptyPolygonGivesEmptyHistogram)
{
  const ColourHistogram h =
      polygonHistogram(uniformImage(16, 16, 100, 128, 128),
                       std::vector<Eigen::Vector2f>{{3.1f, 3.1f}, {3.2f, 3.1f}, {3.2f, 3.2f}}, ColourClassifier());
  EXPECT_EQ(h.pixelCount, 0.f);
  for(float b : h.bins)
    EXPECT_EQ(b, 0.f);
}

TEST(PolygonHistogram, EqualsTheSlowReferenceOnRandomQuadsAndImages)
{
  std::mt19937 rng(2012);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_real_distribution<float> chromaRadius(0.f, 40.f);
  std::uniform_int_distribution<int> luma(0, 256);
  for(int trial = 0; trial < 60; ++trial)
  {
    const int width = 2 * std::uniform_int_distribution<int>(4, 60)(rng);
    const int height = std::uniform_int_distribution<int>(3, 90)(rng);
    Image image;
    image.resize(width, height);
    // Pixels clustered near the thresholds half of the time, so that boundaries are hit.
    const bool nearBoundaries = trial % 2 == 0;
    std::uniform_int_distribution<int> near(-20, 20);
    for(std::uint8_t& b : image.yuyv)
      b = static_cast<std::uint8_t>(nearBoundaries ? std::clamp(128 + near(rng), 0, 255) : byte(rng));
    int a = luma(rng), b = luma(rng);
    ColourThresholds t{chromaRadius(rng), luma(rng), std::min(a, b), std::max(a, b)};
    if(nearBoundaries)
      t = ColourThresholds{static_cast<float>(std::uniform_int_distribution<int>(0, 20)(rng)), 128 + near(rng),
                           120 + near(rng) / 4, 135 + near(rng) / 4};
    const ColourClassifier classifier(t);
    std::uniform_real_distribution<float> x(-0.3f * width, 1.3f * width), y(-0.3f * height, 1.3f * height);
    for(int q = 0; q < 8; ++q)
    {
      std::vector<Eigen::Vector2f> quad;
      for(int k = 0; k < 4; ++k)
      {
        // Some corners on the pixel grid or at pixel centres, to hit the tie rules.
        Eigen::Vector2f corner(x(rng), y(rng));
        if(q % 4 == 1)
          corner = corner.array().round();
        else if(q % 4 == 2)
          corner = corner.array().floor() + 0.5f;
        else if(q == 3 && k == 3) // degenerate: a repeated corner (a triangle)
          corner = quad[2];
        else if(q == 7 && k >= 2) // degenerate: all on one line (no area)
          corner = quad[0] + static_cast<float>(k) * (quad[1] - quad[0]);
        quad.push_back(corner);
      }
      for(int step : {1, 2, 3})
      {
        BinCounts fast{};
        countPolygon(image, quad, classifier, step, fast);
        ASSERT_EQ(fast, referenceCounts(image, quad, t, step))
            << "trial " << trial << " quad " << q << " step " << step;
      }
    }
  }
}

TEST(PolygonHistogram, NormalizedWithPixelCount)
{
  std::mt19937 rng(5);
  Image image;
  image.resize(64, 48);
  for(std::uint8_t& b : image.yuyv)
    b = static_cast<std::uint8_t>(rng());
  const ColourHistogram h = polygonHistogram(
      image, std::vector<Eigen::Vector2f>{{2.f, 3.f}, {60.f, 5.f}, {55.f, 44.f}, {4.f, 40.f}}, ColourClassifier());
  float sum = 0.f;
  for(float b : h.bins)
    sum += b;
  EXPECT_NEAR(sum, 1.f, 1e-5f);
  EXPECT_GT(h.pixelCount, 1500.f);
}
