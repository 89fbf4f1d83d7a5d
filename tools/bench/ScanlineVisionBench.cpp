// ScanlineVision per 640 x 480 frame: the paper's Fig. 2 scene (robots around the own robot,
// the ball to its left front), rendered once with DD2010's pixel noise; the benchmark runs the
// CameraMatrixProvider + ScanlineVision pipeline on that frame through fovea::Pipeline.

#include <benchmark/benchmark.h>

#include <memory>

#include "SimulatedWorld.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/GroundTruth.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/OdometryData.h"
#include "representations/platform/RobotDescription.h"

namespace {

void scanlineVision(benchmark::State& state) {
  auto world = fovea::SimulatedWorld::fromFiles("configs/scenarios/fig2.yaml", 1);
  const std::size_t self = world->cognitionRobots().front();
  world->setHeadAngles(self, 0.0, 0.45);
  const fovea::Registry registry(fovea::Registry::defaultSearchPath());
  fovea::PipelineConfig config;
  config.providers["CameraMatrix"] = {YAML::Node("CameraMatrixProvider"), {}};
  config.providers["ObstaclePercept"] = {YAML::Node("ScanlineVision"), {}};
  fovea::PlatformSpec platform;
  platform.provides = {{"FrameInfo", &fovea::typeOps<FrameInfo>()},         {"CameraImage", &fovea::typeOps<CameraImage>()},
                       {"CameraInfo", &fovea::typeOps<CameraInfo>()},       {"JointAngles", &fovea::typeOps<JointAngles>()},
                       {"InertialData", &fovea::typeOps<InertialData>()},   {"OdometryData", &fovea::typeOps<OdometryData>()},
                       {"FieldDimensions", &fovea::typeOps<FieldDimensions>()},
                       {"RobotDescription", &fovea::typeOps<RobotDescription>()}, {"GroundTruth", &fovea::typeOps<GroundTruth>()}};
  fovea::Pipeline pipeline(config, registry, platform);
  world->fillInputs(self, pipeline.blackboard());
  for (auto _ : state) {
    pipeline.runCycle();
    benchmark::DoNotOptimize(pipeline.blackboard().get<ObstaclePercept>().scanlines.data());
  }
  state.counters["scanlines"] = static_cast<double>(pipeline.blackboard().get<ObstaclePercept>().scanlines.size());
}
BENCHMARK(scanlineVision)->Name("ScanlineVision/640x480")->Unit(benchmark::kMicrosecond);

}  // namespace
