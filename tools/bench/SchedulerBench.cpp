// The framework's own cost per cycle: runCycle() over a chain of 20 trivial modules.
#include <benchmark/benchmark.h>

#include "fovea/Pipeline.h"
#include "fovea/Registry.h"

static void schedulerCycle(benchmark::State& state) {
  const int modules = static_cast<int>(state.range(0));
  fovea::Registry registry({FOVEA_BENCH_PLUGIN_DIR});
  fovea::PipelineConfig config;
  config.file = "benchmark";
  for (int i = 0; i < modules; ++i) {
    config.providers["T" + std::to_string(i)] = {YAML::Node("Trivial" + std::to_string(i)), {}};
  }
  fovea::Pipeline pipeline(config, registry);
  for (auto _ : state) pipeline.runCycle();
  state.counters["modules"] = modules;
}
BENCHMARK(schedulerCycle)->Name("Scheduler/modules:20")->Arg(20);
