// Active gaze control's cost per cycle at 5 cm on the 9 x 6 m field (1 m border: 220 x 160 cells),
// through real plugins in a Pipeline.
//
// The map is a seeded mix that looks like a match: unknown cells (p = 0.5) with a known, mostly
// free disc of 3 m around the robot (p in 0.05-0.3) and a few occupied blobs (p = 0.9); the robot
// at (-1.5, 0.5) facing 0.3 rad with an elongated pose covariance, the ball seen 0.8 s ago at
// (1.0, -0.5), the 2024 field's goal posts as landmarks. Nothing is cached between cycles by the
// modules, so repeating a cycle on the same inputs is the per-cycle cost.
//  EntropyMapProvider/field:9x6/res:5cm          equation (2) over the map, landmark and ball blobs,
//                                                 the path term (camera footprint recorded; a
//                                                 planned path of 2.6 m with one corner),
//                                                 candidates (K = 8) over the feasible disc
//  EntropyMapProvider/field:9x6/res:5cm/lines:<0|1>  the same on configs/fields/kidsize-2024.yaml
//                                                 (its lines and centre circle; run from the
//                                                 repository root), line features off (0) or on (1)
//  ActiveGazeControl/field:9x6/res:5cm/K:<k>     FOVE (equation (7)) of K candidates and the current
//                                                 target, from the provider's EntropyMap and candidates

#include <benchmark/benchmark.h>

#include <cmath>
#include <exception>
#include <memory>
#include <random>
#include <string>

#include "FieldLoader.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "fovea/math/HeadKinematics.h"
#include "representations/behavior/EntropyMap.h"
#include "representations/behavior/GazeCandidates.h"
#include "representations/behavior/HeadMotionRequest.h"
#include "representations/behavior/Path.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/RobotDescription.h"

namespace {

const fovea::Registry& gazeRegistry() {
  static const fovea::Registry reg(fovea::Registry::defaultSearchPath());
  return reg;
}

template <class T>
fovea::Dependency platformEntry(const std::string& name) {
  return {name, &fovea::typeOps<T>()};
}

ObstacleMap matchMap(const Eigen::Vector2d& robot) {
  ObstacleMap m;
  m.geometry = fovea::GridGeometry({-5.5, -4.0}, 0.05, 220, 160);
  m.probability.assign(m.geometry.cellCount(), 0.5f);
  m.known.assign(m.geometry.cellCount(), 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> freeP(0.05f, 0.3f);
  for (std::size_t i = 0; i < m.geometry.cellCount(); ++i) {
    if ((m.geometry.centreOf(m.geometry.cellAt(i)) - robot).norm() < 3.0) {
      m.probability[i] = freeP(rng);
      m.known[i] = 1;
    }
  }
  std::uniform_real_distribution<double> x(-4.0, 4.0), y(-2.5, 2.5);
  for (int k = 0; k < 6; ++k) {
    const fovea::CellIndex c = m.geometry.cellOf({x(rng), y(rng)});
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const fovea::CellIndex d = c + fovea::CellIndex(dx, dy);
        if (!m.geometry.contains(d)) continue;
        m.probability[m.geometry.index(d)] = 0.9f;
        m.known[m.geometry.index(d)] = 1;
      }
  }
  return m;
}

FieldDimensions field2024() {
  FieldDimensions f;
  f.length = 9.0;
  f.width = 6.0;
  f.borderStripWidth = 1.0;
  for (const double x : {-4.5, 4.5}) {
    FieldGoal g;
    g.leftPost = {x, x < 0 ? -1.3 : 1.3};
    g.rightPost = {x, x < 0 ? 1.3 : -1.3};
    f.goals.push_back(g);
  }
  return f;
}

/// A pipeline over EntropyMapProvider (and optionally ActiveGazeControl), the inputs written once.
std::unique_ptr<fovea::Pipeline> gazePipeline(int candidates, bool withProvider, bool withControl,
                                              double lineFeatureGain = 0.0) {
  fovea::PipelineConfig config;
  config.file = "bench";
  fovea::PlatformSpec platform;
  platform.provides = {platformEntry<RobotPose>("RobotPose"), platformEntry<RobotDescription>("RobotDescription"),
                       platformEntry<FrameInfo>("FrameInfo"), platformEntry<CameraInfo>("CameraInfo")};
  if (withProvider) {
    config.providers["EntropyMap"] = {YAML::Node("EntropyMapProvider"), {}};
    config.parameters["EntropyMapProvider"]["candidates"] = {YAML::Node(candidates), {}};
    config.parameters["EntropyMapProvider"]["lineFeatureGain"] = {YAML::Node(lineFeatureGain), {}};
    for (const auto& d : {platformEntry<ObstacleMap>("ObstacleMap"), platformEntry<FieldDimensions>("FieldDimensions"),
                          platformEntry<JointAngles>("JointAngles"), platformEntry<BallModel>("BallModel"),
                          platformEntry<CameraMatrix>("CameraMatrix"), platformEntry<Path>("Path")})
      platform.provides.push_back(d);
  } else {
    platform.provides.push_back(platformEntry<EntropyMap>("EntropyMap"));
    platform.provides.push_back(platformEntry<GazeCandidates>("GazeCandidates"));
  }
  if (withControl) config.providers["HeadMotionRequest"] = {YAML::Node("ActiveGazeControl"), {}};
  auto pipeline = std::make_unique<fovea::Pipeline>(config, gazeRegistry(), platform);
  fovea::Blackboard& bb = pipeline->blackboard();
  RobotPose& pose = bb.get<RobotPose>();
  pose.x = -1.5;
  pose.y = 0.5;
  pose.theta = 0.3;
  pose.covariance = Eigen::Vector3d(0.09, 0.01, 0.02).asDiagonal();
  pose.positionEigenvalues = {0.09, 0.01};
  pose.valid = true;
  CameraInfo& camera = bb.get<CameraInfo>();
  camera.horizontalFov = 1.1345;
  if (withProvider) {
    bb.get<ObstacleMap>() = matchMap({pose.x, pose.y});
    bb.get<FieldDimensions>() = field2024();
    bb.get<JointAngles>().headTilt = 0.4;
    // The camera looks 0.4 rad down, straight ahead: the front term records its footprint.
    CameraMatrix& matrix = bb.get<CameraMatrix>();
    matrix.cameraInRobot = fovea::cameraInRobot(RobotDescription{}.head.chain(), 0.0, 0.0, 0.0, 0.4);
    matrix.valid = true;
    BallModel& ball = bb.get<BallModel>();
    ball.everSeen = true;
    ball.valid = true;
    ball.position = {1.0, -0.5};
    ball.covariance = Eigen::Vector4d(0.04, 0.04, 0.1, 0.1).asDiagonal();
    ball.timeSinceLastSeen = 0.8;
    Path& path = bb.get<Path>();
    path.valid = true;
    path.waypoints = {{pose.x, pose.y}, {-0.3, 0.9}, {0.5, -0.2}};
  }
  return pipeline;
}

void runCycles(benchmark::State& state, fovea::Pipeline& pipeline) {
  double time = 0.0;
  for (auto _ : state) {
    pipeline.blackboard().get<FrameInfo>().time = time;
    pipeline.runCycle();
    time += 0.033;
  }
}

void entropyMapProvider(benchmark::State& state) {
  auto pipeline = gazePipeline(8, true, false);
  runCycles(state, *pipeline);
  state.counters["candidates"] = static_cast<double>(pipeline->blackboard().get<GazeCandidates>().candidates.size());
}

void entropyMapProviderOnTheFieldFile(benchmark::State& state) {
  auto pipeline = gazePipeline(8, true, false, state.range(0) != 0 ? 1.0 : 0.0);
  try {
    pipeline->blackboard().get<FieldDimensions>() = fovea::loadField("configs/fields/kidsize-2024.yaml");
  } catch (const std::exception&) {
    state.SkipWithError("run fovea-bench from the repository root: configs/fields/kidsize-2024.yaml not found");
    return;
  }
  runCycles(state, *pipeline);
  state.counters["sources"] = static_cast<double>(pipeline->blackboard().get<EntropyMap>().sources.size());
}

void activeGazeControl(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  auto source = gazePipeline(k, true, false);
  source->runCycle();
  auto pipeline = gazePipeline(k, false, true);
  pipeline->blackboard().get<EntropyMap>() = source->blackboard().get<EntropyMap>();
  pipeline->blackboard().get<GazeCandidates>() = source->blackboard().get<GazeCandidates>();
  runCycles(state, *pipeline);
  state.counters["candidates"] = static_cast<double>(pipeline->blackboard().get<GazeCandidates>().candidates.size());
}

}  // namespace

BENCHMARK(entropyMapProvider)->Name("EntropyMapProvider/field:9x6/res:5cm")->Unit(benchmark::kMicrosecond);
BENCHMARK(entropyMapProviderOnTheFieldFile)
    ->Name("EntropyMapProvider/field:9x6/res:5cm")
    ->ArgName("lines")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(activeGazeControl)
    ->Name("ActiveGazeControl/field:9x6/res:5cm")
    ->ArgName("K")
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Unit(benchmark::kMicrosecond);
