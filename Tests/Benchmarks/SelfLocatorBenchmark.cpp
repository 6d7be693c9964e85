// The SelfLocator per frame (its update() alone, on the percepts of a typical frame of
// the localization scenario: the robot walking on the 2012 field with the head sweeping,
// oracle percepts), with 100, 200 and 300 particles, with and without a compass density;
// a whole scenario frame (oracle percepts + SelfLocator); building the line distance map.
#include "../Modules/SelfLocatorScenario.h"

#include <benchmark/benchmark.h>

namespace tessera
{
namespace
{
Module& moduleOf(Cycle& cycle, const std::string& name)
{
  for(const ModuleGraph::Node& node : cycle.graph().nodes())
    if(node.name == name)
      return *node.module;
  throw std::runtime_error("no module " + name);
}

test::ScenarioSettings settings(int particles, bool compass)
{
  test::ScenarioSettings s;
  s.seed = 4;
  s.selfLocator = {{"particles", particles}, {"initialPlacement", "uniform"}};
  s.compass = compass ? test::Compass::synthetic : test::Compass::none;
  return s;
}

void selfLocatorUpdate(benchmark::State& state)
{
  test::LocalizationScenario scenario(settings(static_cast<int>(state.range(0)), state.range(1) != 0));
  // Converged, and at a frame that sees posts and lines.
  scenario.run(90);
  const Blackboard& b = scenario.cycle.blackboard();
  while(b.get<GoalPercept>().posts.empty() || b.get<LinePercept>().points.size() < 20)
    scenario.step();
  Module& locator = moduleOf(scenario.cycle, "SelfLocator");
  for(auto _ : state)
  {
    locator.update();
    benchmark::DoNotOptimize(b.get<RobotPose>().pose.translation.x());
  }
  state.counters["posts"] = static_cast<double>(b.get<GoalPercept>().posts.size());
  state.counters["linePoints"] = static_cast<double>(b.get<LinePercept>().points.size());
}
BENCHMARK(selfLocatorUpdate)
    ->ArgsProduct({{100, 200, 300}, {0, 1}})
    ->ArgNames({"particles", "compass"})
    ->Unit(benchmark::kMicrosecond);

void scenarioFrame(benchmark::State& state)
{
  test::LocalizationScenario scenario(settings(200, true));
  scenario.run(30);
  for(auto _ : state)
    scenario.step();
}
BENCHMARK(scenarioFrame)->Unit(benchmark::kMicrosecond);

void lineDistanceMap(benchmark::State& state)
{
  const FieldModel field{FieldDimensions{}};
  for(auto _ : state)
  {
    LineDistanceMap map(field);
    benchmark::DoNotOptimize(map.distance({0.f, 0.f}));
  }
}
BENCHMARK(lineDistanceMap)->Unit(benchmark::kMillisecond);
} // namespace
} // namespace tessera
