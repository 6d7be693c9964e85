// The compass's cost per frame on every shipped venue (Arg: the scene, see `venues`), each
// module on its own (TileProjector, HistogramProvider, BackgroundMatcher: counters in µs a
// frame): one robot of the scene, as the robot Default (upper camera 640 x 480) in the
// Oracle scenario, walks and sweeps its head as simrecord makes it; its camera is rendered
// outside the timed part. Instruction counts, the figure the NAO's budget is stated in,
// come from Util/compassInstructions.sh (callgrind). Reported, not asserted.
#include "Framework/Cycle.h"
#include "Platform/Sim/SimulatedRobot.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Simulator/Renderer.h"
#include "Simulator/Scene.h"
#include "Simulator/World.h"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <map>
#include <string>

namespace tessera
{
namespace
{
constexpr std::array<const char*, 4> venues = {"Lab2012", "LabRoom2012", "Workshop2012", "Hall2024"};
constexpr std::array<const char*, 3> compassModules = {"TileProjector", "HistogramProvider", "BackgroundMatcher"};

void BM_CompassModules(benchmark::State& state)
{
  const std::string venue = venues.at(static_cast<std::size_t>(state.range(0)));
  const Scene scene = loadScene(std::filesystem::path(TESSERA_SOURCE_DIR) / "Scenes" / (venue + ".json"));
  const Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config", {"Default", scene.location, "Oracle"});
  World world(scene);
  Renderer renderer(scene);
  Cycle cycle(config, ModulesConfig::load(config));
  cycle.measureModuleTimes(true);
  const int index = static_cast<int>(world.robots().size()) - 1; // a robot of team 2, as the regression logs use
  SimulatedRobot robot(world, renderer, index, cycle.blackboard().get<CameraIntrinsics>());
  Blackboard requests; // simrecord's walk and head sweep
  int frame = 0;
  auto nextFrame = [&]
  {
    const double t = frame++ / 30.0;
    requests.provide<HeadMotionRequest>() = {0.9f * static_cast<float>(std::sin(0.8 * t)), 0.f, 2.f};
    requests.provide<MotionRequest>().walkSpeed = Pose2f(0.5f, 0.25f, 0.f);
    robot.applyRequests(requests);
    while(world.time() < t - 1e-9)
      world.step();
    robot.writeFrame(cycle.blackboard(), CameraId::upper);
  };
  for(auto _ : state)
  {
    state.PauseTiming();
    nextFrame();
    state.ResumeTiming();
    cycle.run();
  }
  std::map<std::string, double> seconds;
  for(const Cycle::ModuleTime& time : cycle.moduleTimes())
    seconds[time.module] = time.seconds;
  double together = 0.0;
  for(const char* module : compassModules)
  {
    state.counters[std::string(module) + "_us"] = 1e6 * seconds[module] / static_cast<double>(frame);
    together += seconds[module];
  }
  state.counters["compass_us"] = 1e6 * together / static_cast<double>(frame);
  state.SetLabel(venue);
}
BENCHMARK(BM_CompassModules)->DenseRange(0, static_cast<int>(venues.size()) - 1)->Unit(benchmark::kMicrosecond);
} // namespace
} // namespace tessera
