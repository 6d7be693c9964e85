// The colour classes of the field's objects in YCbCr and a look-up table that gives a
// pixel's class in two reads: the (Cb, Cr) pair picks a chroma sector (achromatic or
// one of the coloured classes' hue sectors), the sector and Y pick the class. Built by
// the ColourTableProvider from the location's class definitions, which it carries too.
#pragma once

#include "Framework/Representation.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tessera
{
enum class ColourClass : std::uint8_t
{
  none,   // anything else: the backdrop, robots' joints, shadows
  green,  // the carpet
  white,  // lines, current-rules goals and ball patches, robots
  black,  // current-rules ball patches
  yellow, // 2012 goals
  orange  // 2012 ball
};
TESSERA_ENUM(ColourClass, {ColourClass::none, "none"}, {ColourClass::green, "green"}, {ColourClass::white, "white"},
             {ColourClass::black, "black"}, {ColourClass::yellow, "yellow"}, {ColourClass::orange, "orange"})

/**
 * A coloured class: the hue sector (degrees of atan2(Cr - 128, Cb - 128), from minHue
 * counter-clockwise to maxHue, so a sector may wrap through 180), the least chroma
 * radius sqrt((Cb - 128)^2 + (Cr - 128)^2) and the range of Y.
 */
struct ChromaticClass
{
  float minHue = 0.f;
  float maxHue = 0.f;
  float minChroma = 0.f;
  int minY = 0;
  int maxY = 255;

  /** Hues in [-180, 180] degrees, a chroma >= 0, 0 <= minY <= maxY <= 255. */
  void validate() const;
};
TESSERA_SERIALIZE(ChromaticClass, minHue, maxHue, minChroma, minY, maxY)

/** What a location's lighting makes of the field's colours (colourTableProvider.json). */
struct ColourClassDefinitions
{
  // Pure colours of the simulator's carpet, posts and ball under the scenes' lights:
  // carpet hue -125 deg, chroma 45; yellow posts hue 162, chroma 55..75; the orange ball
  // hue 139, chroma 60 (in its shade) to 113. The lab photos' greens stay below chroma
  // 15, their browns and oranges below 45.
  ChromaticClass green{-150.f, -100.f, 25.f, 40, 200};
  ChromaticClass yellow{148.f, 178.f, 30.f, 50, 255};
  ChromaticClass orange{122.f, 146.f, 52.f, 40, 255};
  float achromaticChroma = 16.f; // below this chroma radius a pixel is white, black or none
  int whiteMinY = 150;           // achromatic and at least this bright: white
  int blackMaxY = 60;            // achromatic and at most this bright: black

  /** Each class valid, a chroma >= 0, -1 <= blackMaxY < whiteMinY <= 256. */
  void validate() const;
};
TESSERA_SERIALIZE(ColourClassDefinitions, green, yellow, orange, achromaticChroma, whiteMinY, blackMaxY)

struct ColourTable
{
  ColourClassDefinitions definitions;
  // sectorOf[cb << 8 | cr]: 0 achromatic, 1 + k the k-th chromatic class, sectors - 1 none.
  static constexpr int sectors = 5;
  std::vector<std::uint8_t> sectorOf;               // 256 * 256, empty until built
  std::array<ColourClass, sectors * 256> classOf{}; // [sector << 8 | y]

  bool isBuilt() const { return sectorOf.size() == 65536; }
  ColourClass classify(int y, int cb, int cr) const
  {
    return classOf[static_cast<std::size_t>(sectorOf[static_cast<std::size_t>(cb << 8 | cr)] << 8 | y)];
  }
};

// The table follows from the definitions; a log keeps only them.
inline void to_json(nlohmann::json& j, const ColourTable& table)
{
  j = nlohmann::json{{"definitions", table.definitions}};
}
void from_json(const nlohmann::json& j, ColourTable& table);
TESSERA_REPRESENTATION_NAME(ColourTable)

/** Fills the table from table.definitions; bad definitions are a ValueError naming the value. */
void buildColourTable(ColourTable& table);
} // namespace tessera
