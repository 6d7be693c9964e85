// The background tiles on rendered frames of Scenes/Lab2012.json (issue 4): the tiles that
// TileProjector finds lie above the field in the image as the image itself shows it (the
// rendered carpet's top edge, found by scanning the pixels, not by the camera model), and
// opposite walls, seen at the same pixels from mirrored poses, have different histograms.
#include "Framework/Cycle.h"
#include "Libs/Colour/HistogramDistance.h"
#include "Platform/Sim/SimulatedRobot.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/TileHistograms.h"
#include "Simulator/Scene.h"

#include <gtest/gtest.h>

namespace tessera
{
namespace
{
struct RenderedTiles
{
  Image image;
  BackgroundTiles tiles;
  TileHistograms histograms;
};

/** One upper-camera frame of robot 1:1 at `pose` (global frame = team 1's) with the Lab2012 location. */
RenderedTiles render(const Pose2f& pose, float headYaw)
{
  const Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  World world(scene);
  Renderer renderer(scene);
  const int index = world.findRobot(1, 1);
  world.placeRobot(index, pose);
  world.robots()[static_cast<std::size_t>(index)].headYaw = headYaw;
  Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config", {"Default", "Lab2012", "Oracle"});
  config.setOverride("backgroundMatcher", {{"loadModel", false}, {"saveModel", false}});
  const ModulesConfig modules = ModulesConfig::load(config);
  Cycle cycle(config, modules);
  SimulatedRobot robot(world, renderer, index, cycle.blackboard().get<CameraIntrinsics>());
  robot.writeFrame(cycle.blackboard(), CameraId::upper);
  cycle.run();
  return {cycle.blackboard().get<Image>(), cycle.blackboard().get<BackgroundTiles>(),
          cycle.blackboard().get<TileHistograms>()};
}

bool isCarpet(const Image& image, int x, int y, std::uint8_t u, std::uint8_t v)
{
  return std::abs(image.u(x, y) - u) < 12 && std::abs(image.v(x, y) - v) < 12;
}
} // namespace

TEST(BackgroundTilesLab2012, TilesLieAboveTheRenderedField)
{
  // Standing in the own half looking along the field: the bottom of the image is carpet.
  const RenderedTiles frame = render(Pose2f(0.f, -1.5f, 0.3f), 0.f);
  ASSERT_TRUE(frame.tiles.isValid);
  ASSERT_GE(frame.tiles.tiles.size(), 4u);
  const Image& image = frame.image;
  const std::uint8_t carpetU = image.u(image.width / 2, image.height - 1);
  const std::uint8_t carpetV = image.v(image.width / 2, image.height - 1);
  ASSERT_LT(carpetU, 128); // green: Cb and Cr below neutral
  ASSERT_LT(carpetV, 128);
  for(const VisibleTile& tile : frame.tiles.tiles)
    for(const Eigen::Vector2f& corner : tile.quad)
    {
      const int x = std::clamp(static_cast<int>(corner.x()), 0, image.width - 1);
      // The carpet's top edge in this column: scan up from the bottom while it is carpet
      // (lines and robots interrupt it briefly, so a short gap does not end it).
      int top = image.height - 1, gap = 0;
      for(int y = image.height - 1; y >= 0 && gap < 25; --y)
        if(isCarpet(image, x, y, carpetU, carpetV))
        {
          top = y;
          gap = 0;
        }
        else
          ++gap;
      EXPECT_LT(corner.y(), static_cast<float>(top)) << "tile " << tile.index << " corner at x " << x
                                                     << " reaches the carpet (its top edge is at y " << top << ")";
    }
}

TEST(BackgroundTilesLab2012, OppositeWallsLookDifferent)
{
  // Mirrored poses see tile i and tile i + N/2 at the same pixels (the point symmetry);
  // what differs is the background behind them, which is what the compass uses.
  const Pose2f pose(0.4f, -0.8f, 0.5f);
  const RenderedTiles here = render(pose, 0.f);
  const RenderedTiles there = render(pose.mirrored(), 0.f);
  ASSERT_EQ(here.tiles.tiles.size(), there.tiles.tiles.size());
  ASSERT_GE(here.tiles.tiles.size(), 4u);
  float sum = 0.f;
  for(std::size_t i = 0; i < here.tiles.tiles.size(); ++i)
  {
    EXPECT_NEAR((here.tiles.tiles[i].quad[0] - there.tiles.tiles[i].quad[0]).norm(), 0.f, 0.5f);
    sum += l1Distance(here.histograms.histograms[i], there.histograms.histograms[i]);
  }
  const float mean = sum / static_cast<float>(here.tiles.tiles.size());
  // l1 is in [0, 2]; the same background would give about 0 at the same pixels.
  EXPECT_GT(mean, 0.3f) << "opposite walls' histograms barely differ";
}
} // namespace tessera
