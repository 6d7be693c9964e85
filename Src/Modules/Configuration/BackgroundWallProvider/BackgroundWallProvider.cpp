#include "Modules/Configuration/BackgroundWallProvider/BackgroundWallProvider.h"

#include "Framework/ConfigError.h"
#include "Libs/Math/Angle.h"

#include <cmath>
#include <sstream>

namespace tessera
{
void WallRow::validate() const
{
  checkNonNegative("bottom", bottom);
  checkAbove("top", top, "bottom", bottom);
}

void CeilingRow::validate() const
{
  checkPositive("bottom", bottom);
  checkNotBelow("top", top, "bottom", bottom);
  checkRange("innerScale", innerScale, 0.f, 1.f);
  if(innerScale == 1.f)
    throw ValueError("innerScale", "must be below 1");
}

void BackgroundWallProviderParameters::validate() const
{
  if(shape == WallShape::rectangle)
    checkPositive("offset", offset); // so that the wall stands outside the carpet
  else
    checkPositive("radius", radius);
  checkPositive("tileWidth", tileWidth);
  if(rows.empty() && !ceiling.enabled)
    throw ValueError("rows", "is empty and there is no ceiling: the wall has no tiles");
  for(std::size_t r = 0; r < rows.size(); ++r)
    checkPart("rows[" + std::to_string(r) + "]", rows[r]);
  if(ceiling.enabled)
    checkPart("ceiling", ceiling);
  checkCount("depthScales", static_cast<int>(depthScales.size()), 1, maxDepths);
  for(std::size_t k = 0; k < depthScales.size(); ++k)
  {
    const std::string key = "depthScales[" + std::to_string(k) + "]";
    checkRange(key, depthScales[k], 1.f, maxDepthScale);
    if(k > 0 && !(depthScales[k] > depthScales[k - 1]))
      throw ValueError(key, "must be above the depth before it");
  }
}

namespace
{
/** The wall's outline: columns + 1 points counter-clockwise (the last repeats the first). */
std::vector<Eigen::Vector2f> outline(const BackgroundWallProviderParameters& p, const FieldDimensions& field,
                                     const std::string& origin)
{
  const auto fail = [&](const std::string& what) { throw ConfigError(origin + ": " + what); };
  // Tiles along `length` (m); a tile width that cuts the wall into more columns than any
  // camera could tell apart would only exhaust memory and time.
  const auto tilesAlong = [&](float length)
  {
    const float tiles = length / p.tileWidth;
    if(!(tiles <= static_cast<float>(BackgroundWallProviderParameters::maxTilesAlongASide)))
    {
      std::ostringstream s;
      s << "'tileWidth' " << p.tileWidth << " m: cuts the wall into more than "
        << BackgroundWallProviderParameters::maxTilesAlongASide << " tiles along a side (or half the circle)";
      fail(s.str());
    }
    return static_cast<int>(std::lround(tiles));
  };
  std::vector<Eigen::Vector2f> points;
  if(p.shape == WallShape::circle)
  {
    const float carpetCorner = std::hypot(field.carpetHalfLength(), field.carpetHalfWidth());
    // An even number of chords, centred on the +x axis so that the ring is symmetric.
    const int half = std::max(2, tilesAlong(pi * p.radius));
    const int columns = 2 * half;
    // Each tile is a flat chord; its middle must still be beyond the carpet's corner.
    if(p.radius * std::cos(pi / static_cast<float>(columns)) <= carpetCorner)
    {
      std::ostringstream s;
      s << "'radius' " << p.radius << " m: the wall's chords must stand outside the carpet, whose corners are "
        << carpetCorner << " m from the centre";
      fail(s.str());
    }
    for(int k = 0; k <= columns; ++k)
    {
      const float angle = (static_cast<float>(k % columns) - 0.5f) * 2.f * pi / static_cast<float>(columns);
      points.emplace_back(p.radius * std::cos(angle), p.radius * std::sin(angle));
    }
    return points;
  }
  const float a = field.carpetHalfLength() + p.offset;
  const float b = field.carpetHalfWidth() + p.offset;
  // The four sides counter-clockwise from the +x side's right end; opposite sides get the
  // same number of tiles, so the outline is point-symmetric.
  const int alongWidth = std::max(1, tilesAlong(2.f * b));
  const int alongLength = std::max(1, tilesAlong(2.f * a));
  const Eigen::Vector2f corners[4] = {{a, -b}, {a, b}, {-a, b}, {-a, -b}};
  const int counts[4] = {alongWidth, alongLength, alongWidth, alongLength};
  for(int side = 0; side < 4; ++side)
    for(int k = 0; k < counts[side]; ++k)
    {
      const float t = static_cast<float>(k) / static_cast<float>(counts[side]);
      points.push_back(corners[side] + t * (corners[(side + 1) % 4] - corners[side]));
    }
  points.push_back(points.front());
  return points;
}

Eigen::Vector3f at(const Eigen::Vector2f& p, float z)
{
  return {p.x(), p.y(), z};
}
} // namespace

BackgroundWall makeBackgroundWall(const BackgroundWallProviderParameters& p, const FieldDimensions& field,
                                  const std::string& origin)
{
  validateLoaded(p, origin);

  const std::vector<Eigen::Vector2f> points = outline(p, field, origin);
  BackgroundWall wall;
  wall.columns = static_cast<int>(points.size()) - 1;
  wall.rows = static_cast<int>(p.rows.size()) + (p.ceiling.enabled ? 1 : 0);
  wall.tiles.reserve(static_cast<std::size_t>(wall.rows * wall.columns));
  for(int row = 0; row < wall.rows; ++row)
    for(int column = 0; column < wall.columns; ++column)
    {
      // Seen from the field, the columns run right to left: the left edge is the next point.
      const Eigen::Vector2f& right = points[static_cast<std::size_t>(column)];
      const Eigen::Vector2f& left = points[static_cast<std::size_t>(column + 1)];
      WallTile tile;
      tile.index = row * wall.columns + column;
      tile.row = row;
      tile.column = column;
      if(row < static_cast<int>(p.rows.size()))
      {
        const WallRow& r = p.rows[static_cast<std::size_t>(row)];
        tile.corners = {at(left, r.bottom), at(right, r.bottom), at(right, r.top), at(left, r.top)};
      }
      else
      {
        const CeilingRow& c = p.ceiling;
        tile.corners = {at(left, c.bottom), at(right, c.bottom), at(c.innerScale * right, c.top),
                        at(c.innerScale * left, c.top)};
      }
      tile.centre = 0.25f * (tile.corners[0] + tile.corners[1] + tile.corners[2] + tile.corners[3]);
      wall.tiles.push_back(tile);
    }
  wall.depthScales = p.depthScales;
  return wall;
}

void BackgroundWallProvider::update()
{
  if(fieldDimensions->carpetHalfLength() == builtForHalfLength &&
     fieldDimensions->carpetHalfWidth() == builtForHalfWidth)
    return;
  const std::optional<std::filesystem::path> file = config().find("backgroundWallProvider.json");
  *backgroundWall = makeBackgroundWall(*parameters, *fieldDimensions,
                                       file ? file->string() : std::string("backgroundWallProvider parameters"));
  builtForHalfLength = fieldDimensions->carpetHalfLength();
  builtForHalfWidth = fieldDimensions->carpetHalfWidth();
}

MAKE_MODULE(BackgroundWallProvider)
} // namespace tessera
