#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "fovea/testing/Harness.h"
#include "representations/behavior/NavigationTarget.h"
#include "representations/behavior/Path.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TrackedObstacles.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/RobotDescription.h"

namespace {

using fovea::testing::ModuleHarness;
using fovea::testing::Platform;
using Values = std::map<std::string, YAML::Node>;

constexpr double kRadius = 0.15;  // the test robot's body radius

/// A 9 x 6 m field's carpet (1 m border) at 5 cm, every cell known free.
ObstacleMap freeMap() {
  ObstacleMap m;
  m.geometry = fovea::GridGeometry({-5.5, -4.0}, 0.05, 220, 160);
  m.probability.assign(m.geometry.cellCount(), 0.1f);
  m.known.assign(m.geometry.cellCount(), 1);
  return m;
}

/// Marks the cells within `radius` of `centre` occupied: a robot or a pole on the map.
void addObstacle(ObstacleMap& m, const Eigen::Vector2d& centre, double radius) {
  for (std::size_t i = 0; i < m.probability.size(); ++i) {
    if ((m.geometry.centreOf(m.geometry.cellAt(i)) - centre).norm() <= radius) m.probability[i] = 0.95f;
  }
}

struct Planner {
  ModuleHarness h;
  explicit Planner(const Values& parameters = {})
      : h("PathPlanner", parameters, Platform().clock(&FrameInfo::time).provide<ObstacleMap>()) {
    h.get<RobotDescription>().body.radius = kRadius;
  }
  const Path& plan(const ObstacleMap& map, const Eigen::Vector2d& from, const fovea::Pose2& to, double time = 1.0) {
    h.get<ObstacleMap>() = map;
    RobotPose& pose = h.get<RobotPose>();
    pose.x = from.x();
    pose.y = from.y();
    h.get<NavigationTarget>() = {true, to};
    h.cycle(time);
    return h.get<Path>();
  }
};

/// The smallest distance from any point of the path's segments (sampled every 1 cm) to the
/// centre of an occupied cell.
double clearanceOf(const Path& path, const ObstacleMap& map) {
  double nearest = INFINITY;
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    const Eigen::Vector2d a = path.waypoints[k - 1], b = path.waypoints[k];
    const int steps = std::max(1, static_cast<int>((b - a).norm() / 0.01));
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector2d p = a + (b - a) * (double(s) / steps);
      for (std::size_t i = 0; i < map.probability.size(); ++i) {
        if (map.probability[i] > 0.7f)
          nearest = std::min(nearest, (map.geometry.centreOf(map.geometry.cellAt(i)) - p).norm());
      }
    }
  }
  return nearest;
}

TEST(PathPlanner, WalksStraightOverFreeFieldAndRoundAnObstacleWithTheRobotsRadius) {
  Planner planner;
  const Path& open = planner.plan(freeMap(), {-2.0, 0.0}, {2.0, 0.0, 0.0});
  ASSERT_TRUE(open.valid);
  EXPECT_TRUE(open.targetReachable);
  EXPECT_EQ(open.waypoints.size(), 2u);
  EXPECT_NEAR(open.length, 4.0, 1e-9);
  EXPECT_EQ(open.waypoints.front(), Eigen::Vector2d(-2.0, 0.0));
  EXPECT_EQ(open.waypoints.back(), Eigen::Vector2d(2.0, 0.0));

  for (const std::string algorithm : {"aStar", "thetaStar"}) {
    Planner p({{"algorithm", YAML::Node(algorithm)}, {"clearance", YAML::Node(0.05)}});
    ObstacleMap map = freeMap();
    addObstacle(map, {0.0, 0.0}, 0.2);  // a robot in the way
    const Path& path = p.plan(map, {-2.0, 0.0}, {2.0, 0.0, 0.0});
    ASSERT_TRUE(path.valid) << algorithm;
    EXPECT_TRUE(path.targetReachable);
    EXPECT_GT(path.waypoints.size(), 2u);
    // The inflation keeps the robot's centre at least its radius plus the clearance from every
    // occupied cell centre, less the half-diagonal a line through cell centres may cut.
    EXPECT_GE(clearanceOf(path, map), kRadius + 0.05 - 0.036) << algorithm;
    // A detour round a 0.4 m obstacle with a 0.2 m margin and the proximity band is short.
    EXPECT_LT(path.length, 4.6) << algorithm;
    EXPECT_GE(path.cost, path.length);
  }
}

TEST(PathPlanner, NeverThroughAWallAndNoPathWhereThereIsNoWay) {
  Planner planner;
  ObstacleMap map = freeMap();
  for (double y = -4.0; y <= 4.0; y += 0.02) addObstacle(map, {0.0, y}, 0.03);  // wall across the field and border
  const Path& path = planner.plan(map, {-2.0, 0.0}, {2.0, 0.0, 0.0});
  // Nothing beyond the wall is reachable: the planner goes to the reachable point nearest the
  // target, at the wall's face, and says the target itself is not reachable.
  ASSERT_TRUE(path.valid);
  EXPECT_FALSE(path.targetReachable);
  EXPECT_LT(path.target.x, 0.0);
  EXPECT_GT(path.target.x, -0.4);
  EXPECT_NEAR(path.target.y, 0.0, 0.05);
  for (const Eigen::Vector2d& w : path.waypoints) EXPECT_LT(w.x(), 0.0);
}

TEST(PathPlanner, ATargetInsideAnObstacleBecomesTheNearestReachablePose) {
  Planner planner;
  ObstacleMap map = freeMap();
  // The target 5 cm off the obstacle's centre towards the robot: the robot's side is nearest.
  addObstacle(map, {1.05, 0.0}, 0.25);
  const Path& path = planner.plan(map, {-2.0, 0.0}, {1.0, 0.0, 0.7});
  ASSERT_TRUE(path.valid);
  EXPECT_FALSE(path.targetReachable);
  // The obstacle's edge cells (0.25 m) plus the robot's radius and clearance: the nearest
  // passable cell lies about 0.45 m from the obstacle's centre, on the robot's side.
  const double distance = (path.target.translation() - Eigen::Vector2d(1.05, 0.0)).norm();
  EXPECT_GT(distance, 0.25 + kRadius);
  EXPECT_LT(distance, 0.25 + kRadius + 0.05 + 0.1);
  EXPECT_LT(path.target.x, 1.0);
  EXPECT_DOUBLE_EQ(path.target.theta, 0.7);
  EXPECT_EQ(path.waypoints.back(), path.target.translation());
}

TEST(PathPlanner, UnknownCellsCostMoreThanFreeOnes) {
  // A straight way through unknown cells against a known free detour of about 15 % more length:
  // with unknown cells half again as costly, the detour wins; with them as cheap as free, not.
  ObstacleMap map = freeMap();
  for (std::size_t i = 0; i < map.probability.size(); ++i) {
    const Eigen::Vector2d c = map.geometry.centreOf(map.geometry.cellAt(i));
    if (std::abs(c.y()) < 0.6 && std::abs(c.x()) < 1.2) {
      map.probability[i] = 0.5f;
      map.known[i] = 0;
    }
  }
  Planner cautious({{"unknownCost", YAML::Node(0.5)}});
  const Path& detour = cautious.plan(map, {-2.0, 0.0}, {2.0, 0.0, 0.0});
  ASSERT_TRUE(detour.valid);
  double widest = 0.0;
  for (const Eigen::Vector2d& w : detour.waypoints) widest = std::max(widest, std::abs(w.y()));
  EXPECT_GE(widest, 0.55);
  Planner careless({{"unknownCost", YAML::Node(0.0)}});
  const Path& straight = careless.plan(map, {-2.0, 0.0}, {2.0, 0.0, 0.0});
  EXPECT_NEAR(straight.length, 4.0, 1e-9);
}

TEST(PathPlanner, AStartTooCloseToAnObstacleStepsAwayFirst) {
  Planner planner;
  ObstacleMap map = freeMap();
  addObstacle(map, {0.0, 0.0}, 0.1);
  // 0.2 m from the obstacle's centre: inside the 0.1 + 0.15 + 0.05 m blocked zone.
  const Path& path = planner.plan(map, {-0.2, 0.0}, {-2.0, 0.0, 0.0});
  ASSERT_TRUE(path.valid);
  EXPECT_TRUE(path.targetReachable);
  ASSERT_GE(path.waypoints.size(), 3u);
  EXPECT_EQ(path.waypoints[0], Eigen::Vector2d(-0.2, 0.0));
  EXPECT_LT(path.waypoints[1].x(), -0.2);
}

TEST(PathPlanner, NoTargetNoPathAndAnUnknownAlgorithmIsAConfigurationError) {
  Planner planner;
  planner.h.get<ObstacleMap>() = freeMap();
  planner.h.get<NavigationTarget>().active = false;
  planner.h.cycle(0.0);
  EXPECT_FALSE(planner.h.get<Path>().valid);
  EXPECT_TRUE(planner.h.get<Path>().waypoints.empty());
  EXPECT_EQ(fovea::testing::configError([] {
              ModuleHarness("PathPlanner", {{"algorithm", YAML::Node("dijkstra")}}, Platform().provide<ObstacleMap>());
            }),
            "test: module 'PathPlanner': algorithm 'dijkstra' is unknown (expected 'aStar' or 'thetaStar')");
}

TEST(PathPlanner, PlansOnTheMapsItsParameterNamesCombinedMostOccupiedFirst) {
  // Two map sources: free everywhere, and one that knows only an obstacle on the straight way.
  YAML::Node maps;
  maps.push_back("FreeMap");
  maps.push_back("PoleMap");
  ModuleHarness h("PathPlanner", {{"maps", maps}},
                  Platform().clock(&FrameInfo::time).provide<ObstacleMap>("FreeMap").provide<ObstacleMap>("PoleMap"));
  h.get<RobotDescription>().body.radius = kRadius;
  h.get<ObstacleMap>("FreeMap") = freeMap();
  ObstacleMap pole = freeMap();
  std::fill(pole.known.begin(), pole.known.end(), 0);
  std::fill(pole.probability.begin(), pole.probability.end(), 0.5f);
  for (std::size_t i = 0; i < pole.probability.size(); ++i) {
    if ((pole.geometry.centreOf(pole.geometry.cellAt(i)) - Eigen::Vector2d(0.0, 0.0)).norm() <= 0.1) {
      pole.probability[i] = 0.95f;
      pole.known[i] = 1;
    }
  }
  h.get<ObstacleMap>("PoleMap") = pole;
  h.get<RobotPose>().x = -2.0;
  h.get<NavigationTarget>() = {true, {2.0, 0.0, 0.0}};
  h.cycle(1.0);
  const Path& path = h.get<Path>();
  ASSERT_TRUE(path.valid);
  EXPECT_GT(path.length, 4.01) << "the pole of the second map is walked round";
  EXPECT_GE(clearanceOf(path, pole), kRadius + 0.05 - 1e-6);
  // Maps of different grids cannot be combined.
  ObstacleMap coarse;
  coarse.geometry = fovea::GridGeometry({-5.5, -4.0}, 0.1, 110, 80);
  coarse.probability.assign(coarse.geometry.cellCount(), 0.5f);
  coarse.known.assign(coarse.geometry.cellCount(), 0);
  h.get<ObstacleMap>("PoleMap") = coarse;
  try {
    h.cycle(2.0);
    ADD_FAILURE() << "no error for maps of different grids";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("map 'PoleMap' has 110 x 80 cells of 0.1 m, but 'FreeMap' has 220 x 160 "
                                         "cells of 0.05 m; combined maps need the same grid"),
              std::string::npos)
        << e.what();
  }
}

/// The path's y where it crosses x (the first segment spanning it).
double crossingAt(const Path& path, double x) {
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    const Eigen::Vector2d a = path.waypoints[k - 1], b = path.waypoints[k];
    if ((a.x() - x) * (b.x() - x) <= 0.0 && a.x() != b.x())
      return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
  }
  return NAN;
}

TEST(PathPlanner, KeepsOutOfTheLaneAWalkerIsAboutToTakeWhereTheyCouldMeet) {
  const Values flat = {{"proximityCost", YAML::Node(0.0)}};
  const Eigen::Vector2d from(-2.0, 0.0);
  const fovea::Pose2 to(2.0, 0.0, 0.0);
  auto planWith = [&](const TrackedObstacle& walker) {
    Planner planner(flat);
    planner.h.get<RobotDescription>().walk.maxForwardSpeed = 0.25;
    planner.h.get<TrackedObstacles>().obstacles = {walker};
    planner.h.get<TrackedObstacles>().time = 1.0;
    return planner.plan(freeMap(), from, to, 1.0);
  };
  // Standing 0.5 m to the side of the straight way: nothing blocks it.
  const Path standing = planWith({{-1.6, -0.5}, {0.0, 0.0}, 0.12, 5.0, 150});
  ASSERT_TRUE(standing.valid);
  EXPECT_NEAR(crossingAt(standing, -1.6), 0.0, 1e-9);
  // Walking towards the way at 0.2 m/s: in 3 s (predictionHorizon) it reaches y = 0.1, where the
  // robot, 0.41 m away, could be by then. The path passes the lane beyond the walker's radius
  // and the inflation (0.12 + 0.15 + 0.05 m) past its predicted front, or behind the walker.
  const Path crossing = planWith({{-1.6, -0.5}, {0.0, 0.2}, 0.12, 5.0, 150});
  ASSERT_TRUE(crossing.valid);
  EXPECT_TRUE(crossing.targetReachable);
  const double y = crossingAt(crossing, -1.6);
  const double keep = 0.12 + kRadius + 0.05 - 0.036;  // shortcuts run between cell centres
  EXPECT_TRUE(y >= 0.1 + keep || y <= -0.5 - keep) << y;
  // Walking away from the way: its lane does not meet the path.
  const Path away = planWith({{-1.6, -0.5}, {0.0, -0.2}, 0.12, 5.0, 150});
  EXPECT_NEAR(crossingAt(away, -1.6), 0.0, 1e-9);
  // The same walker 1.4 m further along the way: by the time the robot could be at its lane, it
  // has crossed (the robot walks 0.75 m in 3 s), so the way stays straight there.
  const Path ahead = planWith({{-0.2, -0.5}, {0.0, 0.2}, 0.12, 5.0, 150});
  EXPECT_NEAR(crossingAt(ahead, -0.2), 0.0, 1e-9);
}

TEST(PathPlanner, AStartInAWalkersLaneStepsOutOfItFirst) {
  Planner planner;
  planner.h.get<RobotDescription>().walk.maxForwardSpeed = 0.25;
  // A walker 0.45 m to the robot's right, coming straight at it at 0.2 m/s.
  planner.h.get<TrackedObstacles>().obstacles = {{{-2.0, -0.45}, {0.0, 0.2}, 0.12, 5.0, 150}};
  planner.h.get<TrackedObstacles>().time = 1.0;
  const Path& path = planner.plan(freeMap(), {-2.0, 0.0}, {2.0, 0.0, 0.0}, 1.0);
  ASSERT_TRUE(path.valid);
  ASSERT_GE(path.waypoints.size(), 3u);
  // The first step leaves the lane (|x + 2| beyond the walker's radius and the inflation) rather
  // than waiting in it.
  EXPECT_GE(std::abs(path.waypoints[1].x() + 2.0), 0.12 + kRadius + 0.05 - 0.036);
}

TEST(PathPlanner, ARobotInAWalkersWayStepsAsideNotAheadAndTakesAFragmentForARobot) {
  Planner planner;
  planner.h.get<RobotDescription>().walk.maxForwardSpeed = 0.25;
  // The robot stands at its target; a walker 0.5 m behind it on the y axis comes straight at it
  // at 0.15 m/s, mapped as a fragment of 0.03 m: a walker is taken as wide as the robot (0.15 m),
  // so the lane blocks 0.15 + 0.15 + 0.05 m round its predicted positions up to y = -0.05 + 0.35.
  planner.h.get<TrackedObstacles>().obstacles = {{{0.0, -0.5}, {0.0, 0.15}, 0.03, 5.0, 150}};
  planner.h.get<TrackedObstacles>().time = 1.0;
  const Path& path = planner.plan(freeMap(), {0.0, 0.0}, {0.0, 0.0, 0.0}, 1.0);
  ASSERT_TRUE(path.valid);
  ASSERT_GE(path.waypoints.size(), 2u);
  EXPECT_FALSE(path.targetReachable);
  // The nearest passable cell lies ahead (0.3 m along the walker's way); the robot steps aside
  // instead, out of the strip the walker will walk through (within a cell of its edge), and its
  // replaced target is aside too.
  const double strip = 0.15 + kRadius + 0.05 - 0.036;
  EXPECT_GE(std::abs(path.waypoints[1].x()), strip) << path.waypoints[1].transpose();
  EXPECT_GE(std::abs(path.target.x), strip) << path.target.translation().transpose();
}

// A standing track the map no longer lists (ObstacleTracker holds one lost near the robot) is an
// obstacle as wide as a robot where it stood; one the map lists is the map's.
TEST(PathPlanner, AStandingTrackTheMapNoLongerListsIsPlannedRoundAsARobot) {
  auto planWith = [](double unseen) {
    Planner planner;
    TrackedObstacle held{{0.0, 0.0}, {0.0, 0.0}, 0.03, 5.0, 150};
    held.unseen = unseen;
    planner.h.get<TrackedObstacles>().obstacles = {held};
    planner.h.get<TrackedObstacles>().time = 1.0;
    return planner.plan(freeMap(), {-1.0, 0.0}, {1.0, 0.0, 0.0}, 1.0);
  };
  const Path listed = planWith(0.0);
  ASSERT_TRUE(listed.valid);
  EXPECT_EQ(listed.waypoints.size(), 2u);  // straight through: the map has nothing there
  const Path held = planWith(1.5);
  ASSERT_TRUE(held.valid);
  ObstacleMap where = freeMap();
  addObstacle(where, {0.0, 0.0}, 0.01);
  // Round it beyond a robot's radius (0.15 m, the test robot's), its own and the clearance.
  EXPECT_GE(clearanceOf(held, where), 2.0 * kRadius + 0.05 - 0.036);
}

TEST(PathPlanner, ABudgetTooSmallKeepsTheLastPathWhileItIsFree) {
  // 200 expansions: enough for the straight line over free field (A* walks it cell by cell),
  // far too few once a costly unknown patch lies across it.
  Planner planner({{"maxExpansions", YAML::Node(200)}});
  ObstacleMap map = freeMap();
  const Path first = planner.plan(map, {-2.0, 0.0}, {2.0, 0.0, 0.0});
  ASSERT_TRUE(first.valid);
  for (std::size_t i = 0; i < map.probability.size(); ++i) {
    const Eigen::Vector2d c = map.geometry.centreOf(map.geometry.cellAt(i));
    if (std::abs(c.y()) < 0.6 && std::abs(c.x()) < 1.2) map.known[i] = 0;
  }
  const Path& kept = planner.plan(map, {-2.0, 0.0}, {2.0, 0.0, 0.0}, 2.0);
  ASSERT_TRUE(kept.valid);
  EXPECT_EQ(kept.waypoints, first.waypoints);
  EXPECT_EQ(kept.time, 1.0);  // the time of the plan it kept
  // An obstacle appears on the kept path: the planner drops it rather than walk into it, and
  // walks the partial path towards the expanded cell nearest the target instead.
  addObstacle(map, {0.0, 0.0}, 0.1);
  const Path& partial = planner.plan(map, {-2.0, 0.0}, {2.0, 0.0, 0.0}, 3.0);
  ASSERT_TRUE(partial.valid);
  EXPECT_FALSE(partial.targetReachable);
  EXPECT_EQ(partial.expansions, 200u);
  EXPECT_GT(partial.target.x, -2.0);
  EXPECT_LT(partial.target.x, 0.0);
  EXPECT_GE(clearanceOf(partial, map), kRadius + 0.05 - 0.036);
}

}  // namespace
