// The Evaluator's navigation metrics (modules/evaluation/Evaluator/Navigation.cpp) on hand-built
// ground truth whose figures are known, and the two map sources (GroundTruthObstacleMapper,
// SectorObstacleMapper) the navigation experiment plans on, through the module harness.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "Navigation.h"
#include "fovea/testing/Harness.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/SectorObstacleModel.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/GroundTruth.h"

namespace {

constexpr double kRobot = 0.12;  // m, the robot's radius
const fovea::GridGeometry kCarpet = fovea::GridGeometry::covering({-3.7, -2.7}, {3.7, 2.7}, 0.05);

GroundTruth truthAt(const Eigen::Vector2d& robot, const Eigen::Vector2d& ball) {
  GroundTruth t;
  t.robotPose = fovea::Pose2(robot, 0.0);
  t.ballPosition = ball;
  t.ballRadius = 0.0325;
  return t;
}

TrueObject pole(const Eigen::Vector2d& at, double radius = 0.1) { return {"pole", at, "pole", radius, false}; }

TEST(NavigationMetrics, CountsEachContactOnceAndItsSecondsOnce) {
  Navigation navigation;
  NavigationMetrics m;
  const NavigationSettings settings;
  GroundTruth truth = truthAt({0.0, 0.0}, {2.5, 2.0});
  // An object of radius 0.1 passes through the robot (radius 0.12) at 0.5 m/s, sampled every
  // 0.1 s at x = 0.5, 0.45, ..., -0.5: in contact (|x| < 0.22) at x = 0.2 .. -0.2, 9 cycles.
  // A second object stands touching the robot during the same cycles: still one second count.
  for (int k = 0; k <= 20; ++k) {
    const double x = 0.5 - 0.05 * k;
    std::vector<TrueObject> objects = {pole({x, 0.0})};
    objects.push_back(pole(k >= 6 && k <= 14 ? Eigen::Vector2d(0.0, 0.2) : Eigen::Vector2d(0.0, 1.0)));
    navigation.observe(objects, truth, kRobot, 0.1 * k, kCarpet, settings, m);
  }
  EXPECT_EQ(m.collisions, 2u);
  EXPECT_NEAR(m.collisionSeconds, 0.9, 1e-9);
  // The first object comes back: a new contact event.
  navigation.observe({pole({0.1, 0.0}), pole({0.0, 1.0})}, truth, kRobot, 2.1, kCarpet, settings, m);
  EXPECT_EQ(m.collisions, 3u);
  EXPECT_NEAR(m.collisionSeconds, 1.0, 1e-9);
}

TEST(NavigationMetrics, PutsEachContactDownToAWalkerWalkingInOrThePathLeadingIn) {
  const NavigationSettings settings;
  auto walker = [](const Eigen::Vector2d& at) { return TrueObject{"walker", at, "robot", 0.12, true}; };
  Path ahead;
  ahead.valid = true;
  // A walker comes at the standing robot from +x at 0.5 m/s: it walked in, whatever the path.
  {
    Navigation navigation;
    NavigationMetrics m;
    GroundTruth truth = truthAt({0.0, 0.0}, {2.5, 2.0});
    ahead.waypoints = {{0.0, 0.0}, {1.0, 0.0}};
    for (int k = 0; k <= 10; ++k)
      navigation.observe({walker({0.5 - 0.05 * k, 0.0})}, truth, kRobot, 0.1 * k, kCarpet, settings, m, &ahead);
    EXPECT_EQ(m.collisions, 1u);
    EXPECT_EQ(m.collisionsWalkedInto, 1u);
    EXPECT_EQ(m.collisionsPathInto, 0u);
  }
  // The robot walks at 0.5 m/s into a walker standing on its way, the path leading straight in;
  // then, a second time, with the path leading away to the side: a follower's contact.
  for (const bool into : {true, false}) {
    Navigation navigation;
    NavigationMetrics m;
    for (int k = 0; k <= 10; ++k) {
      const Eigen::Vector2d robot(0.05 * k, 0.0);
      ahead.waypoints = {robot, into ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(robot.x() - 0.5, 1.0)};
      navigation.observe({walker({0.5, 0.0})}, truthAt(robot, {2.5, 2.0}), kRobot, 0.1 * k, kCarpet, settings, m,
                         &ahead);
    }
    EXPECT_EQ(m.collisions, 1u);
    EXPECT_EQ(m.collisionsWalkedInto, 0u);
    EXPECT_EQ(m.collisionsPathInto, into ? 1u : 0u);
  }
}

TEST(NavigationMetrics, ShortestPathIsTheStraightLineOrTheTangentsRoundAnObstacle) {
  const double reach = kRobot + 0.0325 + 0.15;
  // Free carpet: the straight line until the robot's centre is within reach of the ball.
  EXPECT_NEAR(Navigation::shortestPath({}, {-2.0, 0.0}, {1.0, 0.0}, reach, kRobot, kCarpet), 3.0 - reach, 0.02);
  // A pole of radius 0.1 half-way: the robot's centre keeps 0.22 m from it. The shortest way from
  // A to B round a circle of radius R with both at distance d from its centre is two tangents and
  // an arc, 2 sqrt(d^2 - R^2) + R (pi - 2 acos(R / d)); the last tangent is cut at the reach.
  const double r = 0.22;
  const double d = 1.0;
  const double around = 2.0 * std::sqrt(d * d - r * r) + r * (std::numbers::pi - 2.0 * std::acos(r / d));
  EXPECT_NEAR(Navigation::shortestPath({pole({0.0, 0.0})}, {-1.0, 0.0}, {1.0, 0.0}, reach, kRobot, kCarpet),
              around - reach, 0.03);
  // The ball boxed in by a ring of poles: no way.
  std::vector<TrueObject> ring;
  for (int k = 0; k < 24; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 24.0;
    ring.push_back(pole(Eigen::Vector2d(1.0, 0.0) + 0.8 * Eigen::Vector2d(std::cos(a), std::sin(a))));
  }
  EXPECT_LT(Navigation::shortestPath(ring, {-2.0, 0.0}, {1.0, 0.0}, reach, kRobot, kCarpet), 0.0);
}

TEST(NavigationMetrics, TimeToBallAndPathLengthRatioOfAStraightWalk) {
  Navigation navigation;
  NavigationMetrics m;
  const NavigationSettings settings;
  const double reach = kRobot + 0.0325 + settings.ballReach;
  // 0.2 m/s straight at a ball 2 m ahead, every 0.05 s: in reach once 2 - x <= reach.
  for (int k = 0; k <= 300; ++k) {
    const double x = std::min(2.0, 0.01 * k);
    navigation.observe({}, truthAt({x, 0.0}, {2.0, 0.0}), kRobot, 0.05 * k, kCarpet, settings, m);
  }
  ASSERT_TRUE(m.ballReached);
  const int first = static_cast<int>(std::ceil((2.0 - reach) / 0.01 - 1e-9));
  EXPECT_NEAR(m.timeToBall, 0.05 * first, 1e-9);
  EXPECT_NEAR(m.pathLength, 0.01 * first, 1e-9);
  EXPECT_NEAR(m.shortestPath, 2.0 - reach, 0.02);
  EXPECT_NEAR(m.pathLengthRatio, m.pathLength / m.shortestPath, 1e-12);
  EXPECT_EQ(m.collisions, 0u);
  // A walk that never comes near the ball.
  Navigation away;
  NavigationMetrics n;
  for (int k = 0; k <= 10; ++k)
    away.observe({}, truthAt({-0.1 * k, 0.0}, {2.0, 0.0}), kRobot, 0.1 * k, kCarpet, settings, n);
  EXPECT_FALSE(n.ballReached);
  EXPECT_NEAR(n.pathLength, 1.0, 1e-9);
  EXPECT_EQ(n.pathLengthRatio, 0.0);
}

TEST(NavigationMetrics, PathObservedIsTheShareOfTheCorridorSeenWithinTheWindow) {
  const fovea::GridGeometry coverage = fovea::GridGeometry::covering({-3.7, -2.7}, {3.7, 2.7}, 0.1);
  const NavigationSettings settings;
  Path path;
  path.valid = true;
  path.waypoints = {{0.0, 0.0}, {3.0, 0.0}};
  const GroundTruth truth = truthAt({0.0, 0.0}, {3.2, 0.0});
  auto share = [&](const std::vector<double>& lastSeen, double now) {
    Navigation navigation;
    NavigationMetrics m;
    navigation.scorePath(path, truth, coverage, lastSeen, now, settings, m);
    EXPECT_EQ(m.pathCycles, 1u);
    return m.pathObserved;
  };
  const double never = -std::numeric_limits<double>::infinity();
  std::vector<double> lastSeen(coverage.cellCount(), never);
  EXPECT_EQ(share(lastSeen, 10.0), 0.0);
  std::fill(lastSeen.begin(), lastSeen.end(), 8.1);
  EXPECT_EQ(share(lastSeen, 10.0), 100.0);  // 1.9 s ago: within the 2 s window
  EXPECT_EQ(share(lastSeen, 10.2), 0.0);    // 2.1 s ago
  // The corridor is symmetric about the path: the cells left of it are half.
  for (std::size_t i = 0; i < lastSeen.size(); ++i)
    lastSeen[i] = coverage.centreOf(coverage.cellAt(i)).y() > 0.0 ? 10.0 : never;
  EXPECT_NEAR(share(lastSeen, 10.0), 50.0, 1e-9);
  // Only the first 1.5 m count: cells seen beyond 1.75 m change nothing.
  for (std::size_t i = 0; i < lastSeen.size(); ++i)
    if (coverage.centreOf(coverage.cellAt(i)).x() > 1.75) lastSeen[i] = 10.0;
  EXPECT_NEAR(share(lastSeen, 10.0), 50.0, 1e-9);
  // No valid path: no cycle scored.
  Navigation navigation;
  NavigationMetrics m;
  path.valid = false;
  navigation.scorePath(path, truth, coverage, lastSeen, 10.0, settings, m);
  EXPECT_EQ(m.pathCycles, 0u);
}

FieldDimensions smallField() {
  FieldDimensions f;
  f.length = 6.0;
  f.width = 4.0;
  f.borderStripWidth = 0.7;
  f.goals.clear();
  f.poles.clear();
  return f;
}

TEST(GroundTruthObstacleMapper, StampsTheTrueRobotsAndObstaclesAndKnowsEveryOtherCellFree) {
  fovea::testing::ModuleHarness h("GroundTruthObstacleMapper", {}, fovea::testing::Platform().clock(&FrameInfo::time));
  h.get<FieldDimensions>() = smallField();
  GroundTruth& truth = h.get<GroundTruth>();
  truth.robots.push_back({"opponent", {1.0, 0.5}, 0.0, 0.12, 0.6, false, false});
  truth.obstacles.push_back({"obstacle0", {-1.0, -0.5}, 0.0, 0.1, 0.9, false, true});
  h.cycle(1.0);
  const ObstacleMap& map = h.get<ObstacleMap>("TrueObstacleMap");
  const fovea::GridGeometry& g = map.geometry;
  auto at = [&](double x, double y) { return map.probability[g.index(g.cellOf({x, y}))]; };
  EXPECT_EQ(at(1.0, 0.5), 1.0f);
  EXPECT_EQ(at(1.09, 0.5), 1.0f);
  EXPECT_EQ(at(1.2, 0.5), 0.0f);
  EXPECT_EQ(at(-1.0, -0.5), 1.0f);
  EXPECT_EQ(at(0.0, 0.0), 0.0f);
  EXPECT_TRUE(std::all_of(map.known.begin(), map.known.end(), [](std::uint8_t k) { return k == 1; }));
}

TEST(SectorObstacleMapper, OccupiesTheReportedSectorsArcBehindItsNearestPointInTheFieldFrame) {
  fovea::testing::ModuleHarness h("SectorObstacleMapper", {}, fovea::testing::Platform().clock(&FrameInfo::time));
  h.get<FieldDimensions>() = smallField();
  RobotPose& pose = h.get<RobotPose>();
  pose.x = 0.5;
  pose.y = 0.0;
  pose.theta = std::numbers::pi / 2.0;  // facing +y
  pose.valid = true;
  SectorObstacleModel& model = h.get<SectorObstacleModel>();
  SectorObstacle o;
  // 1 m away at the centre bearing of the sector right of straight ahead (-3 deg), as the model
  // stores its points.
  const double bearing = -3.0 * std::numbers::pi / 180.0;
  o.relative = {std::cos(bearing), std::sin(bearing)};
  o.seenCount = 1;
  model.obstacles.push_back(o);
  h.cycle(1.0);
  const ObstacleMap& map = h.get<ObstacleMap>("SectorObstacleMap");
  const fovea::GridGeometry& g = map.geometry;
  auto cell = [&](double x, double y) { return g.index(g.cellOf({x, y})); };
  EXPECT_EQ(map.probability[cell(0.5, 1.1)], 1.0f);  // within the 0.2 m depth behind the point
  EXPECT_EQ(map.known[cell(0.5, 1.1)], 1);
  // 6 deg sector: 1.1 m ahead it is about 0.115 m wide; cells beside it and in front of the point
  // and beyond the depth are unknown.
  EXPECT_EQ(map.known[cell(0.5, 0.9)], 0);
  EXPECT_EQ(map.known[cell(0.5, 1.3)], 0);
  EXPECT_EQ(map.known[cell(0.75, 1.1)], 0);
  EXPECT_EQ(map.probability[cell(0.75, 1.1)], 0.5f);
  // No valid pose: nothing placed.
  pose.valid = false;
  h.cycle(1.1);
  EXPECT_TRUE(std::all_of(map.known.begin(), map.known.end(), [](std::uint8_t k) { return k == 0; }));
}

}  // namespace
