// The 14 bins of pure colours and the boundary values of each threshold, worked out by
// hand from the definition (thresholds: chroma radius 16, white from Y 128, layers from
// Y 86 and 171).
#include "Libs/Colour/ColourClassifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace tessera;

TEST(ColourClassifier, PureColours)
{
  const ColourClassifier c(ColourThresholds{16.f, 128, 86, 171});
  EXPECT_EQ(c(200, 128, 128), ColourHistogram::white);
  EXPECT_EQ(c(50, 128, 128), ColourHistogram::black);
  EXPECT_EQ(c(50, 200, 60), 3u);    // dark layer, Cr < 128, Cb >= 128: 2 + 0 + 0 + 1
  EXPECT_EQ(c(128, 60, 200), 8u);   // middle layer, Cr >= 128, Cb < 128: 2 + 4 + 2 + 0
  EXPECT_EQ(c(230, 200, 200), 13u); // light layer, both positive: 2 + 8 + 2 + 1
  EXPECT_EQ(c(10, 0, 0), 2u);       // dark, both negative
  EXPECT_EQ(c(255, 0, 255), 12u);   // light, Cr positive only: 2 + 8 + 2
}

TEST(ColourClassifier, ChromaRadiusBoundary)
{
  const ColourClassifier c(ColourThresholds{16.f, 128, 86, 171}); // achromatic iff dCb^2 + dCr^2 < 256
  EXPECT_EQ(c(100, 143, 128), ColourHistogram::black);            // 15^2 = 225
  EXPECT_EQ(c(100, 144, 128),
            2u + 4u + 3u);                   // 16^2 = 256: on the cylinder, chromatic (Cr 128 >= 128)
  EXPECT_EQ(c(100, 112, 128), 2u + 4u + 2u); // (-16)^2, Cb negative, Cr 128 positive
  EXPECT_EQ(c(100, 113, 128), ColourHistogram::black);
  EXPECT_EQ(c(100, 139, 139), ColourHistogram::black); // 121 + 121 = 242
  EXPECT_EQ(c(100, 140, 140), 2u + 4u + 3u);           // 144 + 144 = 288
  EXPECT_EQ(c(100, 128, 144), 2u + 4u + 3u);
  EXPECT_EQ(c(100, 127, 100), 2u + 4u + 0u); // 1 + 784: both negative
  // A non-integer radius: 15.5^2 = 240.25, so 15^2 + 4^2 = 241 is out, 15^2 + 3^2 = 234 in.
  const ColourClassifier half(ColourThresholds{15.5f, 128, 86, 171});
  EXPECT_EQ(half(100, 143, 132), 2u + 4u + 3u);
  EXPECT_EQ(half(100, 143, 131), ColourHistogram::black);
  // Radius 0: nothing is achromatic, and 128 counts as positive.
  const ColourClassifier none(ColourThresholds{0.f, 128, 86, 171});
  EXPECT_EQ(none(100, 128, 128), 2u + 4u + 3u);
}

TEST(ColourClassifier, LumaBoundaries)
{
  const ColourClassifier c(ColourThresholds{16.f, 128, 86, 171});
  EXPECT_EQ(c(128, 128, 128), ColourHistogram::white);
  EXPECT_EQ(c(127, 128, 128), ColourHistogram::black);
  EXPECT_EQ(c(85, 200, 200), 2u + 3u);
  EXPECT_EQ(c(86, 200, 200), 6u + 3u);
  EXPECT_EQ(c(170, 200, 200), 6u + 3u);
  EXPECT_EQ(c(171, 200, 200), 10u + 3u);
  EXPECT_EQ(c(0, 128, 128), ColourHistogram::black);
  EXPECT_EQ(c(255, 128, 128), ColourHistogram::white);
}

TEST(ColourClassifier, CbAndCrSignBoundaries)
{
  const ColourClassifier c(ColourThresholds{4.f, 128, 86, 171});
  EXPECT_EQ(c(100, 127, 100), 2u + 4u + 0u); // Cb - 128 = -1
  EXPECT_EQ(c(100, 128, 100), 2u + 4u + 1u); // Cb - 128 = 0 counts as positive
  EXPECT_EQ(c(100, 100, 127), 2u + 4u + 0u);
  EXPECT_EQ(c(100, 100, 128), 2u + 4u + 2u);
}

TEST(ColourClassifier, TablesAgreeWithTheDefinitionEverywhere)
{
  const ColourThresholds t{11.3f, 100, 60, 200};
  const ColourClassifier c(t);
  for(int y = 0; y < 256; y += 3)
    for(int cb = 0; cb < 256; ++cb)
      for(int cr = 0; cr < 256; ++cr)
        ASSERT_EQ(c(y, cb, cr), ColourClassifier::classify(t, y, cb, cr)) << y << " " << cb << " " << cr;
}

TEST(ColourClassifier, RejectsInconsistentThresholds)
{
  EXPECT_THROW(ColourClassifier(ColourThresholds{-1.f, 128, 86, 171}), std::invalid_argument);
  EXPECT_THROW(ColourClassifier(ColourThresholds{16.f, 300, 86, 171}), std::invalid_argument);
  EXPECT_THROW(ColourClassifier(ColourThresholds{16.f, 128, 180, 171}), std::invalid_argument);
  EXPECT_THROW(ColourClassifier(ColourThresholds{NAN, 128, 86, 171}), std::invalid_argument);
}
