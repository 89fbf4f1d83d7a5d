// PathPlanner's cost per cycle at 5 cm on the 9 x 6 m field (1 m border: 220 x 160 cells), through
// the real plugin in a Pipeline: building the inflated cost grid from the fused map, then the
// search, with the chosen A* (8-connected, line-of-sight shortcuts) beside the alternative Theta*.
//
// The map looks like a match: known free cells in a 3 m disc round the robot, unknown (p = 0.5)
// elsewhere, ten robots (0.2 m discs, p = 0.95) at seeded places and the four goal posts; two
// of the robots walk (TrackedObstacles), one across the field 0.4 m behind the robot, so that
// predicting their lanes is part of every cycle's work (a lane across the way ahead would make
// the search detour instead, and the case would no longer be the one it measures).
//  PathPlanner/<algorithm>/across      from (-4, 0) to (4, 0.5), through the crowd
//  PathPlanner/<algorithm>/worst       the target boxed in by a ring of obstacles: the first
//                                      search exhausts every reachable cell, then the nearest
//                                      reachable cell is found and planned to (the most work a
//                                      cycle can do on this map)
// Counters: the path's length (m) and cost (m) and the cells the search expanded, the same every
// iteration (deterministic inputs).

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "representations/behavior/NavigationTarget.h"
#include "representations/behavior/Path.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TrackedObstacles.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/RobotDescription.h"

namespace {

const fovea::Registry& plannerRegistry() {
  static const fovea::Registry reg(fovea::Registry::defaultSearchPath());
  return reg;
}

template <class T>
fovea::Dependency platformInput(const std::string& name) {
  return {name, &fovea::typeOps<T>()};
}

void disc(ObstacleMap& m, const Eigen::Vector2d& centre, double radius) {
  const fovea::CellIndex c = m.geometry.cellOf(centre);
  const int r = static_cast<int>(std::ceil(radius / m.geometry.cellSize()));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const fovea::CellIndex d = c + fovea::CellIndex(dx, dy);
      if (!m.geometry.contains(d) || (m.geometry.centreOf(d) - centre).norm() > radius) continue;
      m.probability[m.geometry.index(d)] = 0.95f;
      m.known[m.geometry.index(d)] = 1;
    }
  }
}

ObstacleMap crowdedMap(const Eigen::Vector2d& robot, bool boxTarget, const Eigen::Vector2d& target) {
  ObstacleMap m;
  m.geometry = fovea::GridGeometry({-5.5, -4.0}, 0.05, 220, 160);
  m.probability.assign(m.geometry.cellCount(), 0.5f);
  m.known.assign(m.geometry.cellCount(), 0);
  for (std::size_t i = 0; i < m.geometry.cellCount(); ++i) {
    if ((m.geometry.centreOf(m.geometry.cellAt(i)) - robot).norm() < 3.0) {
      m.probability[i] = 0.1f;
      m.known[i] = 1;
    }
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-3.0, 3.0), y(-2.5, 2.5);
  for (int k = 0; k < 10; ++k) disc(m, {x(rng), y(rng)}, 0.2);
  for (const double px : {-4.5, 4.5}) {
    for (const double py : {-1.3, 1.3}) disc(m, {px, py}, 0.05);
  }
  if (boxTarget) {
    for (double a = 0.0; a < 2.0 * M_PI; a += 0.02)
      disc(m, target + 0.6 * Eigen::Vector2d(std::cos(a), std::sin(a)), 0.05);
  }
  return m;
}

void plan(benchmark::State& state, const std::string& algorithm, bool worst) {
  fovea::PipelineConfig config;
  config.file = "bench";
  config.providers["Path"] = {YAML::Node("PathPlanner"), {}};
  config.parameters["PathPlanner"]["algorithm"] = {YAML::Node(algorithm), {}};
  fovea::PlatformSpec platform;
  platform.provides = {
      platformInput<ObstacleMap>("ObstacleMap"),           platformInput<RobotPose>("RobotPose"),
      platformInput<NavigationTarget>("NavigationTarget"), platformInput<FrameInfo>("FrameInfo"),
      platformInput<RobotDescription>("RobotDescription"), platformInput<TrackedObstacles>("TrackedObstacles")};
  fovea::Pipeline pipeline(config, plannerRegistry(), platform);
  fovea::Blackboard& bb = pipeline.blackboard();
  const Eigen::Vector2d robot(-4.0, 0.0);
  const Eigen::Vector2d target(4.0, 0.5);
  bb.get<ObstacleMap>() = crowdedMap(robot, worst, target);
  RobotPose& pose = bb.get<RobotPose>();
  pose.x = robot.x();
  pose.y = robot.y();
  pose.valid = true;
  bb.get<NavigationTarget>() = {true, fovea::Pose2(target, 0.0)};
  bb.get<RobotDescription>().body.radius = 0.12;
  bb.get<RobotDescription>().walk.maxForwardSpeed = 0.25;
  bb.get<TrackedObstacles>().obstacles = {{{-4.4, -0.6}, {0.0, 0.2}, 0.12, 5.0, 150},
                                          {{-3.0, 0.8}, {0.15, -0.15}, 0.12, 5.0, 150}};
  double time = 0.0;
  for (auto _ : state) {
    bb.get<FrameInfo>().time = time;
    bb.get<TrackedObstacles>().time = time;
    pipeline.runCycle();
    time += 0.033;
  }
  const Path& path = bb.get<Path>();
  if (!path.valid || path.targetReachable == worst) state.SkipWithError("the planner did not plan the expected path");
  state.counters["length"] = path.length;
  state.counters["cost"] = path.cost;
  state.counters["expansions"] = static_cast<double>(path.expansions);
}

}  // namespace

BENCHMARK_CAPTURE(plan, aStar_across, std::string("aStar"), false)
    ->Name("PathPlanner/aStar/across")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(plan, thetaStar_across, std::string("thetaStar"), false)
    ->Name("PathPlanner/thetaStar/across")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(plan, aStar_worst, std::string("aStar"), true)
    ->Name("PathPlanner/aStar/worst")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(plan, thetaStar_worst, std::string("thetaStar"), true)
    ->Name("PathPlanner/thetaStar/worst")
    ->Unit(benchmark::kMicrosecond);
