// ColourTableProvider: the table gives each colour the class its definition says, worked
// out by hand from hue angle, chroma radius and Y; sectors may wrap through 180 degrees;
// bad definitions are errors naming the file and the value; a log's copy rebuilds the
// same table.
#include "PerceptionTestImage.h"

#include "Framework/ConfigError.h"
#include "Representations/Perception/ColourTable.h"

#include <gtest/gtest.h>

namespace tessera
{
using namespace perceptiontest;

namespace
{
ColourTable tableFrom(const std::map<std::string, nlohmann::json>& overrides = {})
{
  PerceptionCycle cycle(Providers{}, overrides);
  return cycle.get<ColourTable>();
}
} // namespace

TEST(ColourTableProvider, ClassifiesTheSimulatorsColours)
{
  const ColourTable table = tableFrom();
  ASSERT_TRUE(table.isBuilt());
  // Carpet: hue atan2(91 - 128, 102 - 128) = -125 deg, chroma 45.
  EXPECT_EQ(table.classify(green.y, green.u, green.v), ColourClass::green);
  // Yellow post: hue atan2(22, -71) = 163 deg, chroma 74; in the shade (Y 114, chroma 59) too.
  EXPECT_EQ(table.classify(yellow.y, yellow.u, yellow.v), ColourClass::yellow);
  EXPECT_EQ(table.classify(114, 72, 146), ColourClass::yellow);
  // Orange ball: hue atan2(74, -85) = 139 deg, chroma 113; its shaded side (Y 77, chroma 60).
  EXPECT_EQ(table.classify(orange.y, orange.u, orange.v), ColourClass::orange);
  EXPECT_EQ(table.classify(77, 88, 173), ColourClass::orange);
  // A red jersey: hue atan2(99, -34) = 109 deg, outside orange's 122..146.
  EXPECT_EQ(table.classify(96, 94, 227), ColourClass::none);
  // Achromatic (chroma < 16): white from Y 150, black to Y 60, grey between.
  EXPECT_EQ(table.classify(white.y, white.u, white.v), ColourClass::white);
  EXPECT_EQ(table.classify(150, 138, 120), ColourClass::white); // chroma 12.8
  EXPECT_EQ(table.classify(149, 128, 128), ColourClass::none);
  EXPECT_EQ(table.classify(20, 128, 128), ColourClass::black);
  EXPECT_EQ(table.classify(61, 128, 128), ColourClass::none);
  // The lab photo's greenish wall: hue -142 deg but chroma 9.5, so achromatic grey.
  EXPECT_EQ(table.classify(128, 120, 122), ColourClass::none);
  // A brownish-orange of the photos: hue 139 deg, chroma 43.9 < 52.
  EXPECT_EQ(table.classify(85, 95, 157), ColourClass::none);
  // Green's Y range is 40..200.
  EXPECT_EQ(table.classify(39, green.u, green.v), ColourClass::none);
  EXPECT_EQ(table.classify(201, green.u, green.v), ColourClass::none);
}

TEST(ColourTableProvider, SectorsMayWrapThroughOneHundredEightyDegrees)
{
  nlohmann::json definitions = ColourClassDefinitions{};
  definitions["yellow"]["minHue"] = 170.f;
  definitions["yellow"]["maxHue"] = -170.f;
  const ColourTable table = tableFrom({{"colourTableProvider", definitions}});
  // (Cb, Cr) - 128 = 40 * (cos h, sin h) for h = 175, -175 and 165 degrees.
  auto at = [&](float degrees)
  {
    const float h = degToRad(degrees);
    return table.classify(150, 128 + static_cast<int>(std::lround(40.f * std::cos(h))),
                          128 + static_cast<int>(std::lround(40.f * std::sin(h))));
  };
  EXPECT_EQ(at(175.f), ColourClass::yellow);
  EXPECT_EQ(at(-175.f), ColourClass::yellow);
  EXPECT_EQ(at(180.f), ColourClass::yellow);
  EXPECT_EQ(at(165.f), ColourClass::none);
}

TEST(ColourTableProvider, BadDefinitionsAreErrorsNamingTheValue)
{
  nlohmann::json definitions = ColourClassDefinitions{};
  definitions["green"]["minY"] = 210;
  try
  {
    tableFrom({{"colourTableProvider", definitions}});
    FAIL() << "expected a ConfigError";
  }
  catch(const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("green"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("minY"), std::string::npos) << e.what();
  }
}

TEST(ColourTableProvider, ALoggedTableRebuildsTheSameTable)
{
  nlohmann::json definitions = ColourClassDefinitions{};
  definitions["achromaticChroma"] = 11.f;
  const ColourTable table = tableFrom({{"colourTableProvider", definitions}});
  const ColourTable copy = nlohmann::json(table).get<ColourTable>();
  EXPECT_EQ(copy.sectorOf, table.sectorOf);
  EXPECT_EQ(copy.classOf, table.classOf);
  EXPECT_FLOAT_EQ(copy.definitions.achromaticChroma, 11.f);
}
} // namespace tessera
