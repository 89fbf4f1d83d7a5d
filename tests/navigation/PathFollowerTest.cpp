#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "fovea/math/Angle.h"
#include "fovea/testing/Harness.h"
#include "representations/behavior/NavigationTarget.h"
#include "representations/behavior/Path.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TrackedObstacles.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/RobotDescription.h"
#include "representations/platform/WalkRequest.h"

namespace {

using fovea::testing::ModuleHarness;
using fovea::testing::PipelineHarness;
using fovea::testing::Platform;

RobotDescription::Walk walkLimits() {
  RobotDescription::Walk w;
  w.maxForwardSpeed = 0.25;
  w.maxBackwardSpeed = 0.1;
  w.maxSidewaysSpeed = 0.1;
  w.maxTurnSpeed = 1.0;
  return w;
}

Path straightPath(const Eigen::Vector2d& from, const fovea::Pose2& to) {
  Path p;
  p.valid = true;
  p.targetReachable = true;
  p.waypoints = {from, to.translation()};
  p.target = to;
  p.length = (to.translation() - from).norm();
  p.cost = p.length;
  return p;
}

/// Marks the cells of `map` within `radius` of `centre` as obstacle (p 0.95).
void markDisc(ObstacleMap& map, const Eigen::Vector2d& centre, double radius) {
  for (std::size_t i = 0; i < map.probability.size(); ++i)
    if ((map.geometry.centreOf(map.geometry.cellAt(i)) - centre).norm() <= radius) map.probability[i] = 0.95f;
}

/// The robot's estimate is the true pose.
void setEstimate(RobotPose& estimate, const fovea::Pose2& pose) {
  estimate.x = pose.x;
  estimate.y = pose.y;
  estimate.theta = pose.theta;
}

struct Follower {
  ModuleHarness h{"PathFollower"};
  Follower() { h.get<RobotDescription>().walk = walkLimits(); }
  const WalkRequest& follow(const Path& path, const fovea::Pose2& robot) {
    h.get<Path>() = path;
    setEstimate(h.get<RobotPose>(), robot);
    h.cycle();
    return h.get<WalkRequest>();
  }
};

TEST(PathFollower, AStepOutOfAWalkersLaneIsWalkedAtOnceNotTurnedToFirst) {
  // The way lies behind the robot, 3 m to the target: normally it turns on the spot first.
  Path path = straightPath({0.0, 0.0}, {-3.0, 0.0, 0.0});
  Follower f;
  EXPECT_NEAR(f.follow(path, {0.0, 0.0, 0.0}).vx, 0.0, 1e-9);
  // Stepping out of a lane, it walks backwards at once (at the backward limit) while it turns.
  path.stepOut = true;
  const WalkRequest& r = f.follow(path, {0.0, 0.0, 0.0});
  EXPECT_NEAR(r.vx, -0.1, 1e-9);
  EXPECT_NEAR(r.vy, 0.0, 1e-9);
  EXPECT_NE(r.vtheta, 0.0);
}

TEST(PathFollower, WalksForwardAtFullSpeedFacingTheWay) {
  Follower f;
  const WalkRequest& r = f.follow(straightPath({0.0, 0.0}, {3.0, 0.0, 0.0}), {0.0, 0.0, 0.0});
  EXPECT_EQ(r.mode, WalkRequest::Mode::velocity);
  EXPECT_NEAR(r.vx, 0.25, 1e-12);
  EXPECT_NEAR(r.vy, 0.0, 1e-12);
  EXPECT_NEAR(r.vtheta, 0.0, 1e-12);
}

TEST(PathFollower, TurnsBeforeItWalksAWayBehindIt) {
  Follower f;
  // The way lies straight behind: the heading error is pi, so it turns on the spot.
  const WalkRequest& r = f.follow(straightPath({0.0, 0.0}, {-3.0, 0.0, M_PI}), {0.0, 0.0, 0.0});
  EXPECT_NEAR(r.vx, 0.0, 1e-9);
  EXPECT_NEAR(r.vy, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(r.vtheta), 1.0, 1e-12);  // limited to maxTurnSpeed
  // 45 degrees off: it walks at cos(45 deg) of the speed while it turns left.
  const WalkRequest& diagonal = f.follow(straightPath({0.0, 0.0}, {3.0, 3.0, 0.0}), {0.0, 0.0, 0.0});
  EXPECT_GT(diagonal.vtheta, 0.0);
  EXPECT_LE(std::abs(diagonal.vy), 0.1 + 1e-12);
  EXPECT_NEAR(std::hypot(diagonal.vx, diagonal.vy) / 0.25, std::cos(M_PI / 4), 0.35);
}

TEST(PathFollower, LinesUpWithTheTargetHeadingOverTheLastMetreAndStandsWhenThere) {
  Follower f;
  // Half a metre before a target that faces 45 degrees left: the held heading is halfway between
  // the travel direction (+x) and the target's, so the turn command is left.
  const WalkRequest& r = f.follow(straightPath({0.0, 0.0}, {0.5, 0.0, M_PI / 4}), {0.0, 0.0, 0.0});
  EXPECT_NEAR(r.vtheta, 2.0 * M_PI / 8, 1e-9);  // turnGain * (pi / 8), under maxTurnSpeed
  EXPECT_NEAR(r.vx, 0.25, 1e-12);               // no turn-first slowdown within the last metre
  EXPECT_NEAR(r.vy, 0.0, 1e-12);
  const WalkRequest& arrived = f.follow(straightPath({0.0, 0.0}, {0.5, 0.0, M_PI / 4}), {0.49, 0.01, M_PI / 4 - 0.02});
  EXPECT_EQ(arrived.mode, WalkRequest::Mode::stand);
  // At the position but not at the heading: it turns on the spot.
  const WalkRequest& turning = f.follow(straightPath({0.0, 0.0}, {0.5, 0.0, M_PI / 4}), {0.5, 0.0, 0.0});
  EXPECT_EQ(turning.mode, WalkRequest::Mode::velocity);
  EXPECT_NEAR(turning.vx, 0.0, 1e-12);
  EXPECT_NEAR(turning.vtheta, 1.0, 1e-12);  // turnGain * pi / 4 = 1.57, limited to maxTurnSpeed
}

TEST(PathFollower, StandsWithoutAValidPath) {
  Follower f;
  Path invalid = straightPath({0.0, 0.0}, {3.0, 0.0, 0.0});
  invalid.valid = false;
  EXPECT_EQ(f.follow(invalid, {0.0, 0.0, 0.0}).mode, WalkRequest::Mode::stand);
}

TEST(PathFollower, StaysWithinTheWalksLimitsOnEveryWay) {
  Follower f;
  for (int k = 0; k < 72; ++k) {
    const double a = k * M_PI / 36;
    for (const double distance : {0.1, 0.7, 3.0}) {
      const WalkRequest& r =
          f.follow(straightPath({0.0, 0.0}, {distance * std::cos(a), distance * std::sin(a), -a}), {0.0, 0.0, 0.3});
      EXPECT_LE(r.vx, 0.25 + 1e-12);
      EXPECT_GE(r.vx, -0.1 - 1e-12);
      EXPECT_LE(std::abs(r.vy), 0.1 + 1e-12);
      EXPECT_LE(std::abs(r.vtheta), 1.0 + 1e-12);
    }
  }
}

// PathPlanner and PathFollower closed over an ideal walk: the test moves the robot by the
// requested velocity each cycle, replans from the new pose, and checks that the robot gets to the
// target lined up without touching the obstacles between.
TEST(Navigation, PlannerAndFollowerReachTheTargetRoundObstaclesLinedUp) {
  Platform platform = Platform().clock(&FrameInfo::time);
  platform.provide<ObstacleMap>().provide<RobotPose>().provide<NavigationTarget>().provide<RobotDescription>();
  platform.provide<TrackedObstacles>();
  PipelineHarness h(fovea::testing::makeConfig({{"Path", "PathPlanner"}, {"WalkRequest", "PathFollower"}}), platform);
  RobotDescription& robot = h.get<RobotDescription>();
  robot.body.radius = 0.15;
  robot.walk = walkLimits();
  ObstacleMap map;
  map.geometry = fovea::GridGeometry({-5.5, -4.0}, 0.05, 220, 160);
  map.probability.assign(map.geometry.cellCount(), 0.1f);
  map.known.assign(map.geometry.cellCount(), 1);
  const std::vector<Eigen::Vector2d> obstacles = {{0.0, 0.0}, {0.6, 0.5}, {-0.5, -0.4}};
  for (const Eigen::Vector2d& o : obstacles) markDisc(map, o, 0.15);
  h.get<ObstacleMap>() = map;
  const fovea::Pose2 target(2.0, 0.3, -M_PI / 2);
  h.get<NavigationTarget>() = {true, target};
  fovea::Pose2 pose(-2.0, 0.0, M_PI);  // starts facing away
  const double dt = 0.033;
  double nearest = INFINITY;
  int cycles = 0;
  for (; cycles < 1200; ++cycles) {
    setEstimate(h.get<RobotPose>(), pose);
    h.cycle(cycles * dt);
    const WalkRequest& walk = h.get<WalkRequest>();
    if (walk.mode == WalkRequest::Mode::stand) break;
    pose = pose * fovea::Pose2(walk.vx * dt, walk.vy * dt, walk.vtheta * dt);
    for (const Eigen::Vector2d& o : obstacles) nearest = std::min(nearest, (pose.translation() - o).norm());
  }
  EXPECT_LT(cycles, 1200) << "did not arrive in 40 s";
  EXPECT_LT((pose.translation() - target.translation()).norm(), 0.04);
  EXPECT_LT(std::abs(fovea::angleDifference(pose.theta, target.theta)), 0.08);
  // The obstacles are 0.15 m discs, the robot a 0.15 m cylinder: they never touch.
  EXPECT_GT(nearest, 0.3);
  // 4 m as the crow flies, plus the turn and the detour: well under 40 s at 0.25 m/s.
  EXPECT_LT(cycles * dt, 30.0);
}

/// A walker that ignores robots (like the simulator's scripted ones) walks a straight line at a
/// constant velocity; the test plays mapper and tracker: each cycle the map has the cells within
/// `mapped` of the walker occupied and TrackedObstacles has it with its velocity. The robot,
/// planner and follower closed round an ideal walk, starts at `start`; the run ends when the
/// robot stands (if `untilStanding`) or after `cycles`. Returns the closest approach of the two
/// centres; `end` is the robot's last pose.
struct WalkerRun {
  fovea::Pose2 start;
  fovea::Pose2 target;
  Eigen::Vector2d walkerStart;
  Eigen::Vector2d walkerVelocity;
  double mapped = 0.12;  ///< m, radius of the walker's region on the map
  int cycles = 1200;
  bool untilStanding = true;
};

double closestApproach(const WalkerRun& run, double horizon, fovea::Pose2& end) {
  Platform platform = Platform().clock(&FrameInfo::time);
  platform.provide<ObstacleMap>().provide<RobotPose>().provide<NavigationTarget>().provide<RobotDescription>();
  platform.provide<TrackedObstacles>();
  fovea::PipelineConfig config = fovea::testing::makeConfig({{"Path", "PathPlanner"}, {"WalkRequest", "PathFollower"}});
  config.parameters["PathPlanner"]["predictionHorizon"] = {YAML::Node(horizon), {}};
  PipelineHarness h(config, platform);
  RobotDescription& robot = h.get<RobotDescription>();
  robot.body.radius = 0.12;
  robot.walk = walkLimits();
  h.get<NavigationTarget>() = {true, run.target};
  ObstacleMap free;
  free.geometry = fovea::GridGeometry({-5.5, -4.0}, 0.05, 220, 160);
  free.probability.assign(free.geometry.cellCount(), 0.1f);
  free.known.assign(free.geometry.cellCount(), 1);
  fovea::Pose2 pose = run.start;
  const double dt = 0.033;
  double nearest = INFINITY;
  for (int cycle = 0; cycle < run.cycles; ++cycle) {
    const double t = cycle * dt;
    const Eigen::Vector2d walker = run.walkerStart + t * run.walkerVelocity;
    ObstacleMap& map = h.get<ObstacleMap>();
    map = free;
    markDisc(map, walker, run.mapped);
    h.get<TrackedObstacles>() = {{{walker, run.walkerVelocity, run.mapped, t, cycle + 1}}, t};
    setEstimate(h.get<RobotPose>(), pose);
    h.cycle(t);
    const WalkRequest& walk = h.get<WalkRequest>();
    if (walk.mode == WalkRequest::Mode::stand) {
      if (run.untilStanding) break;
    } else {
      pose = pose * fovea::Pose2(walk.vx * dt, walk.vy * dt, walk.vtheta * dt);
    }
    nearest = std::min(nearest, (pose.translation() - walker).norm());
  }
  end = pose;
  return nearest;
}

// A walker crosses the way at 0.2 m/s, timed to meet the robot half-way. The robot walks from
// (-2, 0) to (2, 0) without its cylinder ever touching the walker's, with the prediction;
// planned on the map alone (predictionHorizon 0) it walks into it.
TEST(Navigation, PlannerAndFollowerLetAWalkerCrossingTheWayPass) {
  const WalkerRun crossing{{-2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {0.0, -1.6}, {0.0, 0.2}};
  fovea::Pose2 end;
  EXPECT_GT(closestApproach(crossing, 3.0, end), 0.24);  // the two radii
  EXPECT_LT((end.translation() - crossing.target.translation()).norm(), 0.05);
  EXPECT_LT(closestApproach(crossing, 0.0, end), 0.24);
}

// A walker walks at 0.15 m/s straight through the place where the robot stands at its target,
// facing across the walker's way, mapped as a fragment of 0.03 m, as the fused grid often shows
// one. With the prediction the robot yields (steps aside, off the walker's way) and returns once
// it has passed (after 20 s the walker is 1.5 m beyond); without it (predictionHorizon 0) it
// stands and is walked into.
TEST(Navigation, ARobotYieldsToAWalkerOnACollisionCourseAndReturns) {
  const WalkerRun course{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, -1.5}, {0.0, 0.15}, 0.03, 600, false};
  fovea::Pose2 end;
  EXPECT_GT(closestApproach(course, 3.0, end), 0.24);  // the two radii
  EXPECT_LT((end.translation() - course.target.translation()).norm(), 0.05);
  EXPECT_LT(closestApproach(course, 0.0, end), 0.24);
}

// The match's contacts at 8ba8357 (docs/navigation.md "Contacts at 8ba8357"), closed round the
// planner, the follower and ObstacleTracker: a walker at 0.15 m/s walks straight through the
// place where the robot stands at its target. The test plays the mapper as the fused grid
// behaved: the walker's region (0.12 m) follows it until it is 0.5 m from the robot, then stays
// where it was (its foot below the image) until the walker is 0.6 m past. With the tracker's
// near rules the track keeps its velocity, the robot steps out of the lane and is not touched;
// with `nearTimeout: 0` (the rules off) the track stands on the stopped region and the walker
// walks into the robot.
TEST(Navigation, AWalkerWhoseRegionStopsNearTheRobotIsStillGivenWay) {
  auto closest = [](double nearTimeout) {
    Platform platform = Platform().clock(&FrameInfo::time);
    platform.provide<ObstacleMap>().provide<ObstacleList>().provide<RobotPose>().provide<NavigationTarget>();
    platform.provide<RobotDescription>();
    fovea::PipelineConfig config = fovea::testing::makeConfig(
        {{"Path", "PathPlanner"}, {"WalkRequest", "PathFollower"}, {"TrackedObstacles", "ObstacleTracker"}});
    config.parameters["ObstacleTracker"]["nearTimeout"] = {YAML::Node(nearTimeout), {}};
    PipelineHarness h(config, platform);
    RobotDescription& robot = h.get<RobotDescription>();
    robot.body.radius = 0.12;
    robot.walk = walkLimits();
    const fovea::Pose2 target(0.0, 0.0, 0.0);
    h.get<NavigationTarget>() = {true, target};
    ObstacleMap free;
    free.geometry = fovea::GridGeometry({-5.5, -4.0}, 0.05, 220, 160);
    free.probability.assign(free.geometry.cellCount(), 0.1f);
    free.known.assign(free.geometry.cellCount(), 1);
    fovea::Pose2 pose = target;
    const double dt = 0.033;
    double nearest = INFINITY;
    Eigen::Vector2d region(0.0, -1.5);
    for (int cycle = 0; cycle < 600; ++cycle) {
      const double t = cycle * dt;
      const Eigen::Vector2d walker(0.0, -1.5 + 0.15 * t);
      const double fromRobot = (walker - pose.translation()).norm();
      if (fromRobot > 0.5 && !(walker.y() > pose.y && fromRobot < 0.6)) region = walker;
      ObstacleMap& map = h.get<ObstacleMap>();
      map = free;
      markDisc(map, region, 0.12);
      Obstacle o;
      o.centroid = region;
      o.min = region - Eigen::Vector2d(0.12, 0.12);
      o.max = region + Eigen::Vector2d(0.12, 0.12);
      o.cellCount = 20;
      o.maxProbability = 0.95;
      h.get<ObstacleList>() = {{o}, t};
      setEstimate(h.get<RobotPose>(), pose);
      h.cycle(t);
      const WalkRequest& walk = h.get<WalkRequest>();
      if (walk.mode != WalkRequest::Mode::stand)
        pose = pose * fovea::Pose2(walk.vx * dt, walk.vy * dt, walk.vtheta * dt);
      nearest = std::min(nearest, (pose.translation() - walker).norm());
    }
    return nearest;
  };
  EXPECT_GT(closest(2.0), 0.24);  // the two radii
  EXPECT_LT(closest(0.0), 0.24);
}

}  // namespace
