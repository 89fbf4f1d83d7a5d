// The whole obstacle mapping of one cycle with the shared layer: the vision, static, teammate and
// shared layers and their fusion with obstacle extraction, at 5 cm on the 9 x 6 m field of
// configs/fields/kidsize-2024.yaml (issue target: under 0.5 ms per cycle).
//
// One Pipeline of the real plugins, one runCycle() per iteration at 33 ms steps of simulated
// time. Inputs are fixed and seeded: 100 scanlines from a robot at (0.3, -0.2) facing 0.4 rad
// (bearings within the camera's +-40 degrees, lengths 0.5-4.5 m, ending on an obstacle, endpoint
// covariance (3 cm)^2 I: walking-robot uncertainty at about 1.5 m), and four teammates, each
// reporting six obstacles (the 512-byte message holds about nine) with covariance
// (10 cm)^2 I; their messages are re-received every 0.5 s (the sendInterval), so the layer
// fades and is re-stamped as on a robot. Run from the repository root (the field file is read
// from configs/fields/).

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "FieldLoader.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

namespace {

constexpr const char* kField = "configs/fields/kidsize-2024.yaml";

const fovea::Registry& registry() {
  static const fovea::Registry reg(fovea::Registry::defaultSearchPath());
  return reg;
}

struct Rig {
  std::unique_ptr<fovea::Pipeline> pipeline;
  double time = 0.0;

  Rig(double cellSize, const std::vector<std::string>& layers) {
    fovea::PlatformSpec platform;
    platform.provides = {{"FrameInfo", &fovea::typeOps<FrameInfo>()},
                         {"FieldDimensions", &fovea::typeOps<FieldDimensions>()},
                         {"ObstaclePercept", &fovea::typeOps<ObstaclePercept>()},
                         {"RobotPose", &fovea::typeOps<RobotPose>()},
                         {"TeammateData", &fovea::typeOps<TeammateData>()}};
    fovea::PipelineConfig c;
    const std::map<std::string, std::string> mappers = {{"VisionObstacleLayer", "VisionObstacleMapper"},
                                                        {"StaticObstacleLayer", "StaticObstacleMapper"},
                                                        {"TeammateObstacleLayer", "TeammateObstacleMapper"},
                                                        {"SharedObstacleLayer", "SharedObstacleMapper"}};
    YAML::Node names;
    for (const std::string& layer : layers) {
      c.providers[layer] = {YAML::Node(mappers.at(layer)), {}};
      c.parameters[mappers.at(layer)]["cellSize"] = {YAML::Node(cellSize), {}};
      names.push_back(layer);
    }
    c.providers["ObstacleMap"] = {YAML::Node("ObstacleMapFusion"), {}};
    c.providers["ObstacleList"] = {YAML::Node("ObstacleMapFusion"), {}};
    c.parameters["ObstacleMapFusion"]["layers"] = {names, {}};
    // As configs/default.yaml: per-cell forgetting, posts apart, regions split by their maxima.
    c.parameters["VisionObstacleMapper"]["evidenceLimit"] = {YAML::Node(10.0), {}};
    c.parameters["ObstacleMapFusion"]["separateLayers"] = {YAML::Load("[StaticObstacleLayer]"), {}};
    c.parameters["ObstacleMapFusion"]["coreDepth"] = {YAML::Node(0.08), {}};
    pipeline = std::make_unique<fovea::Pipeline>(c, registry(), platform);

    fovea::Blackboard& bb = pipeline->blackboard();
    bb.get<FieldDimensions>() = fovea::loadField(kField);
    RobotPose& pose = bb.get<RobotPose>();
    pose.x = 0.3;
    pose.y = -0.2;
    pose.theta = 0.4;
    pose.covariance = Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal();
    pose.valid = true;
    std::mt19937 rng(20240101u);
    std::uniform_real_distribution<double> bearing(-0.6981317, 0.6981317);
    std::uniform_real_distribution<double> length(0.5, 4.5);
    for (int i = 0; i < 100; ++i) {
      const double b = bearing(rng);
      const double l = length(rng);
      ObstacleScanline s;
      s.groundEnd = {l * std::cos(b), l * std::sin(b)};
      s.endsOnObstacle = true;
      s.endCovariance = Eigen::Matrix2d::Identity() * 0.0009;
      bb.get<ObstaclePercept>().scanlines.push_back(s);
    }
    std::uniform_real_distribution<double> x(-4.3, 4.3);
    std::uniform_real_distribution<double> y(-2.8, 2.8);
    for (int player = 1; player <= 4; ++player) {
      TeammateData::Teammate t;
      t.playerNumber = player + 1;
      t.poseKnown = true;
      t.x = x(rng);
      t.y = y(rng);
      t.poseCovariance = Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal();
      for (int k = 0; k < 6; ++k) {
        TeammateData::ReportedObstacle r;
        r.position = {x(rng), y(rng)};
        r.covariance = Eigen::Matrix2d::Identity() * 0.01;
        t.obstacles.push_back(r);
      }
      bb.get<TeammateData>().teammates.push_back(t);
    }
  }

  void cycle() {
    time += 0.033;
    fovea::Blackboard& bb = pipeline->blackboard();
    bb.get<FrameInfo>().time = time;
    bb.get<ObstaclePercept>().time = time;  // a new image each cycle
    for (TeammateData::Teammate& t : bb.get<TeammateData>().teammates) {
      if (time - t.timeOfLastMessage >= 0.5) t.timeOfLastMessage = time;
    }
    pipeline->runCycle();
  }
};

void mappingCycle(benchmark::State& state, std::vector<std::string> layers) {
  if (!std::filesystem::exists(kField)) {
    state.SkipWithError("run fovea-bench from the repository root: configs/fields/kidsize-2024.yaml not found");
    return;
  }
  Rig rig(0.05, layers);
  rig.cycle();  // allocates the grids
  for (auto _ : state) rig.cycle();
  const fovea::Blackboard& bb = rig.pipeline->blackboard();
  state.counters["cells"] = static_cast<double>(bb.get<OccupancyLayer>("VisionObstacleLayer").cells.size());
  state.counters["obstacles"] = static_cast<double>(bb.get<ObstacleList>().obstacles.size());
}

const bool kRegistered = [] {
  auto configure = [](benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
  };
  configure(benchmark::RegisterBenchmark("SharedObstacleMapper/mapping+fusion/field:9x6/res:5cm/rays:100/reports:24",
                                         mappingCycle,
                                         std::vector<std::string>{"VisionObstacleLayer", "StaticObstacleLayer",
                                                                  "TeammateObstacleLayer", "SharedObstacleLayer"}));
  configure(benchmark::RegisterBenchmark(
      "ObstacleMapFusion/mapping+fusion/field:9x6/res:5cm/rays:100/noShared", mappingCycle,
      std::vector<std::string>{"VisionObstacleLayer", "StaticObstacleLayer", "TeammateObstacleLayer"}));
  return true;
}();

}  // namespace
