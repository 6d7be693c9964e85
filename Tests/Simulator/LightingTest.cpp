// The lights' schedule against values worked by hand, and the colour of a Planckian lamp
// against the CIE's tabulated chromaticities of the Planckian locus.
#include "Simulator/Lighting.h"

#include "Framework/ConfigError.h"

#include <gtest/gtest.h>

namespace tessera
{
TEST(Lighting, PlanckianChromaticityMatchesTheTables)
{
  // CIE 1931 (x, y) of blackbodies, as tabulated: 2000 K (0.5267, 0.4133), 3000 K (0.4369, 0.4041),
  // 5000 K (0.3451, 0.3516), 6500 K (0.3135, 0.3236), 10000 K (0.2807, 0.2884).
  const struct
  {
    float kelvin, x, y;
  } table[] = {{2000, 0.5267f, 0.4133f},
               {3000, 0.4369f, 0.4041f},
               {5000, 0.3451f, 0.3516f},
               {6500, 0.3135f, 0.3236f},
               {10000, 0.2807f, 0.2884f}};
  for(const auto& row : table)
  {
    const Eigen::Vector2f xy = planckianChromaticity(row.kelvin);
    EXPECT_NEAR(xy.x(), row.x, 6e-4f) << row.kelvin << " K";
    EXPECT_NEAR(xy.y(), row.y, 6e-4f) << row.kelvin << " K";
  }
}

TEST(Lighting, StepsAndDriftsByHand)
{
  LightSchedule s;
  s.kelvin = 5000.f;
  s.changes = {{10.f, 10.f, 1.3f, -1.f}, {20.f, 30.f, -1.f, 3500.f}, {40.f, 50.f, 0.7f, 6500.f}};
  s.validate();
  EXPECT_FLOAT_EQ(lightAt(s, 9.99).brightness, 1.f);
  EXPECT_FLOAT_EQ(lightAt(s, 10.0).brightness, 1.3f);
  EXPECT_FLOAT_EQ(lightAt(s, 10.0).kelvin, 5000.f);
  // Half-way through the drift, in mireds: (200 + 285.714) / 2 = 242.857 -> 4117.6 K.
  EXPECT_NEAR(lightAt(s, 25.0).kelvin, 4117.6f, 0.5f);
  EXPECT_FLOAT_EQ(lightAt(s, 25.0).brightness, 1.3f);
  EXPECT_NEAR(lightAt(s, 35.0).kelvin, 3500.f, 0.1f);
  // Second drift, 30 % of the way: brightness 1.3 - 0.3 * 0.6 = 1.12.
  EXPECT_NEAR(lightAt(s, 43.0).brightness, 1.12f, 1e-5f);
  EXPECT_NEAR(lightAt(s, 60.0).kelvin, 6500.f, 0.1f);
  EXPECT_FLOAT_EQ(lightAt(s, 60.0).brightness, 0.7f);
}

TEST(Lighting, GainKeepsTheLuminanceOfTheNominalWhite)
{
  LightSchedule s;
  s.kelvin = 5000.f;
  EXPECT_EQ(lightGain(s, 0.0), Eigen::Vector3f::Ones());
  s.changes = {{0.f, 0.f, 1.3f, 3500.f}};
  const Eigen::Vector3f gain = lightGain(s, 1.0);
  const Eigen::Vector3f white = planckianRgb(5000.f);
  const Eigen::Vector3f luma(0.2126f, 0.7152f, 0.0722f); // linear sRGB -> Y
  EXPECT_NEAR(luma.dot(white), 1.f, 2e-3f);
  EXPECT_NEAR(luma.dot(gain.cwiseProduct(white)), 1.3f, 3e-3f);
  EXPECT_GT(gain.x(), gain.y()); // warmer: more red than green, more green than blue
  EXPECT_GT(gain.y(), gain.z());
}

TEST(Lighting, ValidateNamesTheChange)
{
  LightSchedule s;
  s.changes = {{20.f, 30.f, 1.2f, -1.f}, {25.f, 25.f, 0.8f, -1.f}};
  try
  {
    s.validate("Scenes/X.json");
    FAIL() << "expected a ConfigError";
  }
  catch(const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("Scenes/X.json: key 'light.changes[1].from'"), std::string::npos) << e.what();
  }
  s.changes = {{0.f, 0.f, -1.f, 900.f}};
  EXPECT_THROW(s.validate(), ConfigError);
}
} // namespace tessera
