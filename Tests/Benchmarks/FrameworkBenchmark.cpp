// The scheduler's own cost per frame: a chain of trivial modules, so that what is
// measured is the dispatch through the module graph, not the modules' work.
#include "Framework/Cycle.h"

#include <benchmark/benchmark.h>

namespace tessera
{
struct BenchCounterA
{
  int value = 0;
};
TESSERA_REPRESENTATION(BenchCounterA, value)
struct BenchCounterB
{
  int value = 0;
};
TESSERA_REPRESENTATION(BenchCounterB, value)

class BenchIncrementA : public Module
{
  Requires<BenchCounterB> input{this};
  Provides<BenchCounterA> output{this};

public:
  void update() override { output->value = input->value + 1; }
};
MAKE_MODULE(BenchIncrementA)

class BenchIncrementB : public Module
{
  Provides<BenchCounterB> output{this};

public:
  void update() override { ++output->value; }
};
MAKE_MODULE(BenchIncrementB)

static void BM_CycleDispatch(benchmark::State& state)
{
  Cycle cycle(Config::fromRoot(TESSERA_SOURCE_DIR "/Config"),
              ModulesConfig{{}, {{"BenchCounterA", "BenchIncrementA"}, {"BenchCounterB", "BenchIncrementB"}}});
  for(auto _ : state)
  {
    cycle.run();
    benchmark::DoNotOptimize(cycle.blackboard().get<BenchCounterA>().value);
  }
}
BENCHMARK(BM_CycleDispatch);
} // namespace tessera
