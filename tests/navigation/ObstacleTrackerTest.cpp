#include <gtest/gtest.h>

#include <cmath>

#include "fovea/testing/Harness.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/ObstacleMap.h"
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

// Match, seed 2 (docs/navigation.md "Contacts at 8ba8357"): a walker's region stopped following
// it 0.5 m from the robot (the map keeps the cells last seen while its foot is below the image),
// the track stood within 0.3 s and the walker walked into the robot. Near the robot the region
// falling behind no longer stops the track for up to nearTimeout (2 s); far away it does.
TEST(ObstacleTracker, AWalkersRegionThatStopsFollowingItNearTheRobotKeepsItsVelocity) {
  auto velocityAfterFreezing = [](const Eigen::Vector2d& robot, double frozen) {
    Tracker tracker;
    tracker.h.get<RobotPose>().x = robot.x();
    tracker.h.get<RobotPose>().y = robot.y();
    // 0.15 m/s along +x for 4 s up to x = -0.5, then the region stays there.
    const TrackedObstacles* out = nullptr;
    for (int k = 0; k <= 120 + static_cast<int>(frozen * 30.0); ++k) {
      const double t = k / 30.0;
      out = &tracker.see({region({-1.1 + 0.15 * std::min(t, 4.0), 0.0})}, t);
    }
    EXPECT_EQ(out->obstacles.size(), 1u);
    return out->obstacles.empty() ? 0.0 : out->obstacles[0].velocity.x();
  };
  EXPECT_NEAR(velocityAfterFreezing({5.0, 5.0}, 0.0), 0.15, 0.02);
  // 1 s after the region froze, 0.5 m from the robot: still walking; 5 m away: standing.
  EXPECT_GT(velocityAfterFreezing({0.0, 0.0}, 1.0), 0.12);
  EXPECT_LT(velocityAfterFreezing({5.0, 5.0}, 1.0), 0.05);
}

// Look-at-ball, goal scene, seed 3: the static opponent beside the line-up pose left the list
// (its cells faded below the threshold, the camera on the ball) 0.5 m from the robot, its track
// was dropped a second later, and the robot walked into it. A standing track lost near the robot
// is held until the map sees its place free; far away it is dropped at the timeout.
TEST(ObstacleTracker, AStandingObstacleLostNearTheRobotIsHeldUntilTheMapSeesItsPlaceFree) {
  ObstacleMap unseen;
  unseen.geometry = fovea::GridGeometry({-2.0, -2.0}, 0.05, 80, 80);
  unseen.probability.assign(unseen.geometry.cellCount(), 0.5f);
  unseen.known.assign(unseen.geometry.cellCount(), 0);
  ObstacleMap fading = unseen;  // the obstacle's cells known, faded below the threshold
  ObstacleMap free = unseen;    // looked at: the floor there seen free
  for (std::size_t i = 0; i < unseen.probability.size(); ++i) {
    const double d = (unseen.geometry.centreOf(unseen.geometry.cellAt(i)) - Eigen::Vector2d(0.4, 0.0)).norm();
    fading.known[i] = free.known[i] = 1;
    fading.probability[i] = d <= 0.12 ? 0.6f : 0.1f;
    free.probability[i] = 0.1f;
  }
  auto heldAfter = [&](const Eigen::Vector2d& robot, double lost, const ObstacleMap& map) {
    ModuleHarness h{"ObstacleTracker", {}, fovea::testing::Platform().provide<RobotPose>().provide<ObstacleMap>()};
    h.get<RobotPose>().x = robot.x();
    h.get<RobotPose>().y = robot.y();
    h.get<ObstacleMap>() = unseen;
    for (int k = 0; k <= 60; ++k) {
      h.get<ObstacleList>() = {{region({0.4, 0.0})}, k / 30.0};
      h.cycle();
    }
    h.get<ObstacleMap>() = map;
    h.get<ObstacleList>() = {{}, 2.0 + lost};
    h.cycle();
    const TrackedObstacles& out = h.get<TrackedObstacles>();
    if (out.obstacles.size() == 1) {
      EXPECT_NEAR(out.obstacles[0].unseen, lost, 1e-9);
    }
    return out.obstacles.size();
  };
  EXPECT_EQ(heldAfter({0.0, 0.0}, 3.0, unseen), 1u);
  EXPECT_EQ(heldAfter({0.0, 0.0}, 3.0, fading), 1u);
  EXPECT_EQ(heldAfter({0.0, 0.0}, 3.0, free), 0u);
  EXPECT_EQ(heldAfter({3.0, 0.0}, 1.5, unseen), 0u);
}

}  // namespace
