// Occupancy mapping against OctoMap on the same rays, and the fusion's cost per cycle.
//
// Ray sets are fixed and seeded: from a robot at field (0.3, -0.2) facing 0.4 rad, `rays` rays
// with bearings uniform within the camera's +-40 degrees and lengths uniform in 0.5-4.5 m, all
// ending on an obstacle. The mapper gets them as scanlines from the robot's origin with an
// endpoint covariance of (0.5 cell)^2 I and an exact pose, so that each endpoint touches a few
// cells as OctoMap's single voxel does; OctoMap (OcTree(res)) inserts the same endpoints with
// z = res/2 from the same origin with insertPointCloud, which, like the mapper, updates each cell
// once per scan. The mapper runs as the real plugin in a Pipeline, one runCycle() per iteration,
// with the simulated time advancing 33 ms per cycle; both maps persist across iterations, so
// what is timed is the steady state of a robot looking at the same scene.

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

namespace {

constexpr double kRobotX = 0.3;      // m
constexpr double kRobotY = -0.2;     // m
constexpr double kRobotTheta = 0.4;  // rad

const fovea::Registry& registry() {
  static const fovea::Registry reg(fovea::Registry::defaultSearchPath());
  return reg;
}

// Robot-frame ray endpoints, m.
std::vector<Eigen::Vector2d> rays(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> bearing(-0.6981317, 0.6981317);
  std::uniform_real_distribution<double> length(0.5, 4.5);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < count; ++i) {
    const double b = bearing(rng);
    const double l = length(rng);
    out.emplace_back(l * std::cos(b), l * std::sin(b));
  }
  return out;
}

FieldDimensions field(double length, double width) {
  FieldDimensions f;
  f.length = length;
  f.width = width;
  f.borderStripWidth = 1.0;
  return f;
}

fovea::PipelineConfig config(const std::map<std::string, std::string>& providers, double cellSize) {
  fovea::PipelineConfig c;
  for (const auto& [representation, module] : providers) {
    c.providers[representation] = {YAML::Node(module), {}};
    c.parameters[module]["cellSize"] = {YAML::Node(cellSize), {}};
  }
  return c;
}

struct MapperRig {
  std::unique_ptr<fovea::Pipeline> pipeline;
  double time = 0.0;

  MapperRig(double cellSize, int rayCount, const FieldDimensions& f) {
    fovea::PlatformSpec platform;
    platform.provides = {{"FrameInfo", &fovea::typeOps<FrameInfo>()},
                         {"FieldDimensions", &fovea::typeOps<FieldDimensions>()},
                         {"ObstaclePercept", &fovea::typeOps<ObstaclePercept>()},
                         {"RobotPose", &fovea::typeOps<RobotPose>()}};
    pipeline = std::make_unique<fovea::Pipeline>(config({{"VisionObstacleLayer", "VisionObstacleMapper"}}, cellSize),
                                                 registry(), platform);
    fovea::Blackboard& bb = pipeline->blackboard();
    bb.get<FieldDimensions>() = f;
    RobotPose& pose = bb.get<RobotPose>();
    pose.x = kRobotX;
    pose.y = kRobotY;
    pose.theta = kRobotTheta;
    pose.covariance.setZero();
    pose.valid = true;
    for (const Eigen::Vector2d& end : rays(rayCount, 20110101u)) {
      ObstacleScanline s;
      s.groundEnd = end;
      s.endsOnObstacle = true;
      s.endCovariance = Eigen::Matrix2d::Identity() * (0.25 * cellSize * cellSize);
      bb.get<ObstaclePercept>().scanlines.push_back(s);
    }
  }
  void cycle() {
    time += 0.033;
    pipeline->blackboard().get<FrameInfo>().time = time;
    pipeline->blackboard().get<ObstaclePercept>().time = time;  // a new image each cycle
    pipeline->runCycle();
  }
};

void mapperCycle(benchmark::State& state, double cellSize, int rayCount, double length, double width) {
  MapperRig rig(cellSize, rayCount, field(length, width));
  rig.cycle();  // allocates the grid
  for (auto _ : state) rig.cycle();
  const OccupancyLayer& layer = rig.pipeline->blackboard().get<OccupancyLayer>("VisionObstacleLayer");
  state.counters["cells"] = static_cast<double>(layer.cells.size());
  benchmark::DoNotOptimize(layer.cells.data());
}

void octomapCycle(benchmark::State& state, double resolution, int rayCount) {
  octomap::OcTree tree(resolution);
  const float z = static_cast<float>(0.5 * resolution);
  const Eigen::Rotation2Dd rotation(kRobotTheta);
  octomap::Pointcloud cloud;
  for (const Eigen::Vector2d& end : rays(rayCount, 20110101u)) {
    const Eigen::Vector2d p = Eigen::Vector2d(kRobotX, kRobotY) + rotation * end;
    cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), z);
  }
  const octomap::point3d origin(static_cast<float>(kRobotX), static_cast<float>(kRobotY), z);
  tree.insertPointCloud(cloud, origin);
  for (auto _ : state) tree.insertPointCloud(cloud, origin);
  state.counters["nodes"] = static_cast<double>(tree.size());
}

// Fusion alone: the layers come from the platform, filled once by a mapper pipeline.
void fusionCycle(benchmark::State& state, double cellSize, double length, double width) {
  const FieldDimensions f = field(length, width);
  MapperRig vision(cellSize, 640, f);
  vision.cycle();
  fovea::PlatformSpec staticPlatform;
  staticPlatform.provides = {{"FieldDimensions", &fovea::typeOps<FieldDimensions>()}};
  fovea::Pipeline statics(config({{"StaticObstacleLayer", "StaticObstacleMapper"}}, cellSize), registry(),
                          staticPlatform);
  statics.blackboard().get<FieldDimensions>() = f;
  statics.runCycle();

  fovea::PlatformSpec platform;
  platform.provides = {{"FrameInfo", &fovea::typeOps<FrameInfo>()},
                       {"VisionObstacleLayer", &fovea::typeOps<OccupancyLayer>()},
                       {"StaticObstacleLayer", &fovea::typeOps<OccupancyLayer>()}};
  fovea::PipelineConfig c;
  c.providers["ObstacleMap"] = {YAML::Node("ObstacleMapFusion"), {}};
  c.providers["ObstacleList"] = {YAML::Node("ObstacleMapFusion"), {}};
  fovea::Pipeline fusion(c, registry(), platform);
  fovea::Blackboard& bb = fusion.blackboard();
  bb.get<OccupancyLayer>("VisionObstacleLayer") =
      vision.pipeline->blackboard().get<OccupancyLayer>("VisionObstacleLayer");
  bb.get<OccupancyLayer>("StaticObstacleLayer") = statics.blackboard().get<OccupancyLayer>("StaticObstacleLayer");
  bb.get<FrameInfo>().time = vision.time;
  for (auto _ : state) fusion.runCycle();
  state.counters["obstacles"] = static_cast<double>(bb.get<ObstacleList>().obstacles.size());
}

void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
}

const bool kRegistered = [] {
  configure(benchmark::RegisterBenchmark("VisionObstacleMapper/res:5cm/rays:100", mapperCycle, 0.05, 100, 9.0, 6.0));
  configure(benchmark::RegisterBenchmark("VisionObstacleMapper/res:1cm/rays:640", mapperCycle, 0.01, 640, 9.0, 6.0));
  configure(benchmark::RegisterBenchmark("VisionObstacleMapper/res:5cm/rays:100/map:30x20", mapperCycle, 0.05, 100,
                                         30.0, 20.0));
  configure(benchmark::RegisterBenchmark("VisionObstacleMapper/res:1cm/rays:640/map:30x20", mapperCycle, 0.01, 640,
                                         30.0, 20.0));
  configure(benchmark::RegisterBenchmark("OctoMap/res:5cm/rays:100", octomapCycle, 0.05, 100));
  configure(benchmark::RegisterBenchmark("OctoMap/res:1cm/rays:640", octomapCycle, 0.01, 640));
  configure(benchmark::RegisterBenchmark("ObstacleMapFusion/field:9x6/res:5cm", fusionCycle, 0.05, 9.0, 6.0));
  configure(benchmark::RegisterBenchmark("ObstacleMapFusion/field:9x6/res:1cm", fusionCycle, 0.01, 9.0, 6.0));
  return true;
}();

}  // namespace
