#include <gtest/gtest.h>

#include <cmath>

#include "fovea/testing/Harness.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TrackedObstacles.h"

namespace {

using fovea::testing::ModuleHarness;

/// An ObstacleList entry: a region of about a robot's size round `centre`.
Obstacle region(const Eigen::Vector2d& centre) {
  Obstacle o;
  o.centroid = centre;
  o.min = centre - Eigen::Vector2d(0.12, 0.12);
  o.max = centre + Eigen::Vector2d(0.12, 0.12);
  o.cellCount = 20;
  o.maxProbability = 0.95;
  return o;
}

struct Tracker {
  ModuleHarness h{"ObstacleTracker", {}, fovea::testing::Platform().provide<RobotPose>()};
  const TrackedObstacles& see(const std::vector<Obstacle>& obstacles, double time) {
    h.get<ObstacleList>() = {obstacles, time};
    h.cycle();
    return h.get<TrackedObstacles>();
  }
};

TEST(ObstacleTracker, GivesAWalkingRegionItsVelocityAndAStandingOneNone) {
  Tracker tracker;
  // 3 s of maps at 30 Hz: one region walking at 0.2 m/s along +y, one standing 1 m away.
  const TrackedObstacles* out = nullptr;
  for (int k = 0; k <= 90; ++k) {
    const double t = k / 30.0;
    out = &tracker.see({region({0.0, -1.0 + 0.2 * t}), region({1.0, 0.0})}, t);
  }
  ASSERT_EQ(out->obstacles.size(), 2u);
  for (const TrackedObstacle& o : out->obstacles) {
    EXPECT_EQ(o.updates, 91);
    EXPECT_NEAR(o.radius, 0.12, 1e-9);
    EXPECT_NEAR(o.age, 3.0, 1e-9);
    if (o.position.x() < 0.5) {
      EXPECT_NEAR(o.position.y(), -1.0 + 0.2 * 3.0, 0.02);
      EXPECT_NEAR(o.velocity.x(), 0.0, 1e-6);
      EXPECT_NEAR(o.velocity.y(), 0.2, 0.01);
    } else {
      EXPECT_LT(o.velocity.norm(), 1e-9);
    }
  }
}

TEST(ObstacleTracker, ATrackTheMapLosesCoastsAlongItsVelocityUntilTheTimeout) {
  Tracker tracker;
  for (int k = 0; k <= 60; ++k) tracker.see({region({0.2 * k / 30.0, 0.0})}, k / 30.0);
  // Half a second without the region: predicted 0.1 m further on.
  const TrackedObstacles& lost = tracker.see({}, 75 / 30.0);
  ASSERT_EQ(lost.obstacles.size(), 1u);
  EXPECT_NEAR(lost.obstacles[0].position.x(), 0.2 * 2.5, 0.02);
  EXPECT_NEAR(lost.obstacles[0].velocity.x(), 0.2, 0.01);
  EXPECT_TRUE(tracker.see({}, 92 / 30.0).obstacles.empty());
}

TEST(ObstacleTracker, AWalkerLostNearTheRobotIsKeptForTheNearTimeoutOneFarAwayForTheTimeout) {
  // A walker at 0.2 m/s along +x, seen for 2 s up to x = -0.2, then lost: the robot at `robot`.
  auto lostFor = [](const Eigen::Vector2d& robot, double lost) {
    Tracker tracker;
    tracker.h.get<RobotPose>().x = robot.x();
    tracker.h.get<RobotPose>().y = robot.y();
    for (int k = 0; k <= 60; ++k) tracker.see({region({-0.6 + 0.2 * k / 30.0, 0.0})}, k / 30.0);
    return tracker.see({}, 2.0 + lost).obstacles.size();
  };
  // At the robot's feet (coasted to x = 0.1 after 1.5 s, within nearRange 0.6 m): kept up to
  // nearTimeout (2 s), then dropped.
  EXPECT_EQ(lostFor({0.0, 0.0}, 1.5), 1u);
  EXPECT_EQ(lostFor({0.0, 0.0}, 2.1), 0u);
  // 5 m away: dropped after timeout (1 s).
  EXPECT_EQ(lostFor({5.0, 5.0}, 0.9), 1u);
  EXPECT_EQ(lostFor({5.0, 5.0}, 1.5), 0u);
}

TEST(ObstacleTracker, TwoRegionsPassingEachOtherKeepTheirTracks) {
  Tracker tracker;
  // Two walkers 0.4 m apart in y cross in x: each keeps its own velocity through the crossing.
  const TrackedObstacles* out = nullptr;
  for (int k = 0; k <= 90; ++k) {
    const double t = k / 30.0;
    out = &tracker.see({region({-0.3 + 0.2 * t, 0.2}), region({0.3 - 0.2 * t, -0.2})}, t);
  }
  ASSERT_EQ(out->obstacles.size(), 2u);
  for (const TrackedObstacle& o : out->obstacles) {
    EXPECT_EQ(o.updates, 91);
    EXPECT_NEAR(o.velocity.x(), o.position.y() > 0.0 ? 0.2 : -0.2, 0.01);
  }
}

TEST(ObstacleTracker, AJumpBeyondTheGateStartsATrackAtRestAndAnUnseenTrackIsDropped) {
  Tracker tracker;
  for (int k = 0; k <= 30; ++k) tracker.see({region({0.0, 0.0})}, k / 30.0);
  // 1 m away within one map: not the same robot (0.5 m/s and the 0.25 m gate allow 0.27 m).
  const TrackedObstacles& jumped = tracker.see({region({1.0, 0.0})}, 31 / 30.0);
  ASSERT_EQ(jumped.obstacles.size(), 2u);  // the new track and the old one, coasting
  for (const TrackedObstacle& o : jumped.obstacles) {
    EXPECT_EQ(o.updates, o.position.x() > 0.5 ? 1 : 31);
    EXPECT_LT(o.velocity.norm(), 1e-9);
  }
  // The old track coasts (at rest, where it was) until the timeout (1 s), then is dropped: the
  // region back at the origin after 2 s starts afresh.
  for (int k = 32; k <= 90; ++k) tracker.see({region({1.0, 0.0})}, k / 30.0);
  const TrackedObstacles& back = tracker.see({region({1.0, 0.0}), region({0.0, 0.0})}, 91 / 30.0);
  ASSERT_EQ(back.obstacles.size(), 2u);
  for (const TrackedObstacle& o : back.obstacles) EXPECT_EQ(o.updates, o.position.x() > 0.5 ? 61 : 1);
}

}  // namespace
