// The simulated camera's automatics on a grey card, through the same steps a rendered frame
// takes (linear gains on the sRGB levels, YUV422 conversion, the chip's measurement): a step
// of the light converges to the target mean as the reaction time says (numbers worked by hand
// below), and the white balance takes a warm lamp's cast off the card.
#include "Simulator/CameraExposure.h"

#include "Framework/ConfigError.h"
#include "Representations/Infrastructure/Image.h"
#include "Simulator/Lighting.h"
#include "Simulator/YuvConversion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace tessera
{
namespace
{
constexpr int width = 64, height = 48;
constexpr double frameTime = 1.0 / 30.0; // the NAO camera's 30 Hz

/** One frame of a uniform grey card of sRGB level `level` under `light`, taken with the camera's gains. */
Image shoot(std::uint8_t level, const Eigen::Vector3f& light, const CameraExposure& camera)
{
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4, 255);
  for(std::size_t i = 0; i < rgba.size(); i += 4)
    rgba[i] = rgba[i + 1] = rgba[i + 2] = level;
  applyLinearGains(rgba.data(), width, height, width, camera.gains().cwiseProduct(light));
  Image image;
  rgbaToYuyv(rgba.data(), width, height, width, false, image);
  return image;
}

double meanLuma(const Image& image)
{
  double sum = 0.0;
  for(int row = 0; row < image.height; ++row)
    for(int x = 0; x < image.width; ++x)
      sum += image.y(x, row);
  return sum / (image.width * image.height);
}
} // namespace

TEST(CameraExposure, SrgbCurveIsTheStandardOne)
{
  // IEC 61966-2-1 by hand: level 118 -> ((118/255 + 0.055) / 1.055)^2.4 = 0.49076^2.4 = 0.18116.
  EXPECT_NEAR(srgbToLinear(118.f), 0.18116f, 2e-5f);
  EXPECT_NEAR(srgbToLinear(10.f), 10.f / 255.f / 12.92f, 1e-7f);
  EXPECT_NEAR(linearToSrgb(0.18116f), 118.f, 5e-3f); // 0.18116 is rounded to 5e-6, about 2.5e-3 levels
  EXPECT_NEAR(linearToSrgb(2.f), 255.f, 1e-3f);      // clipped at full scale
}

TEST(CameraExposure, UnitGainsLeaveEveryLevelAlone)
{
  std::vector<std::uint8_t> rgba(256 * 4);
  for(int i = 0; i < 256; ++i)
    rgba[i * 4] = rgba[i * 4 + 1] = rgba[i * 4 + 2] = static_cast<std::uint8_t>(i);
  const std::vector<std::uint8_t> before = rgba;
  applyLinearGains(rgba.data(), 256, 1, 256, Eigen::Vector3f::Ones());
  EXPECT_EQ(rgba, before);
}

TEST(CameraExposure, StepOfBrightnessConvergesWithinTheReactionTime)
{
  CameraAutomatics settings;
  settings.targetLuma = 110.f;
  settings.reactionTime = 0.5f; // 15 frames
  settings.autoWhiteBalance = false;
  CameraExposure camera(settings);
  const std::uint8_t card = 118; // linear 0.18116 (above)
  double time = 0.0;
  // Settle under the nominal light: level 110 is linear ((110/255 + 0.055) / 1.055)^2.4 = 0.15593,
  // so the exposure settles at 0.15593 / 0.18116 = 0.8607, within the band in which the frame
  // rounds to level 110: +-0.5 level is +-0.5 * 2.4 / (110 + 0.055 * 255) = +-0.97 % of the gain.
  for(int i = 0; i < 150; ++i, time += frameTime)
    camera.update(shoot(card, Eigen::Vector3f::Ones(), camera), time);
  EXPECT_NEAR(meanLuma(shoot(card, Eigen::Vector3f::Ones(), camera)), 110.0, 0.51);
  EXPECT_NEAR(camera.exposureGain(), 0.8607f, 0.0085f);

  // The lights go up by 30 %: the (logarithmic) error ln 1.3 = 0.26236 decays as exp(-3 t / 0.5 s).
  const Eigen::Vector3f brighter = Eigen::Vector3f::Constant(1.3f);
  std::vector<double> means;
  for(int frame = 0; frame <= 15; ++frame, time += frameTime)
  {
    const Image image = shoot(card, brighter, camera);
    means.push_back(meanLuma(image));
    camera.update(image, time);
  }
  // Frame 0 (taken before any reaction): linear 0.15593 * 1.3 = 0.20271, level 1.055 * 0.20271^(1/2.4) - 0.055 = 124.3.
  EXPECT_NEAR(means[0], 124.3, 1.0);
  // Frame 5 (a third of the reaction time): error 0.26236 / e = 0.09652, linear 0.15593 * e^0.09652 = 0.17173, level
  // 115.1.
  EXPECT_NEAR(means[5], 115.1, 1.0);
  // Frame 15 (the reaction time): error 0.26236 / e^3 = 0.01306, linear 0.15798, level 110.7: within a level of the
  // target.
  EXPECT_NEAR(means[15], 110.7, 1.0);
  EXPECT_LE(std::abs(means[15] - 110.0), 1.5);
}

TEST(CameraExposure, WhiteBalanceNeutralisesTheCastOfAWarmLamp)
{
  LightSchedule lamps;
  lamps.kelvin = 5000.f; // what the card looks neutral under
  lamps.changes = {{0.f, 0.f, -1.f, 3500.f}};
  const Eigen::Vector3f warm = lightGain(lamps, 1.0);
  ASSERT_GT(warm.x(), 1.1f); // more red,
  ASSERT_LT(warm.z(), 0.8f); // less blue than the nominal lamps

  CameraAutomatics settings;
  settings.reactionTime = 0.5f;
  CameraExposure camera(settings);
  const std::uint8_t card = 118;
  const Image first = shoot(card, warm, camera);
  // The cast on the card as the camera first sees it: red up (V above 128), blue down (U below).
  EXPECT_GT(first.v(0, 0), 128 + 5);
  EXPECT_LT(first.u(0, 0), 128 - 5);
  double time = 0.0;
  for(int i = 0; i < 60; ++i, time += frameTime) // 2 s, four reaction times
    camera.update(shoot(card, warm, camera), time);
  const Image balanced = shoot(card, warm, camera);
  EXPECT_NEAR(balanced.u(0, 0), 128, 1);
  EXPECT_NEAR(balanced.v(0, 0), 128, 1);
  // The balance undoes the lamp's colour: red and blue gains are green's over theirs, to within
  // what U and V rounded to +-1 allow: 1.402 levels of red (2.7 % of the linear value at level
  // 110) and 1.772 of blue (3.4 %).
  EXPECT_NEAR(camera.whiteBalance().x(), warm.y() / warm.x(), 0.027f * warm.y() / warm.x());
  EXPECT_NEAR(camera.whiteBalance().z(), warm.y() / warm.z(), 0.034f * warm.y() / warm.z());
  EXPECT_NEAR(meanLuma(balanced), settings.targetLuma, 1.5);
}

TEST(CameraExposure, OffMeansTheGainsStayAtOne)
{
  CameraAutomatics settings;
  settings.autoExposure = settings.autoWhiteBalance = false;
  CameraExposure camera(settings);
  double time = 0.0;
  for(int i = 0; i < 30; ++i, time += frameTime)
    camera.update(shoot(200, Eigen::Vector3f(1.4f, 1.f, 0.6f), camera), time);
  EXPECT_EQ(camera.gains(), Eigen::Vector3f::Ones());
}

TEST(CameraExposure, ValidateNamesTheKey)
{
  CameraAutomatics settings;
  settings.reactionTime = 0.f;
  try
  {
    settings.validate("Scenes/X.json");
    FAIL() << "expected a ConfigError";
  }
  catch(const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("Scenes/X.json: key 'camera.reactionTime'"), std::string::npos) << e.what();
  }
}
} // namespace tessera
