// BackgroundWallProvider: tile counts and corners worked out by hand for a rectangle and
// a circle, point symmetry (tile i + N/2 is tile i turned by 180 deg), rows and the
// ceiling, and errors for walls that would not stand outside the carpet.
#include "Modules/Configuration/BackgroundWallProvider/BackgroundWallProvider.h"
#include "Framework/ConfigError.h"
#include "Framework/Cycle.h"
#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

using namespace tessera;

namespace
{
void expectNear(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float tolerance = 1e-5f)
{
  EXPECT_NEAR(a.x(), b.x(), tolerance);
  EXPECT_NEAR(a.y(), b.y(), tolerance);
  EXPECT_NEAR(a.z(), b.z(), tolerance);
}

void expectPointSymmetric(const BackgroundWall& wall)
{
  ASSERT_EQ(wall.columns % 2, 0);
  ASSERT_EQ(wall.size(), wall.rows * wall.columns);
  for(const WallTile& tile : wall.tiles)
  {
    const WallTile& mirror = wall.tiles[static_cast<std::size_t>(wall.mirrorIndex(tile.index))];
    EXPECT_EQ(mirror.row, tile.row);
    EXPECT_EQ(mirror.column, (tile.column + wall.columns / 2) % wall.columns);
    for(std::size_t k = 0; k < 4; ++k)
      expectNear(mirror.corners[k], {-tile.corners[k].x(), -tile.corners[k].y(), tile.corners[k].z()}, 1e-4f);
  }
}

bool isPlanar(const WallTile& t)
{
  const Eigen::Vector3f n = (t.corners[1] - t.corners[0]).cross(t.corners[3] - t.corners[0]);
  return std::abs(n.normalized().dot(t.corners[2] - t.corners[0])) < 1e-5f;
}

BackgroundWallProviderParameters rectangle(float offset, float width)
{
  BackgroundWallProviderParameters p;
  p.offset = offset;
  p.tileWidth = width;
  p.rows = {WallRow{0.5f, 1.5f}};
  return p;
}
} // namespace

TEST(BackgroundWallProvider, RectangleAroundThe2012Field)
{
  // Carpet 7.4 x 5.4 m; 0.3 m beyond it the wall is 8 x 6 m: 6 / 1.2 = 5 tiles on each
  // short side, 8 / 1.2 = 6.67 -> 7 on each long side, 24 in all.
  const BackgroundWall wall = makeBackgroundWall(rectangle(0.3f, 1.2f), FieldDimensions{});
  EXPECT_EQ(wall.rows, 1);
  EXPECT_EQ(wall.columns, 24);
  // Column 0 starts at (4, -3); column 2 is the one straight behind the opponent goal,
  // from y = -0.6 (right, seen from the field) to 0.6 (left).
  const WallTile& ahead = wall.tile(0, 2);
  expectNear(ahead.corners[0], {4.f, 0.6f, 0.5f});
  expectNear(ahead.corners[1], {4.f, -0.6f, 0.5f});
  expectNear(ahead.corners[2], {4.f, -0.6f, 1.5f});
  expectNear(ahead.corners[3], {4.f, 0.6f, 1.5f});
  expectNear(ahead.centre, {4.f, 0.f, 1.f});
  // Column 5 is the first on the +y side, from x = 4 to 4 - 8 / 7.
  expectNear(wall.tile(0, 5).corners[1], {4.f, 3.f, 0.5f});
  expectNear(wall.tile(0, 5).corners[0], {4.f - 8.f / 7.f, 3.f, 0.5f});
  expectPointSymmetric(wall);
  for(const WallTile& t : wall.tiles)
    EXPECT_TRUE(isPlanar(t));
}

TEST(BackgroundWallProvider, RectangleAroundTheCurrentField)
{
  // 9 x 6 m, border 0.7: carpet 10.4 x 7.4; 0.5 m beyond: 11.4 x 8.4; tiles of 0.5 m:
  // 8.4 / 0.5 = 16.8 -> 17 and 11.4 / 0.5 = 22.8 -> 23: 80 columns.
  FieldDimensions field;
  field.fieldLength = 9.f;
  field.fieldWidth = 6.f;
  const BackgroundWall wall = makeBackgroundWall(rectangle(0.5f, 0.5f), field);
  EXPECT_EQ(wall.columns, 80);
  expectPointSymmetric(wall);
}

TEST(BackgroundWallProvider, Circle)
{
  // Radius 6, tiles of 0.5 m: pi * 6 / 0.5 = 37.7 -> 38 a half, 76 chords; column 0 is
  // centred on the +x axis, its corners at -+pi / 76.
  BackgroundWallProviderParameters p;
  p.shape = WallShape::circle;
  p.radius = 6.f;
  p.tileWidth = 0.5f;
  p.rows = {WallRow{0.f, 1.f}, WallRow{1.f, 2.f}};
  const BackgroundWall wall = makeBackgroundWall(p, FieldDimensions{});
  EXPECT_EQ(wall.columns, 76);
  EXPECT_EQ(wall.rows, 2);
  const float a = pi / 76.f;
  expectNear(wall.tile(1, 0).corners[0], {6.f * std::cos(a), 6.f * std::sin(a), 1.f});
  expectNear(wall.tile(1, 0).corners[2], {6.f * std::cos(a), -6.f * std::sin(a), 2.f});
  EXPECT_EQ(wall.tile(1, 3).index, 76 + 3);
  expectPointSymmetric(wall);
}

TEST(BackgroundWallProvider, CeilingRowLeansInwards)
{
  BackgroundWallProviderParameters p = rectangle(0.3f, 1.2f);
  p.ceiling = CeilingRow{true, 1.5f, 2.5f, 0.5f};
  const BackgroundWall wall = makeBackgroundWall(p, FieldDimensions{});
  EXPECT_EQ(wall.rows, 2);
  // Outer edge on the wall's top at 1.5 m, inner edge at half the outline, 2.5 m up.
  const WallTile& t = wall.tile(1, 2);
  expectNear(t.corners[0], {4.f, 0.6f, 1.5f});
  expectNear(t.corners[1], {4.f, -0.6f, 1.5f});
  expectNear(t.corners[2], {2.f, -0.3f, 2.5f});
  expectNear(t.corners[3], {2.f, 0.3f, 2.5f});
  for(const WallTile& tile : wall.tiles)
    EXPECT_TRUE(isPlanar(tile));
  expectPointSymmetric(wall);
}

TEST(BackgroundWallProvider, RejectsWallsThatWouldShowTheField)
{
  const auto message = [](const BackgroundWallProviderParameters& p)
  {
    try
    {
      makeBackgroundWall(p, FieldDimensions{}, "backgroundWallProvider.json");
    }
    catch(const ConfigError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(rectangle(0.f, 1.f)).find("'offset'"), std::string::npos);
  BackgroundWallProviderParameters p = rectangle(0.3f, 1.f);
  p.rows = {WallRow{0.5f, 1.5f}, WallRow{1.f, 1.f}};
  EXPECT_NE(message(p).find("'rows[1].top'"), std::string::npos);
  p.rows = {WallRow{-0.1f, 1.f}};
  EXPECT_NE(message(p).find("'rows[0].bottom'"), std::string::npos);
  p = rectangle(0.3f, 0.f);
  EXPECT_NE(message(p).find("'tileWidth'"), std::string::npos);
  // The 2012 carpet's corners are hypot(3.7, 2.7) = 4.58 m out: a circle of 4.5 m cuts it.
  p.shape = WallShape::circle;
  p.tileWidth = 0.5f;
  p.radius = 4.5f;
  EXPECT_NE(message(p).find("'radius'"), std::string::npos);
  EXPECT_NE(message(p).find("backgroundWallProvider.json"), std::string::npos);
}

TEST(BackgroundWallProvider, TilesTooNarrowForMemoryAreAnError)
{
  // 1e-9 m tiles would cut the 2012 wall (7.4 + 1 m by 5.4 + 1 m) into billions of tiles a side.
  BackgroundWallProviderParameters p = rectangle(0.5f, 1e-9f);
  std::string e;
  try
  {
    makeBackgroundWall(p, FieldDimensions{}, "backgroundWallProvider.json");
  }
  catch(const ConfigError& error)
  {
    e = error.what();
  }
  EXPECT_EQ(e, "backgroundWallProvider.json: 'tileWidth' 1e-09 m: cuts the wall into more than 1000 tiles along a "
               "side (or half the circle)");
  p.shape = WallShape::circle;
  EXPECT_THROW(makeBackgroundWall(p, FieldDimensions{}), ConfigError);
  // 1 cm tiles: 840 along the length, 640 along the width, within the bound.
  p = rectangle(0.5f, 0.01f);
  EXPECT_EQ(makeBackgroundWall(p, FieldDimensions{}).columns, 2 * (840 + 640));
}

TEST(BackgroundWallProvider, ThroughACycleWithParametersFromConfig)
{
  Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
  config.setOverride("backgroundWallProvider", nlohmann::json{{"offset", 0.3}, {"tileWidth", 1.2}});
  Cycle cycle(config, ModulesConfig{{"FieldDimensions"}, {{"BackgroundWall", "BackgroundWallProvider"}}});
  cycle.run();
  EXPECT_EQ(cycle.blackboard().get<BackgroundWall>().columns, 24);
  // A bigger field: the wall follows.
  cycle.blackboard().provide<FieldDimensions>().fieldLength = 9.f;
  cycle.blackboard().provide<FieldDimensions>().fieldWidth = 6.f;
  cycle.run();
  // 11 x 8 m wall: 8 / 1.2 = 6.67 -> 7 and 11 / 1.2 = 9.17 -> 9: 32 columns.
  EXPECT_EQ(cycle.blackboard().get<BackgroundWall>().columns, 32);
}

TEST(BackgroundWallProvider, DefaultWallAroundTheCurrentField)
{
  // Locations/Hall2024's 9 x 6 m field with the wall of Locations/Default (0.5 m beyond the
  // carpet, 0.5 m tiles): 80 columns, as worked out above.
  const ConfigSelection hall{"Default", "Hall2024", "Default"};
  Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config", hall);
  config.setOverride("backgroundWallProvider",
                     readJsonFile(TESSERA_SOURCE_DIR "/Config/Locations/Default/backgroundWallProvider.json"));
  Cycle cycle(config, ModulesConfig{{},
                                    {{"FieldDimensions", "ConfigurationDataProvider"},
                                     {"BackgroundWall", "BackgroundWallProvider"}}});
  cycle.run();
  EXPECT_FLOAT_EQ(cycle.blackboard().get<FieldDimensions>().carpetHalfLength(), 5.2f);
  EXPECT_EQ(cycle.blackboard().get<FieldDimensions>().goalColour, GoalColour::white);
  EXPECT_EQ(cycle.blackboard().get<BackgroundWall>().columns, 80);
  EXPECT_EQ(cycle.blackboard().get<BackgroundWall>().rows, 1);
}

TEST(BackgroundWallProvider, EveryShippedLocationsWallStandsOutsideItsCarpet)
{
  int locations = 0;
  for(const auto& entry : std::filesystem::directory_iterator(TESSERA_SOURCE_DIR "/Config/Locations"))
  {
    if(!entry.is_directory())
      continue;
    ++locations;
    SCOPED_TRACE(entry.path().string());
    Cycle cycle(
        Config::fromRoot(TESSERA_SOURCE_DIR "/Config", {"Default", entry.path().filename().string(), "Default"}),
        ModulesConfig{
            {}, {{"FieldDimensions", "ConfigurationDataProvider"}, {"BackgroundWall", "BackgroundWallProvider"}}});
    cycle.run();
    const FieldDimensions& field = cycle.blackboard().get<FieldDimensions>();
    const BackgroundWall& wall = cycle.blackboard().get<BackgroundWall>();
    EXPECT_GT(wall.size(), 0);
    expectPointSymmetric(wall);
    // Corners lower than a standing NAO's upper camera (0.58 m) must stand off the carpet,
    // or tiles would show the field; higher ones (a ceiling's inner edge) may be above it.
    for(const WallTile& tile : wall.tiles)
      for(const Eigen::Vector3f& c : tile.corners)
      {
        EXPECT_GE(c.z(), 0.f);
        EXPECT_TRUE(c.z() > 0.6f || std::abs(c.x()) > field.carpetHalfLength() ||
                    std::abs(c.y()) > field.carpetHalfWidth());
      }
  }
  EXPECT_GE(locations, 2);
}
