// The TileProjector and the CameraMatrixProvider per frame, in the typical view of
// HistogramBenchmark (a robot in its own half looking at the opponent side), with the
// shipped wall (one row of 0.5 m tiles, 60 around the 2012 field) and a tall one (two
// rows and a ceiling, 180 tiles).
#include "Framework/Cycle.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/TorsoMatrix.h"

#include <benchmark/benchmark.h>

namespace tessera
{
namespace
{
struct ProjectionScene
{
  explicit ProjectionScene(bool tallWall) : cycle(makeConfig(tallWall), modules())
  {
    Blackboard& b = cycle.blackboard();
    b.provide<CameraInfo>() = CameraIntrinsics{}.upper;
    b.provide<TorsoMatrix>() = TorsoMatrix{};
    b.provide<JointAngles>() = JointAngles{0.1f, 0.05f, 0.0};
    RobotPose& pose = b.provide<RobotPose>();
    pose.pose = Pose2f(0.2f, -1.5f, 0.5f);
    pose.isValid = true;
    cycle.run();
  }

  Module& module(const std::string& name)
  {
    for(const ModuleGraph::Node& node : cycle.graph().nodes())
      if(node.name == name)
        return *node.module;
    throw std::runtime_error("no module " + name);
  }

  static Config makeConfig(bool tallWall)
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    if(tallWall)
      config.setOverride("backgroundWallProvider",
                         {{"rows", {{{"bottom", 0.2}, {"top", 1.2}}, {{"bottom", 1.2}, {"top", 2.2}}}},
                          {"ceiling", {{"enabled", true}, {"bottom", 2.2}, {"top", 3.0}, {"innerScale", 0.7}}}});
    return config;
  }

  static ModulesConfig modules()
  {
    return ModulesConfig{{"CameraInfo", "JointAngles", "TorsoMatrix", "RobotPose", "BackgroundModel"},
                         {{"FieldDimensions", "ConfigurationDataProvider"},
                          {"RobotDimensions", "ConfigurationDataProvider"},
                          {"CameraCalibration", "ConfigurationDataProvider"},
                          {"BackgroundWall", "BackgroundWallProvider"},
                          {"CameraMatrix", "CameraMatrixProvider"},
                          {"BackgroundTiles", "TileProjector"}}};
  }

  Cycle cycle;
};

void BM_TileProjector(benchmark::State& state)
{
  ProjectionScene scene(state.range(0) != 0);
  Module& projector = scene.module("TileProjector");
  for(auto _ : state)
  {
    projector.update();
    benchmark::ClobberMemory();
  }
  state.counters["wallTiles"] = scene.cycle.blackboard().get<BackgroundWall>().size();
  state.counters["visibleTiles"] = static_cast<double>(scene.cycle.blackboard().get<BackgroundTiles>().tiles.size());
}
BENCHMARK(BM_TileProjector)->ArgName("tallWall")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_CameraMatrixProvider(benchmark::State& state)
{
  ProjectionScene scene(false);
  Module& provider = scene.module("CameraMatrixProvider");
  for(auto _ : state)
  {
    provider.update();
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_CameraMatrixProvider)->Unit(benchmark::kNanosecond);
} // namespace
} // namespace tessera
