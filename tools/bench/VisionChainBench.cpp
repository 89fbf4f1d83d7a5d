// The vision chain per 640 x 480 frame: the paper's Fig. 2 scene (robots around the own robot,
// the ball to its left front), rendered once with DD2010's pixel noise. VisionChain/640x480 runs
// CameraMatrixProvider and the chain (colour table, colour scanlines, field boundary, obstacle, ball,
// landmark and line perceptors) through fovea::Pipeline, as a cycle does. Each stage alone runs in a pipeline of its
// own whose inputs are copied from that chain's blackboard, so the figures add up to the chain's.

#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "FieldLoader.h"
#include "RobotLoader.h"
#include "Scenario.h"
#include "SimulatedWorld.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "representations/perception/BallPercept.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/ColorTable.h"
#include "representations/perception/FieldBoundary.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/LinePercept.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/perception/VisionDebugImage.h"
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

const fovea::Registry& registry() {
  static const fovea::Registry reg(fovea::Registry::defaultSearchPath());
  return reg;
}

const std::vector<std::pair<const char*, const char*>> kChain = {
    {"CameraMatrix", "CameraMatrixProvider"},    {"ColorTable", "ColorTableProvider"},
    {"ColorScanlines", "ColorScanlineProvider"}, {"FieldBoundary", "FieldBoundaryProvider"},
    {"ObstaclePercept", "ObstaclePerceptor"},    {"BallPercept", "BallPerceptor"},
    {"LandmarkPercept", "LandmarkPerceptor"},    {"LinePercept", "LinePerceptor"}};

// The simulator's inputs of one frame of the Fig. 2 scene, and the chain that ran on them.
struct Frame {
  std::unique_ptr<fovea::SimulatedWorld> world;
  std::unique_ptr<fovea::Pipeline> chain;

  explicit Frame(const char* field = "")
      : Frame(fovea::SimulatedWorld::fromFiles("configs/scenarios/fig2.yaml", 1, field), 0.45) {}

  Frame(std::unique_ptr<fovea::SimulatedWorld> w, double tilt) : world(std::move(w)) {
    const std::size_t self = world->cognitionRobots().front();
    world->setHeadAngles(self, 0.0, tilt);
    fovea::PipelineConfig config;
    for (const auto& [representation, module] : kChain) config.providers[representation] = {YAML::Node(module), {}};
    fovea::PlatformSpec platform;
    platform.provides = {{"FrameInfo", &fovea::typeOps<FrameInfo>()},
                         {"CameraImage", &fovea::typeOps<CameraImage>()},
                         {"CameraInfo", &fovea::typeOps<CameraInfo>()},
                         {"JointAngles", &fovea::typeOps<JointAngles>()},
                         {"InertialData", &fovea::typeOps<InertialData>()},
                         {"OdometryData", &fovea::typeOps<OdometryData>()},
                         {"FieldDimensions", &fovea::typeOps<FieldDimensions>()},
                         {"RobotDescription", &fovea::typeOps<RobotDescription>()},
                         {"GroundTruth", &fovea::typeOps<GroundTruth>()}};
    chain = std::make_unique<fovea::Pipeline>(config, registry(), platform);
    world->fillInputs(self, chain->blackboard());
    chain->runCycle();
  }
};

Frame& frame() {
  static Frame f;
  return f;
}

void visionChain(benchmark::State& state) {
  fovea::Pipeline& pipeline = *frame().chain;
  for (auto _ : state) {
    pipeline.runCycle();
    benchmark::DoNotOptimize(pipeline.blackboard().get<ObstaclePercept>().scanlines.data());
  }
  state.counters["scanlines"] = static_cast<double>(pipeline.blackboard().get<ObstaclePercept>().scanlines.size());
}
BENCHMARK(visionChain)->Name("VisionChain/640x480")->Unit(benchmark::kMicrosecond);

// The same scene on the current rules' field: more lines, the centre circle and the penalty mark in
// view, and white goals, so the line perceptor has its most work.
void visionChain2024(benchmark::State& state) {
  static Frame f("configs/fields/kidsize-2024.yaml");
  fovea::Pipeline& pipeline = *f.chain;
  for (auto _ : state) {
    pipeline.runCycle();
    benchmark::DoNotOptimize(pipeline.blackboard().get<LinePercept>().segments.data());
  }
  state.counters["segments"] = static_cast<double>(pipeline.blackboard().get<LinePercept>().segments.size());
}
BENCHMARK(visionChain2024)->Name("VisionChain/640x480/kidsize-2024")->Unit(benchmark::kMicrosecond);

// The sports hall of configs/scenarios/kidsize-2024-hall.yaml (window light, shadows, colour cast,
// vignetting, walls, doors and clutter beyond the carpet), the head tilted up so that the goal, the
// wall and the door behind it are in view; and the same frame in flat light, the pair showing what
// the light costs the chain.
std::unique_ptr<fovea::SimulatedWorld> hallWorld(bool lit) {
  fovea::Scenario s = fovea::loadScenario("configs/scenarios/kidsize-2024-hall.yaml");
  if (!lit) s.lighting.reset();
  std::vector<RobotDescription> robots;
  std::vector<fovea::RobotErrors> errors;
  for (const auto& r : s.robots) {
    robots.push_back(fovea::loadRobot(r.robotFile));
    errors.push_back(fovea::loadRobotErrors(r.robotFile));
  }
  return std::make_unique<fovea::SimulatedWorld>(s, fovea::loadField(s.fieldFile), robots, 1, errors);
}

void visionChainHall(benchmark::State& state, bool lit) {
  static Frame flat(hallWorld(false), 0.2);
  static Frame hall(hallWorld(true), 0.2);
  fovea::Pipeline& pipeline = *(lit ? hall : flat).chain;
  for (auto _ : state) {
    pipeline.runCycle();
    benchmark::DoNotOptimize(pipeline.blackboard().get<LinePercept>().segments.data());
  }
  state.counters["segments"] = static_cast<double>(pipeline.blackboard().get<LinePercept>().segments.size());
  state.counters["goalPosts"] = static_cast<double>(pipeline.blackboard().get<LandmarkPercept>().goalPosts.size());
}
BENCHMARK_CAPTURE(visionChainHall, flat, false)
    ->Name("VisionChain/640x480/kidsize-2024-hall-scene/flat")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(visionChainHall, hall, true)
    ->Name("VisionChain/640x480/kidsize-2024-hall-scene/hall")
    ->Unit(benchmark::kMicrosecond);

// One input the stage pipelines take from the platform: its entry and how to copy it over.
struct Input {
  const char* name;
  const fovea::TypeOps* type;
  std::function<void(const fovea::Blackboard&, fovea::Blackboard&)> copy;
};
template <class T>
Input platformInput(const char* name) {
  return {name, &fovea::typeOps<T>(),
          [](const fovea::Blackboard& from, fovea::Blackboard& to) { to.get<T>() = from.get<T>(); }};
}

// A pipeline of `module` alone, its inputs as the chain left them.
std::unique_ptr<fovea::Pipeline> stage(const std::string& representation, const std::string& module,
                                       const std::map<std::string, YAML::Node>& parameters = {}) {
  const std::vector<Input> inputs = {
      platformInput<CameraImage>("CameraImage"),         platformInput<CameraInfo>("CameraInfo"),
      platformInput<CameraMatrix>("CameraMatrix"),       platformInput<FieldDimensions>("FieldDimensions"),
      platformInput<ColorTable>("ColorTable"),           platformInput<ColorScanlines>("ColorScanlines"),
      platformInput<FieldBoundary>("FieldBoundary"),     platformInput<LinePercept>("LinePercept"),
      platformInput<ObstaclePercept>("ObstaclePercept"), platformInput<BallPercept>("BallPercept"),
      platformInput<LandmarkPercept>("LandmarkPercept")};
  fovea::PipelineConfig config;
  config.providers[representation] = {YAML::Node(module), {}};
  for (const auto& [name, value] : parameters) config.parameters[module][name] = {value, {}};
  fovea::PlatformSpec platform;
  for (const auto& i : inputs)
    if (i.name != representation) platform.provides.push_back({i.name, i.type});
  auto pipeline = std::make_unique<fovea::Pipeline>(config, registry(), platform);
  for (const auto& i : inputs)
    if (i.name != representation) i.copy(frame().chain->blackboard(), pipeline->blackboard());
  return pipeline;
}

void oneStage(benchmark::State& state, const std::string& representation, const std::string& module,
              const std::map<std::string, YAML::Node>& parameters = {}) {
  const auto pipeline = stage(representation, module, parameters);
  for (auto _ : state) pipeline->runCycle();
}
BENCHMARK_CAPTURE(oneStage, scanlines, "ColorScanlines", "ColorScanlineProvider")
    ->Name("VisionChain/ColorScanlineProvider")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(oneStage, boundary, "FieldBoundary", "FieldBoundaryProvider")
    ->Name("VisionChain/FieldBoundaryProvider")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(oneStage, obstacles, "ObstaclePercept", "ObstaclePerceptor")
    ->Name("VisionChain/ObstaclePerceptor")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(oneStage, ball, "BallPercept", "BallPerceptor")
    ->Name("VisionChain/BallPerceptor")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(oneStage, landmarks, "LandmarkPercept", "LandmarkPerceptor")
    ->Name("VisionChain/LandmarkPerceptor")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(oneStage, lines, "LinePercept", "LinePerceptor")
    ->Name("VisionChain/LinePerceptor")
    ->Unit(benchmark::kMicrosecond);
// The debug image is drawn only when asked for (`fovea run --snapshots` configs).
BENCHMARK_CAPTURE(oneStage, debug, "VisionDebugImage", "VisionDebugImageProvider", {{"debugImage", YAML::Node(true)}})
    ->Name("VisionChain/VisionDebugImageProvider")
    ->Unit(benchmark::kMicrosecond);

}  // namespace
