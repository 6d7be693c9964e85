// TileProjector through a Cycle: the tile straight ahead against a hand projection, a tile
// partly out of the image dropped, tiles behind the camera, the mirror property (pose p
// sees tile i where the mirrored pose sees tile i + N/2, at the same pixels), every
// found tile checked by casting rays back through its quad, and no tile showing the field.
#include "Modules/Perception/TileProjector/TileProjector.h"
#include "Framework/Cycle.h"
#include "Modules/Configuration/BackgroundWallProvider/BackgroundWallProvider.h"
#include "Tools/Geometry/CameraChain.h"
#include "Tools/Geometry/Projection.h"

#include <gtest/gtest.h>

#include <random>

using namespace tessera;

namespace
{
/** 640 x 480 with both focal lengths exactly 320 px, for numbers by hand. */
CameraInfo simpleCamera()
{
  CameraInfo info;
  info.openingAngleWidth = 2.f * std::atan(1.f);
  info.openingAngleHeight = 2.f * std::atan(0.75f);
  return info;
}

CameraMatrix levelCamera(float height)
{
  CameraMatrix m;
  m.pose = Eigen::Translation3f(0.f, 0.f, height);
  m.isValid = true;
  return m;
}

/** 2012 field; a rectangle 0.3 m beyond the carpet (8 x 6 m), 1.2 m tiles, one row 0.5 .. 1.5 m: 24
 * columns. */
BackgroundWallProviderParameters handWall()
{
  BackgroundWallProviderParameters p;
  p.offset = 0.3f;
  p.tileWidth = 1.2f;
  p.rows = {WallRow{0.5f, 1.5f}};
  return p;
}

class TileProjectorTest : public ::testing::Test
{
protected:
  explicit TileProjectorTest(const BackgroundWallProviderParameters& wall = handWall())
      : cycle(configWith(wall),
              ModulesConfig{{"CameraMatrix", "CameraInfo", "RobotPose", "FieldDimensions", "BackgroundModel"},
                            {{"BackgroundWall", "BackgroundWallProvider"}, {"BackgroundTiles", "TileProjector"}}})
  {
    cycle.blackboard().provide<CameraInfo>() = simpleCamera();
    cycle.blackboard().provide<CameraMatrix>() = levelCamera(0.5f);
  }

  static Config configWith(const BackgroundWallProviderParameters& wall)
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    config.setOverride("backgroundWallProvider", nlohmann::json(wall));
    config.setOverride("tileProjector", nlohmann::json{{"minTilePixels", 10}, {"imageMargin", 0}, {"minDepth", 0.1}});
    return config;
  }

  const BackgroundTiles& project(const Pose2f& pose, bool valid = true)
  {
    RobotPose& robotPose = cycle.blackboard().provide<RobotPose>();
    robotPose.pose = pose;
    robotPose.isValid = valid;
    cycle.run();
    return cycle.blackboard().get<BackgroundTiles>();
  }

  const VisibleTile* find(const BackgroundTiles& tiles, int index)
  {
    for(const VisibleTile& t : tiles.tiles)
      if(t.index == index)
        return &t;
    return nullptr;
  }

  Cycle cycle;
};
} // namespace

TEST_F(TileProjectorTest, TileStraightAheadMatchesAHandProjection)
{
  // Robot at the centre facing the opponent goal, camera level 0.5 m up. Tile 2 spans
  // y in [-0.6, 0.6] at x = 4, z in [0.5, 1.5]:
  //   u = 320 - 320 * y / 4 = 272 (left) and 368 (right),
  //   v = 240 - 320 * (z - 0.5) / 4 = 240 (bottom) and 160 (top).
  const BackgroundTiles& tiles = project(Pose2f(0.f, 0.f, 0.f));
  ASSERT_TRUE(tiles.isValid);
  const VisibleTile* t = find(tiles, 2);
  ASSERT_NE(t, nullptr);
  const Eigen::Vector2f expected[4] = {{272.f, 240.f}, {368.f, 240.f}, {368.f, 160.f}, {272.f, 160.f}};
  for(std::size_t k = 0; k < 4; ++k)
  {
    EXPECT_NEAR(t->quad[k].x(), expected[k].x(), 1e-3f);
    EXPECT_NEAR(t->quad[k].y(), expected[k].y(), 1e-3f);
  }
  EXPECT_NEAR(t->bearing, 0.f, 1e-6f);
  EXPECT_NEAR(t->distance, 4.f, 1e-5f);
  EXPECT_EQ(t->row, 0);
  EXPECT_EQ(t->column, 2);
  // The neighbours: tile 1 spans y in [-1.8, -0.6] (u 368 .. 464), tile 3 y in [0.6, 1.8]
  // (u 176 .. 272); tiles 0 and 4 reach u = 320 -+ 320 * 3 / 4 = 560 / 80, still inside.
  // Tile 5 starts the side wall, from x = 4 to 2.857 at y = 3: u = 320 - 320 * 3 / 2.857 < 0: out.
  ASSERT_EQ(tiles.tiles.size(), 5u);
  for(std::size_t i = 0; i < 5; ++i)
    EXPECT_EQ(tiles.tiles[i].index, static_cast<int>(i)); // by bearing: right (tile 0) to left
  EXPECT_NEAR(find(tiles, 3)->quad[1].x(), 272.f, 1e-3f);
  EXPECT_NEAR(find(tiles, 3)->quad[0].x(), 176.f, 1e-3f);
}

TEST_F(TileProjectorTest, PartlyVisibleTilesAreDropped)
{
  // Turned 45 deg to the right, tile 2's corners lie at bearings 45 deg -+ atan(0.6 / 4):
  // u = 320 - 320 tan(53.53 deg) = -112 on its left edge: dropped. Turned 30 deg: u from
  // 320 - 320 tan(38.53 deg) = 65.3 to 320 - 320 tan(21.47 deg) = 194.1: kept.
  EXPECT_EQ(find(project(Pose2f(-pi / 4.f, 0.f, 0.f)), 2), nullptr);
  const VisibleTile* t = find(project(Pose2f(-pi / 6.f, 0.f, 0.f)), 2);
  ASSERT_NE(t, nullptr);
  EXPECT_NEAR(t->quad[0].x(), 320.f - 320.f * std::tan(pi / 6.f + std::atan(0.15f)), 1e-2f);
  EXPECT_NEAR(t->quad[1].x(), 320.f - 320.f * std::tan(pi / 6.f - std::atan(0.15f)), 1e-2f);
  EXPECT_NEAR(t->bearing, pi / 6.f, 1e-5f);
  // Pitched down so far that the tiles' tops leave the image at the top: 320 tan(pitch)
  // above the centre is the horizon; the tops are 80 px above it.
  CameraMatrix pitched = levelCamera(0.5f);
  pitched.pose.rotate(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitY()));
  cycle.blackboard().provide<CameraMatrix>() = pitched;
  EXPECT_TRUE(project(Pose2f(0.f, 0.f, 0.f)).tiles.empty());
}

TEST_F(TileProjectorTest, NothingBehindTheCamera)
{
  // Facing the own goal from x = 3.5, only 0.5 m from the +x wall behind: the +x tiles
  // (columns 0 .. 4) are behind the camera; the -x wall (columns 12 .. 16) is 7.5 m ahead.
  const BackgroundTiles& tiles = project(Pose2f(pi, 3.5f, 0.f));
  int ahead = 0;
  for(const VisibleTile& t : tiles.tiles)
  {
    EXPECT_GT(t.column, 4);
    EXPECT_LT(std::abs(t.bearing), pi / 2.f);
    ahead += t.column >= 12 && t.column <= 16;
  }
  EXPECT_EQ(ahead, 5);
}

TEST_F(TileProjectorTest, InvalidPoseOrCameraGivesNothingValid)
{
  EXPECT_FALSE(project(Pose2f(), false).isValid);
  EXPECT_TRUE(project(Pose2f(), false).tiles.empty());
  cycle.blackboard().provide<CameraMatrix>().camera = CameraId::lower; // but CameraInfo is the upper camera's
  EXPECT_FALSE(project(Pose2f()).isValid);
  cycle.blackboard().provide<CameraMatrix>().camera = CameraId::upper;
  EXPECT_TRUE(project(Pose2f()).isValid);
  cycle.blackboard().provide<CameraMatrix>().isValid = false;
  EXPECT_FALSE(project(Pose2f()).isValid);
}

namespace
{
/** Random but plausible robot poses and NAO camera matrices. */
struct Scene
{
  Pose2f pose;
  CameraMatrix camera;
};

Scene randomScene(std::mt19937& rng)
{
  std::uniform_real_distribution<float> x(-3.f, 3.f), y(-2.f, 2.f), angle(-pi, pi), yaw(-1.f, 1.f), pitch(-0.4f, 0.4f);
  Scene s;
  s.pose = Pose2f(angle(rng), x(rng), y(rng));
  s.camera.pose = cameraPoseInRobot(Eigen::Isometry3f(Eigen::Translation3f(0.f, 0.f, 0.3f)), yaw(rng), pitch(rng), {},
                                    {}, CameraId::upper);
  s.camera.isValid = true;
  return s;
}

class TileProjectorRingTest : public TileProjectorTest
{
protected:
  TileProjectorRingTest() : TileProjectorTest(ringWall()) { cycle.blackboard().provide<CameraInfo>() = CameraInfo{}; }
  static BackgroundWallProviderParameters ringWall()
  {
    BackgroundWallProviderParameters p;
    p.offset = 0.5f;
    p.tileWidth = 0.6f;
    p.rows = {WallRow{0.1f, 0.9f}, WallRow{0.9f, 1.7f}};
    p.ceiling = CeilingRow{true, 1.7f, 2.5f, 0.7f};
    return p;
  }
};
} // namespace

TEST_F(TileProjectorRingTest, MirroredPoseSeesTheMirrorTilesAtTheSamePixels)
{
  std::mt19937 rng(42);
  const BackgroundWall& wall = cycle.blackboard().get<BackgroundWall>();
  int seen = 0, ceiling = 0;
  for(int k = 0; k < 100; ++k)
  {
    const Scene s = randomScene(rng);
    cycle.blackboard().provide<CameraMatrix>() = s.camera;
    const BackgroundTiles original = project(s.pose);
    const BackgroundTiles& mirrored = project(s.pose.mirrored());
    ASSERT_EQ(original.tiles.size(), mirrored.tiles.size());
    for(std::size_t i = 0; i < original.tiles.size(); ++i)
    {
      const VisibleTile& a = original.tiles[i];
      const VisibleTile& b = mirrored.tiles[i];
      EXPECT_EQ(b.index, wall.mirrorIndex(a.index));
      EXPECT_NEAR(a.bearing, b.bearing, 1e-4f);
      for(std::size_t c = 0; c < 4; ++c)
      {
        EXPECT_NEAR(a.quad[c].x(), b.quad[c].x(), 2e-2f);
        EXPECT_NEAR(a.quad[c].y(), b.quad[c].y(), 2e-2f);
      }
    }
    seen += static_cast<int>(original.tiles.size());
    for(const VisibleTile& t : original.tiles)
      ceiling += t.row == 2;
  }
  EXPECT_GT(seen, 300);
  EXPECT_GT(ceiling, 20); // the ceiling's inner edge is over the carpet, but above the camera
}

TEST_F(TileProjectorRingTest, RaysBackThroughEachQuadHitItsTile)
{
  // Independent of the forward projection: cast the ray through points inside each quad
  // and intersect it with the tile's plane; the hit must lie within the tile. Its pixels
  // must not see the field either: a ray that descends meets the ground off the carpet.
  std::mt19937 rng(9);
  const BackgroundWall& wall = cycle.blackboard().get<BackgroundWall>();
  const FieldDimensions field;
  const CameraInfo info;
  for(int k = 0; k < 100; ++k)
  {
    const Scene s = randomScene(rng);
    cycle.blackboard().provide<CameraMatrix>() = s.camera;
    const BackgroundTiles& tiles = project(s.pose);
    float lastBearing = -pi;
    for(const VisibleTile& t : tiles.tiles)
    {
      EXPECT_GE(t.bearing, lastBearing);
      lastBearing = t.bearing;
      const WallTile& tile = wall.tiles[static_cast<std::size_t>(t.index)];
      const Eigen::Vector3f e1 = tile.corners[1] - tile.corners[0], e2 = tile.corners[3] - tile.corners[0];
      const Eigen::Vector3f normal = e1.cross(e2).normalized();
      for(const Eigen::Vector2f& pixel :
          {Eigen::Vector2f(0.25f * (t.quad[0] + t.quad[1] + t.quad[2] + t.quad[3])),
           Eigen::Vector2f(0.9f * t.quad[0] + 0.1f * t.quad[2]), Eigen::Vector2f(0.9f * t.quad[1] + 0.1f * t.quad[3])})
      {
        Ray ray = imageToRay(pixel, s.camera, info); // robot frame -> field frame
        const Eigen::Vector2f origin = s.pose * Eigen::Vector2f(ray.origin.head<2>());
        const Eigen::Vector2f direction = s.pose.rotationMatrix() * ray.direction.head<2>();
        ray.origin << origin, ray.origin.z();
        ray.direction << direction, ray.direction.z();
        const float distance = normal.dot(tile.corners[0] - ray.origin) / normal.dot(ray.direction);
        ASSERT_GT(distance, 0.f);
        const Eigen::Vector3f hit = ray.origin + distance * ray.direction;
        // Inside a planar convex quad: on the inner side of all four edges.
        for(std::size_t c = 0; c < 4; ++c)
        {
          const Eigen::Vector3f edge = tile.corners[(c + 1) % 4] - tile.corners[c];
          EXPECT_GT(edge.cross(hit - tile.corners[c]).dot(normal), -1e-3f) << "tile " << t.index;
        }
        if(ray.direction.z() < 0.f)
        {
          const Eigen::Vector3f ground = ray.origin - ray.origin.z() / ray.direction.z() * ray.direction;
          EXPECT_TRUE(std::abs(ground.x()) > field.carpetHalfLength() ||
                      std::abs(ground.y()) > field.carpetHalfWidth());
        }
      }
    }
  }
}

TEST_F(TileProjectorTest, TilesThatWouldShowTheFieldAreNeverProjected)
{
  // A hand-made wall in front of a level camera 0.5 m up (carpet edge at x = 3.7):
  //  tile 0 at x = 2, z 0.1 .. 1.1: the ray to its bottom corners meets the ground at
  //    2 * 0.5 / 0.4 = 2.5 m, on the carpet: dropped;
  //  tile 1 at x = 3.8, z 0.1 .. 1.1: meets it at 4.75 m, off the carpet: kept;
  //  tile 2 at x = 3.8, z -0.2 .. 0.8: below the ground, meets it at 3.8 * 0.5 / 0.7 = 2.71 m: dropped;
  //  tile 3 at x = 2, z 0.5 .. 1.5: on the carpet but never below the camera, so its pixels
  //    are at or above the horizon and show what lies beyond: kept.
  Cycle local(
      Config::fromRoot(TESSERA_SOURCE_DIR "/Config"),
      ModulesConfig{{"CameraMatrix", "CameraInfo", "RobotPose", "FieldDimensions", "BackgroundWall", "BackgroundModel"},
                    {{"BackgroundTiles", "TileProjector"}}});
  BackgroundWall& wall = local.blackboard().provide<BackgroundWall>();
  wall.rows = 1;
  wall.columns = 4;
  const auto tileAt = [](int index, float x, float bottom)
  {
    WallTile t;
    t.index = t.column = index;
    t.corners = {Eigen::Vector3f(x, 0.5f, bottom), Eigen::Vector3f(x, -0.5f, bottom),
                 Eigen::Vector3f(x, -0.5f, bottom + 1.f), Eigen::Vector3f(x, 0.5f, bottom + 1.f)};
    t.centre = Eigen::Vector3f(x, 0.f, bottom + 0.5f);
    return t;
  };
  wall.tiles = {tileAt(0, 2.f, 0.1f), tileAt(1, 3.8f, 0.1f), tileAt(2, 3.8f, -0.2f), tileAt(3, 2.f, 0.5f)};
  local.blackboard().provide<CameraInfo>() = simpleCamera();
  local.blackboard().provide<CameraMatrix>() = levelCamera(0.5f);
  local.blackboard().provide<RobotPose>().isValid = true;
  local.run();
  const BackgroundTiles& tiles = local.blackboard().get<BackgroundTiles>();
  ASSERT_EQ(tiles.tiles.size(), 2u);
  EXPECT_EQ(tiles.tiles[0].index + tiles.tiles[1].index, 1 + 3);
}

namespace
{
BackgroundWallProviderParameters handWallOfTwoDepths()
{
  BackgroundWallProviderParameters p = handWall();
  p.depthScales = {1.f, 2.f};
  return p;
}

class TileProjectorDepthTest : public TileProjectorTest
{
protected:
  TileProjectorDepthTest() : TileProjectorTest(handWallOfTwoDepths())
  {
    // The knowledge base keeps column 2 at twice its distance, every other column as set up.
    BackgroundModel& model = cycle.blackboard().provide<BackgroundModel>();
    model.rows = 1;
    model.columns = 24;
    model.depthScales = {1.f, 2.f};
    model.columnDepth.assign(24, 0);
    model.columnDepth[2] = 1;
  }

  static const VisibleTile* findIn(const std::vector<VisibleTile>& tiles, int index)
  {
    for(const VisibleTile& t : tiles)
      if(t.index == index)
        return &t;
    return nullptr;
  }
};
} // namespace

TEST_F(TileProjectorDepthTest, AColumnStandsAtTheDepthTheKnowledgeBaseKeeps)
{
  // Tile 2 at twice its distance: y in [-1.2, 1.2] at x = 8, z still 0.5 .. 1.5:
  //   u = 320 - 320 * y / 8 = 272 and 368 (the same width in the image), v = 240 - 320 * (z - 0.5) / 8 = 240, 200.
  const BackgroundTiles& tiles = project(Pose2f(0.f, 0.f, 0.f));
  const VisibleTile* t = find(tiles, 2);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->depth, 1);
  const Eigen::Vector2f expected[4] = {{272.f, 240.f}, {368.f, 240.f}, {368.f, 200.f}, {272.f, 200.f}};
  for(std::size_t k = 0; k < 4; ++k)
  {
    EXPECT_NEAR(t->quad[k].x(), expected[k].x(), 1e-3f);
    EXPECT_NEAR(t->quad[k].y(), expected[k].y(), 1e-3f);
  }
  EXPECT_NEAR(t->distance, 8.f, 1e-5f);
  // Its neighbour stays where it is set up: tile 3 spans y in [0.6, 1.8] at x = 4, v from 240 to 160.
  ASSERT_NE(find(tiles, 3), nullptr);
  EXPECT_EQ(find(tiles, 3)->depth, 0);
  EXPECT_NEAR(find(tiles, 3)->quad[2].y(), 160.f, 1e-3f);
}

TEST_F(TileProjectorDepthTest, ProbesShowTheOtherColumnsAtEachDepthInTurn)
{
  // Frame 1 probes depth 0: only column 2 stands elsewhere, so it alone is probed, as set up
  // (v from 240 to 160, as in the hand projection of the wall as set up).
  const BackgroundTiles& first = project(Pose2f(0.f, 0.f, 0.f));
  EXPECT_EQ(first.probeDepths, std::vector<int>{0});
  ASSERT_EQ(first.probes.size(), 1u);
  EXPECT_EQ(first.probes[0].index, 2);
  EXPECT_NEAR(first.probes[0].quad[2].y(), 160.f, 1e-3f);
  // Frame 2 probes depth 1: every column but 2, at twice its distance. Tile 1 (y in [-1.8, -0.6])
  // becomes y in [-3.6, -1.2] at x = 8: u = 320 + 320 * 3.6 / 8 = 464 and 368. Tiles 0 and 4 reach
  // |y| = 6 at x = 8, u = 320 -+ 240: inside; so the probes are tiles 0, 1, 3, 4, by bearing.
  const BackgroundTiles& second = project(Pose2f(0.f, 0.f, 0.f));
  EXPECT_EQ(second.probeDepths, std::vector<int>{1});
  ASSERT_EQ(second.probes.size(), 4u);
  EXPECT_EQ(findIn(second.probes, 2), nullptr);
  const VisibleTile* t = findIn(second.probes, 1);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->depth, 1);
  EXPECT_NEAR(t->quad[0].x(), 368.f, 1e-3f);
  EXPECT_NEAR(t->quad[1].x(), 464.f, 1e-3f);
  EXPECT_EQ(second.probes.front().index, 0);
  // The tiles themselves do not change with the probes.
  EXPECT_EQ(second.tiles.size(), 5u);
  EXPECT_EQ(project(Pose2f(0.f, 0.f, 0.f)).probeDepths, std::vector<int>{0});
}

TEST_F(TileProjectorTest, AWallOfOneDepthIsNeverProbed)
{
  for(int frame = 0; frame < 3; ++frame)
  {
    const BackgroundTiles& tiles = project(Pose2f(0.f, 0.f, 0.f));
    EXPECT_TRUE(tiles.probeDepths.empty());
    EXPECT_TRUE(tiles.probes.empty());
  }
}
