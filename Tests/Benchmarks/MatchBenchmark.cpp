// A whole match's speed: Hall2024 (current rules), five robots a team, the Compass scenario,
// for Arg simulated seconds, once per run (a match is long enough to average itself).
// Counters: the real-time factor (simulated s per wall s), the same per CPU second (all
// threads, llvmpipe's too: what a loaded machine cannot hide), and the share of the robots'
// thread time that went to rendering. Reported, not asserted; a shared machine makes the
// wall-time figures noisy, the CPU ones less so.
#include "Evaluation/Match.h"

#include <benchmark/benchmark.h>

namespace tessera
{
namespace
{
void BM_MatchHall2024FiveATeam(benchmark::State& state)
{
  MatchSetup setup;
  setup.scene = TESSERA_SOURCE_DIR "/Scenes/Hall2024.json";
  setup.configRoot = TESSERA_SOURCE_DIR "/Config";
  setup.scenario = "Compass";
  setup.playersPerTeam = 5;
  setup.duration = static_cast<float>(state.range(0));
  MatchResult result;
  for(auto _ : state)
    result = runMatch(setup);
  state.counters["realTimeFactor"] = result.simulatedTime / result.wallTime;
  state.counters["realTimeFactorPerCpuSecond"] = result.simulatedTime / result.cpuTime;
  state.counters["renderShare"] = result.renderTime / (result.renderTime + result.cycleTime);
  state.counters["threads"] = result.threads;
  state.counters["frames"] = static_cast<double>(result.frames);
}
BENCHMARK(BM_MatchHall2024FiveATeam)->Arg(10)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
} // namespace
} // namespace tessera
