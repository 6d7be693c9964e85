// BackgroundMatcher per frame: 16 observed tiles in one row against learned rings of 64
// tiles and more (Arg: ring columns), flat and hierarchical; two rows (32 tiles); and the
// whole module in a cycle, learning included.
#include "../Modules/BackgroundMatcherScene.h"
#include "Framework/Cycle.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <unistd.h>

using namespace tessera;
using namespace tessera::test;

namespace
{
/** At the centre, heading on a column border, a field of view of 16 columns: 16 tiles a row. */
View sixteenColumns(const BackgroundWall& wall, const std::vector<ColourHistogram>& background)
{
  const float fieldOfView = 16.f * 2.f * pi / static_cast<float>(wall.columns);
  const Pose2f estimate(0.f, 0.f, 0.f);
  const Pose2f truth(degToRad(50.f), 0.f, 0.f);
  return see(wall, background, estimate, truth, fieldOfView);
}

void matcher(benchmark::State& state, int rows, bool hierarchical)
{
  const BackgroundWall wall = circularWall(static_cast<int>(state.range(0)), rows);
  const std::vector<ColourHistogram> background = randomBackground(wall, 1);
  const BackgroundModel model = learnedModel(wall, background);
  const View view = sixteenColumns(wall, background);
  BackgroundMatcherParameters parameters;
  parameters.hierarchical = hierarchical;
  for(auto _ : state)
    benchmark::DoNotOptimize(matchBackground(model, wall, view.tiles, view.histograms, parameters));
  state.counters["tiles"] = static_cast<double>(view.tiles.tiles.size());
}

void BM_BackgroundMatcher(benchmark::State& state)
{
  matcher(state, 1, false);
}
void BM_BackgroundMatcherHierarchical(benchmark::State& state)
{
  matcher(state, 1, true);
}
void BM_BackgroundMatcherTwoRows(benchmark::State& state)
{
  matcher(state, 2, false);
}

void BM_BackgroundMatcherModule(benchmark::State& state)
{
  const BackgroundWall wall = circularWall(static_cast<int>(state.range(0)), 1);
  const std::vector<ColourHistogram> background = randomBackground(wall, 1);
  // Starts from a learned model, as a robot in a game does.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("tessera-bench-model-" + std::to_string(::getpid()) + ".json");
  saveBackgroundModel(learnedModel(wall, background), file);
  Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
  config.setOverride("backgroundMatcher", {{"modelFile", file.string()}});
  Cycle cycle(config,
              ModulesConfig{{"TileHistograms", "BackgroundTiles", "BackgroundWall", "FrameInfo", "RobotPose",
                             "SideConfidence", "SharedBackground"},
                            {{"OrientationPDF", "BackgroundMatcher"}, {"BackgroundModel", "BackgroundMatcher"}}});
  Blackboard& b = cycle.blackboard();
  b.provide<BackgroundWall>() = wall;
  const View view = sixteenColumns(wall, background);
  b.provide<BackgroundTiles>() = view.tiles;
  b.provide<TileHistograms>() = view.histograms;
  b.provide<RobotPose>() = RobotPose{view.tiles.robotPose, Eigen::Matrix3f::Identity(), true, 0.9f, 0.0};
  b.provide<SideConfidence>().confidence = 0.95f; // learns every frame
  for(auto _ : state)
  {
    b.provide<FrameInfo>().time += 1.0 / 30.0;
    cycle.run();
  }
  std::filesystem::remove(file);
}
} // namespace

BENCHMARK(BM_BackgroundMatcher)->Arg(64)->Arg(128)->Arg(256)->Arg(512)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BackgroundMatcherHierarchical)->Arg(64)->Arg(128)->Arg(256)->Arg(512)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BackgroundMatcherTwoRows)->Arg(64)->Arg(128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BackgroundMatcherModule)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);
