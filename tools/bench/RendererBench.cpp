#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <random>

#include "SimulatedWorld.h"

// One 640 x 480 camera frame of a scene (the paper's Fig. 2; the sports hall) from the own robot, with the robot
// file's pixel noise, as the platform loop renders it every cycle. The head sweeps so that the
// view (and the objects in it) changes from frame to frame.
static void rendererScene(benchmark::State& state, const char* scenario) {
  if (!std::filesystem::exists(scenario)) {
    state.SkipWithError("run fovea-bench from the repository root: the scenario file is not found");
    return;
  }
  auto world = fovea::SimulatedWorld::fromFiles(scenario, 1);
  const std::size_t self = world->cognitionRobots().front();
  const fovea::Renderer& renderer = world->renderer(self);
  const fovea::RenderScene scene = world->dynamicScene(self);
  std::mt19937_64 rng(1);
  cv::Mat image;
  int frame = 0;
  for (auto _ : state) {
    const double pan = 0.8 * std::sin(0.05 * frame++);
    world->setHeadAngles(self, pan, 0.35);
    renderer.render(world->cameraPose(self), scene, {0.0, 0.0}, image, rng);
    benchmark::DoNotOptimize(image.data);
  }
  state.counters["px/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * image.total(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(rendererScene, fig2, "configs/scenarios/fig2.yaml")
    ->Name("Renderer/640x480")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
// The sports hall: light map, shadows, shading, cast and vignetting per pixel, walls and clutter.
BENCHMARK_CAPTURE(rendererScene, hall, "configs/scenarios/kidsize-2024-hall.yaml")
    ->Name("Renderer/640x480/hall")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
