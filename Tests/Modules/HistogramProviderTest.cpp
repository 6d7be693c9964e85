// HistogramProvider through a Cycle: two tiles over a two-coloured image with counts
// worked out by hand, the pixel step, thresholds from the parameters, invalid inputs,
// and a bad parameter reported with its name.
#include "Modules/Perception/HistogramProvider/HistogramProvider.h"
#include "Framework/ConfigError.h"
#include "Framework/Cycle.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
/** 64 x 40: columns 0..31 white (Y 220), 32..63 dark with Cb 90, Cr 200 (Y 40), neutral chroma 128
 * on the left. */
Image twoColourImage()
{
  Image image;
  image.resize(64, 40);
  for(int y = 0; y < 40; ++y)
    for(int x = 0; x < 64; x += 2)
    {
      std::uint8_t* p = &image.yuyv[static_cast<std::size_t>((y * 64 + x) * 2)];
      const bool right = x >= 32;
      p[0] = p[2] = right ? 40 : 220;
      p[1] = right ? 90 : 128;
      p[3] = right ? 200 : 128;
    }
  return image;
}

VisibleTile rectangleTile(int index, float x0, float y0, float x1, float y1)
{
  VisibleTile t;
  t.index = index;
  t.quad = {Eigen::Vector2f(x0, y1), Eigen::Vector2f(x1, y1), Eigen::Vector2f(x1, y0), Eigen::Vector2f(x0, y0)};
  return t;
}

Cycle makeCycle(const nlohmann::json& parameters)
{
  Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
  config.setOverride("histogramProvider", parameters);
  return Cycle(config, ModulesConfig{{"Image", "BackgroundTiles"}, {{"TileHistograms", "HistogramProvider"}}});
}

void setInputs(Cycle& cycle)
{
  cycle.blackboard().provide<Image>() = twoColourImage();
  BackgroundTiles& tiles = cycle.blackboard().provide<BackgroundTiles>();
  tiles.isValid = true;
  // Tile 7: [16, 48) x [0, 10): 16 white and 16 dark columns, 10 rows.
  // Tile 8: [0, 20) x [20, 40): all white, 400 pixels.
  tiles.tiles = {rectangleTile(7, 16.f, 0.f, 48.f, 10.f), rectangleTile(8, 0.f, 20.f, 20.f, 40.f)};
}

/** The ConfigError that loading these parameters gives, or "no error". */
std::string loadError(const nlohmann::json& parameters)
{
  try
  {
    makeCycle(parameters);
  }
  catch(const ConfigError& e)
  {
    return e.what();
  }
  return "no error";
}
} // namespace

TEST(HistogramProvider, CountsOfTwoTilesByHand)
{
  Cycle cycle = makeCycle(nlohmann::json::object());
  setInputs(cycle);
  cycle.run();
  const TileHistograms& h = cycle.blackboard().get<TileHistograms>();
  ASSERT_TRUE(h.isValid);
  ASSERT_EQ(h.histograms.size(), 2u);
  EXPECT_EQ(h.histograms[0].pixelCount, 320.f);
  EXPECT_FLOAT_EQ(h.histograms[0][ColourHistogram::white], 0.5f);
  // Y 40 is the dark layer; Cb 90 < 128, Cr 200 >= 128.
  EXPECT_FLOAT_EQ(h.histograms[0][ColourHistogram::colourBin(0, true, false)], 0.5f);
  EXPECT_EQ(h.histograms[1].pixelCount, 400.f);
  EXPECT_FLOAT_EQ(h.histograms[1][ColourHistogram::white], 1.f);
}

TEST(HistogramProvider, PixelStepAndThresholdsFromParameters)
{
  // Step 2: tile 7 counts columns 16, 18, .., 46 (16) on rows 0, 2, .., 8 (5): 80 pixels.
  // With white from Y 230 the left half is black; with a chroma radius of 120 the dark
  // half (radius hypot(38, 72) = 81.4) is achromatic too, and black.
  Cycle cycle = makeCycle({{"pixelStep", 2}, {"thresholds", {{"whiteMinY", 230}, {"chromaRadius", 120.0}}}});
  setInputs(cycle);
  cycle.run();
  const TileHistograms& h = cycle.blackboard().get<TileHistograms>();
  EXPECT_EQ(h.histograms[0].pixelCount, 80.f);
  EXPECT_FLOAT_EQ(h.histograms[0][ColourHistogram::black], 1.f);
  EXPECT_EQ(h.histograms[1].pixelCount, 100.f); // 10 x 10 of 20 x 20
}

TEST(HistogramProvider, NothingValidWithoutValidTilesOrForAnotherCamera)
{
  Cycle cycle = makeCycle(nlohmann::json::object());
  setInputs(cycle);
  cycle.blackboard().provide<BackgroundTiles>().isValid = false;
  cycle.run();
  EXPECT_FALSE(cycle.blackboard().get<TileHistograms>().isValid);
  EXPECT_TRUE(cycle.blackboard().get<TileHistograms>().histograms.empty());
  setInputs(cycle);
  cycle.blackboard().provide<BackgroundTiles>().camera = CameraId::lower;
  cycle.run();
  EXPECT_FALSE(cycle.blackboard().get<TileHistograms>().isValid);
}

TEST(HistogramProvider, BadParametersNameTheParameter)
{
  EXPECT_NE(loadError({{"pixelStep", 0}}).find("'pixelStep'"), std::string::npos);
  EXPECT_NE(loadError({{"thresholds", {{"middleLayerMinY", 200}, {"lightLayerMinY", 100}}}}).find("lightLayerMinY"),
            std::string::npos);
}

TEST(HistogramProvider, AStepThatDoesNotFitOrSamplesNothingIsAnError)
{
  // 2^32 + 1 would wrap to a step of 1 in an int; 10^9 would leave every tile empty.
  EXPECT_NE(loadError({{"pixelStep", 4294967297u}}).find("key 'pixelStep': expected an integer in"), std::string::npos)
      << loadError({{"pixelStep", 4294967297u}});
  EXPECT_NE(loadError({{"pixelStep", 1000000000}}).find("key 'pixelStep': must be an integer in [1, 64]"),
            std::string::npos)
      << loadError({{"pixelStep", 1000000000}});
  EXPECT_NE(loadError({{"pixelStep", 2.5}}).find("'pixelStep'"), std::string::npos);
}

TEST(HistogramProvider, TilesOfWhichNoPixelWasSampledAreNoMeasurement)
{
  // Step 64 samples rows and columns 0, 64, ..: tile 7 ([16, 48) x [0, 10)) holds no sampled
  // column, tile 8 ([0, 20) x [20, 40)) no sampled row.
  Cycle cycle = makeCycle({{"pixelStep", 64}});
  setInputs(cycle);
  cycle.run();
  const TileHistograms& h = cycle.blackboard().get<TileHistograms>();
  ASSERT_EQ(h.histograms.size(), 2u);
  EXPECT_EQ(h.histograms[0].pixelCount, 0.f);
  EXPECT_EQ(h.histograms[1].pixelCount, 0.f);
  EXPECT_FALSE(h.isValid);
  // A tile at the origin has pixel (0, 0): one sample, and the histograms are a measurement.
  cycle.blackboard().provide<BackgroundTiles>().tiles.push_back(rectangleTile(9, 0.f, 0.f, 8.f, 8.f));
  cycle.run();
  EXPECT_TRUE(cycle.blackboard().get<TileHistograms>().isValid);
  EXPECT_EQ(cycle.blackboard().get<TileHistograms>().histograms[2].pixelCount, 1.f);
}
