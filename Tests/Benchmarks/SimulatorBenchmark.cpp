// Simulator timings: the upper camera (640x480, panorama backdrop, to YUV422; also in the
// box room of LabRoom2012), the lower camera, the conversion to YUV422 and the image noise on
// an upper camera frame, the upper cameras of Workshop2012's 8 robots drawn on a RendererPool
// of 1 and 2 threads (as a match frame draws them), and physics steps of a world with 10 robots
// walking around (sway and sensor noise included). Reported, not asserted.
// llvmpipe's thread count is Mesa's LP_NUM_THREADS (unset: one per core); run with
// LP_NUM_THREADS=0 for strictly single-threaded rendering.
#include "Representations/Infrastructure/Image.h"
#include "Simulator/ImageNoise.h"
#include "Simulator/Renderer.h"
#include "Simulator/RendererPool.h"
#include "Simulator/Scene.h"
#include "Simulator/World.h"
#include "Simulator/YuvConversion.h"

#include <benchmark/benchmark.h>

#include <algorithm>

namespace tessera
{
namespace
{
Scene labScene(const char* name = "Lab2012")
{
  return loadScene(std::filesystem::path(TESSERA_SOURCE_DIR) / "Scenes" / (std::string(name) + ".json"));
}

void renderCamera(benchmark::State& state, bool upper, const char* sceneName = "Lab2012")
{
  const Scene scene = labScene(sceneName);
  World world(scene);
  Renderer renderer(scene);
  const CameraIntrinsics intrinsics;
  const CameraInfo& info = upper ? intrinsics.upper : intrinsics.lower;
  Image image;
  float yaw = 0.f;
  for(auto _ : state)
  {
    // Turn the head a little each frame so that every frame differs.
    world.robots()[0].headYaw = yaw = yaw > 1.f ? -1.f : yaw + 0.01f;
    renderer.renderCamera(world.cameraPose(0, upper), info, world.renderState(), 0, image);
    benchmark::DoNotOptimize(image.yuyv.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(renderer.glRenderer());
}

void BM_SimulatorUpperCamera(benchmark::State& state)
{
  renderCamera(state, true);
}
void BM_SimulatorLowerCamera(benchmark::State& state)
{
  renderCamera(state, false);
}
void BM_SimulatorUpperCameraBoxRoom(benchmark::State& state)
{
  renderCamera(state, true, "LabRoom2012");
}

void BM_SimulatorRgbaToYuyv(benchmark::State& state)
{
  std::vector<std::uint8_t> rgba(640 * 480 * 4);
  for(std::size_t i = 0; i < rgba.size(); ++i)
    rgba[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 13);
  Image image;
  for(auto _ : state)
  {
    rgbaToYuyv(rgba.data(), 640, 480, 640, true, image);
    benchmark::DoNotOptimize(image.yuyv.data());
  }
  state.SetItemsProcessed(state.iterations());
}

/** Items: robot frames; time: per batch of all 8 robots. */
void BM_SimulatorUpperCameras8RobotsOnThreads(benchmark::State& state)
{
  const Scene scene = labScene("Workshop2012");
  World world(scene);
  RendererPool pool(static_cast<int>(state.range(0)), scene);
  const std::size_t robots = world.robots().size();
  std::vector<Image> images(robots);
  float yaw = 0.f;
  for(auto _ : state)
  {
    for(SimulatedNao& robot : world.robots())
      robot.headYaw = yaw = yaw > 1.f ? -1.f : yaw + 0.01f;
    pool.run(robots,
             [&](std::size_t i, Renderer& renderer)
             {
               renderer.renderCamera(world.cameraPose(static_cast<int>(i), true), CameraInfo{}, world.renderState(),
                                     static_cast<int>(i), images[i]);
             });
    benchmark::DoNotOptimize(images.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(robots));
}

void BM_SimulatorImageNoise(benchmark::State& state)
{
  const Scene scene = labScene();
  ImageNoise noise(scene.noise.image, robotRandom(scene.seed, 1, 1, NoiseSource::image));
  Image image;
  image.resize(640, 480);
  std::fill(image.yuyv.begin(), image.yuyv.end(), std::uint8_t(128));
  for(auto _ : state)
  {
    noise.apply(image);
    benchmark::DoNotOptimize(image.yuyv.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_SimulatorPhysics10Robots(benchmark::State& state)
{
  Scene scene = labScene();
  scene.robots.clear();
  for(int team = 1; team <= 2; ++team)
    for(int number = 1; number <= 5; ++number)
      scene.robots.push_back({team, number,
                              Pose2f(team == 1 ? 0.f : pi, (team == 1 ? -0.5f : 0.5f) * number, 0.6f * (number - 3)),
                              0.f, 0.f});
  World world(scene);
  for(std::size_t i = 0; i < world.robots().size(); ++i)
    world.robots()[i].command.walkSpeed = Pose2f(0.3f, 0.2f, 0.f);
  for(auto _ : state)
    world.step();
  state.SetItemsProcessed(state.iterations());
}
} // namespace

BENCHMARK(BM_SimulatorUpperCamera)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulatorLowerCamera)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulatorRgbaToYuyv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulatorUpperCameras8RobotsOnThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SimulatorImageNoise)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulatorUpperCameraBoxRoom)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulatorPhysics10Robots)->Unit(benchmark::kMicrosecond);
} // namespace tessera
