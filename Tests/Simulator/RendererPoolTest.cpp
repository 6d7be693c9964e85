// RendererPool: every job of a batch runs once, on one of the pool's renderers, and a view
// drawn on a worker thread is bit for bit the one a renderer in this thread draws; a job's
// exception reaches the caller (the lowest index's when several throw) and the pool goes on.
#include "Simulator/RendererPool.h"
#include "Representations/Infrastructure/Image.h"
#include "Simulator/World.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace tessera
{
TEST(RendererPool, RunsEachJobOnceAndDrawsWhatOneRendererDraws)
{
  const Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  World world(scene);
  for(int i = 0; i < 50; ++i)
    world.step();
  const std::size_t robots = world.robots().size();
  ASSERT_GE(robots, 2u);

  Renderer single(scene);
  std::vector<Image> expected(robots);
  for(std::size_t i = 0; i < robots; ++i)
    single.renderCamera(world.cameraPose(static_cast<int>(i), true), CameraInfo{}, world.renderState(),
                        static_cast<int>(i), expected[i]);

  RendererPool pool(2, scene);
  EXPECT_EQ(pool.threads(), 2);
  for(int batch = 0; batch < 3; ++batch)
  {
    std::vector<Image> images(robots);
    std::vector<int> runs(robots, 0);
    std::vector<const Renderer*> used(robots, nullptr);
    pool.run(robots,
             [&](std::size_t i, Renderer& renderer)
             {
               ++runs[i];
               used[i] = &renderer;
               renderer.renderCamera(world.cameraPose(static_cast<int>(i), true), CameraInfo{}, world.renderState(),
                                     static_cast<int>(i), images[i]);
             });
    std::set<const Renderer*> renderers(used.begin(), used.end());
    EXPECT_LE(renderers.size(), 2u);
    EXPECT_EQ(renderers.count(nullptr), 0u);
    for(std::size_t i = 0; i < robots; ++i)
    {
      EXPECT_EQ(runs[i], 1) << i;
      EXPECT_TRUE(images[i].yuyv == expected[i].yuyv) << "robot " << i << ", batch " << batch;
    }
  }
}

TEST(RendererPool, TheLowestFailingJobsExceptionReachesTheCaller)
{
  const Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  RendererPool pool(3, scene);
  std::vector<int> runs(20, 0);
  try
  {
    pool.run(runs.size(),
             [&](std::size_t i, Renderer&)
             {
               ++runs[i];
               if(i % 7 == 5)
                 throw std::runtime_error("job " + std::to_string(i));
             });
    ADD_FAILURE() << "no exception";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "job 5");
  }
  for(std::size_t i = 0; i < runs.size(); ++i)
    EXPECT_EQ(runs[i], 1) << i; // the others still ran
  std::vector<int> again(4, 0);
  pool.run(again.size(), [&](std::size_t i, Renderer&) { ++again[i]; });
  EXPECT_EQ(again, std::vector<int>(4, 1));
}
} // namespace tessera
