// compasseval --log: the k-fold split, worked out by hand, and the round trip from the
// simulator: its pictures written as PNG and imported give the very log of the frames it
// rendered (so the same compass numbers); as JPEG at quality 90, numbers within what JPEG loses.
#include "Evaluation/LogCompassEvaluation.h"

#include "Evaluation/RenderedImageSet.h"
#include "Platform/Import/LogImport.h"
#include "Platform/Log/LogFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace tessera
{
TEST(LogCompassFolds, KFoldsAreBlocksOfConsecutiveImagesDifferingByAtMostOne)
{
  // 10 images in 3 folds: 0-3 (4), 4-6 (3), 7-9 (3), as i * 3 / 10 rounds down.
  const std::vector<int> expected = {0, 0, 0, 0, 1, 1, 1, 2, 2, 2};
  for(std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(foldOf(i, 10, 3), expected[i]) << i;
  // Leave one out: as many folds as images, each its own.
  for(std::size_t i = 0; i < 7; ++i)
    EXPECT_EQ(foldOf(i, 7, 7), static_cast<int>(i));
}

TEST(LogCompassFolds, ASetupWithOneFoldOrNoLogIsAnErrorNamingTheKey)
{
  LogCompassSetup setup;
  EXPECT_THROW(setup.validate(), std::exception);
  setup.log = "x.log";
  setup.folds = 1;
  try
  {
    setup.validate();
    FAIL() << "no error";
  }
  catch(const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find("key 'folds'"), std::string::npos) << e.what();
  }
}

namespace
{
class ImageRoundTrip : public ::testing::Test
{
protected:
  static std::filesystem::path dir;
  static constexpr int poses = 30, folds = 3;

  static void SetUpTestSuite()
  {
    dir = std::filesystem::temp_directory_path() / ("tessera-roundtrip-" + std::to_string(std::random_device{}()));
    for(const std::string format : {"png", "jpg"})
    {
      RenderedImageSetSetup set;
      set.scene = "Scenes/Lab2012.json";
      set.folder = dir / format;
      set.poses = poses;
      set.seed = 7;
      set.format = format;
      set.jpegQuality = 90;
      if(format == "png")
        set.log = dir / "direct.log";
      writeRenderedImageSet(set);
      LogImportSetup import;
      import.table = dir / format / "images.csv";
      import.out = dir / (format + ".log");
      import.location = "Lab2012";
      importImageLog(import);
    }
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir); }

  static LogCompassEvaluation evaluate(const std::string& log)
  {
    LogCompassSetup setup;
    setup.log = dir / log;
    setup.folds = folds;
    return evaluateCompassOnLog(setup);
  }
};
std::filesystem::path ImageRoundTrip::dir;
} // namespace

TEST_F(ImageRoundTrip, PngPicturesImportToTheFramesTheSimulatorRendered)
{
  const LogReader direct(dir / "direct.log"), imported(dir / "png.log");
  ASSERT_EQ(direct.frameCount(), static_cast<std::size_t>(poses));
  ASSERT_EQ(imported.frameCount(), direct.frameCount());
  EXPECT_EQ(imported.header().settings, direct.header().settings);
  for(std::size_t i = 0; i < direct.frameCount(); ++i)
    EXPECT_EQ(imported.frame(i).representations, direct.frame(i).representations) << "frame " << i;
}

TEST_F(ImageRoundTrip, JpegAtNinetyMovesThePixelsByAFewLevelsAtMost)
{
  // A decoding that swapped channels or took another colour range would move U and V (or Y) by tens.
  const LogReader direct(dir / "direct.log"), imported(dir / "jpg.log");
  ASSERT_EQ(imported.frameCount(), direct.frameCount());
  double luma = 0.0, chroma = 0.0, samples = 0.0;
  for(std::size_t i = 0; i < direct.frameCount(); ++i)
  {
    const Image a = direct.frame(i).representations.at("Image").get<Image>();
    const Image b = imported.frame(i).representations.at("Image").get<Image>();
    ASSERT_EQ(a.yuyv.size(), b.yuyv.size());
    for(std::size_t k = 0; k < a.yuyv.size(); k += 2)
    {
      luma += std::abs(a.yuyv[k] - b.yuyv[k]);
      chroma += std::abs(a.yuyv[k + 1] - b.yuyv[k + 1]);
      samples += 1.0;
    }
  }
  RecordProperty("meanLumaDifference", std::to_string(luma / samples));
  RecordProperty("meanChromaDifference", std::to_string(chroma / samples));
  EXPECT_LT(luma / samples, 2.0);
  EXPECT_LT(chroma / samples, 2.0);
}

TEST_F(ImageRoundTrip, PngGivesTheSameCompassNumbersAndJpegAtNinetyNearlyTheSame)
{
  const LogCompassEvaluation direct = evaluate("direct.log"), png = evaluate("png.log"), jpeg = evaluate("jpg.log");
  ASSERT_GT(direct.all.judged, poses / 2);
  EXPECT_EQ(nlohmann::json(png.images), nlohmann::json(direct.images));
  EXPECT_EQ(nlohmann::json(png.all), nlohmann::json(direct.all));
  // JPEG moves pixels by a few levels: the histograms' bins change for pixels near a border,
  // which may turn an image's verdict. At quality 90 at most 3 of the 30 images here.
  constexpr double jpegTolerance = 0.1 + 1e-9;
  ASSERT_EQ(jpeg.all.images, direct.all.images);
  EXPECT_NEAR(jpeg.all.withinTwenty, direct.all.withinTwenty, jpegTolerance);
  EXPECT_NEAR(jpeg.all.mirrorRejected, direct.all.mirrorRejected, jpegTolerance);
  EXPECT_NEAR(jpeg.all.peakError.median, direct.all.peakError.median, 2.0);
}
} // namespace tessera
