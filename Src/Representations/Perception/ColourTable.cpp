#include "Representations/Perception/ColourTable.h"

#include "Framework/Validation.h"
#include "Libs/Math/Angle.h"

#include <cmath>

namespace tessera
{
void ChromaticClass::validate() const
{
  checkRange("minHue", minHue, -180.f, 180.f);
  checkRange("maxHue", maxHue, -180.f, 180.f);
  checkNonNegative("minChroma", minChroma);
  checkRange("minY", minY, 0, 255);
  checkRange("maxY", maxY, 0, 255);
  checkNotBelow("maxY", maxY, "minY", minY);
}

void ColourClassDefinitions::validate() const
{
  checkPart("green", green);
  checkPart("yellow", yellow);
  checkPart("orange", orange);
  checkNonNegative("achromaticChroma", achromaticChroma);
  checkRange("whiteMinY", whiteMinY, 0, 256);
  checkRange("blackMaxY", blackMaxY, -1, 255);
  checkAbove("whiteMinY", whiteMinY, "blackMaxY", blackMaxY);
}

namespace
{
/** Is hue (degrees) inside the sector from `from` counter-clockwise to `to`? */
bool inSector(float hue, float from, float to)
{
  const float width = std::fmod(to - from + 720.f, 360.f);
  return std::fmod(hue - from + 720.f, 360.f) <= width;
}
} // namespace

void buildColourTable(ColourTable& table)
{
  const ColourClassDefinitions& d = table.definitions;
  d.validate();

  // Sector order is precedence: a (Cb, Cr) pair in two sectors belongs to the first.
  const ChromaticClass* chromatic[] = {&d.green, &d.yellow, &d.orange};
  const ColourClass classes[] = {ColourClass::green, ColourClass::yellow, ColourClass::orange};
  constexpr std::uint8_t achromatic = 0, none = ColourTable::sectors - 1;

  table.sectorOf.assign(65536, none);
  for(int cb = 0; cb < 256; ++cb)
    for(int cr = 0; cr < 256; ++cr)
    {
      const float dcb = static_cast<float>(cb - 128), dcr = static_cast<float>(cr - 128);
      const float chroma = std::sqrt(dcb * dcb + dcr * dcr);
      std::uint8_t sector = none;
      if(chroma < d.achromaticChroma)
        sector = achromatic;
      else
      {
        const float hue = radToDeg(std::atan2(dcr, dcb));
        for(std::uint8_t k = 0; k < 3 && sector == none; ++k)
          if(chroma >= chromatic[k]->minChroma && inSector(hue, chromatic[k]->minHue, chromatic[k]->maxHue))
            sector = static_cast<std::uint8_t>(1 + k);
      }
      table.sectorOf[static_cast<std::size_t>(cb << 8 | cr)] = sector;
    }
  for(int y = 0; y < 256; ++y)
  {
    table.classOf[static_cast<std::size_t>(achromatic << 8 | y)] = y >= d.whiteMinY   ? ColourClass::white
                                                                   : y <= d.blackMaxY ? ColourClass::black
                                                                                      : ColourClass::none;
    for(int k = 0; k < 3; ++k)
      table.classOf[static_cast<std::size_t>((1 + k) << 8 | y)] =
          y >= chromatic[k]->minY && y <= chromatic[k]->maxY ? classes[k] : ColourClass::none;
    table.classOf[static_cast<std::size_t>(none << 8 | y)] = ColourClass::none;
  }
}

void from_json(const nlohmann::json& j, ColourTable& table)
{
  table.definitions = j.value("definitions", ColourClassDefinitions{});
  buildColourTable(table);
}
} // namespace tessera
