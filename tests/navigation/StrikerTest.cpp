#include <gtest/gtest.h>

#include <cmath>

#include "SimulationRun.h"
#include "fovea/Config.h"
#include "fovea/math/Angle.h"
#include "fovea/testing/Harness.h"

namespace {

// The whole striker pipeline (vision, localization, mapping, gaze, Striker, PathPlanner,
// PathFollower) on the simulator: the robot walks round an opponent too near the straight line to
// the ball to pass, and a pole beside it, and stops behind the ball, facing the opponent goal,
// never touching either.
TEST(Striker, WalksRoundTheObstaclesAndStopsLinedUpBehindTheBall) {
  fovea::ConfigSchema schema;
  schema.pathKeys = {"field", "scenario"};
  const auto config = fovea::loadConfig(FOVEA_SOURCE_DIR "/configs/striker.yaml", schema);
  fovea::cli::SimulationRun run(config, fovea::testing::plugins(), 1,
                                FOVEA_SOURCE_DIR "/configs/scenarios/navigation-detour.yaml");
  fovea::SimulatedWorld& world = run.world();
  ASSERT_EQ(run.robotCount(), 1u);
  const std::size_t self = run.worldIndex(0);
  const Eigen::Vector2d opponent(-0.3, 0.18), pole(0.5, -0.35);
  double nearestOpponent = INFINITY, nearestPole = INFINITY;
  int stoodFor = 0;
  int cycle = 0;
  for (; cycle < 1500 && stoodFor < 15; ++cycle) {
    run.runCycle();
    const Eigen::Vector2d p = world.robotPose(self).translation();
    nearestOpponent = std::min(nearestOpponent, (p - opponent).norm());
    nearestPole = std::min(nearestPole, (p - pole).norm());
    // Standing still counts once the robot has set off (it stands until it has seen the ball).
    const bool setOff = (p - Eigen::Vector2d(-2.0, 0.0)).norm() > 0.3;
    stoodFor = setOff && world.robotVelocity(self).norm() < 1e-3 ? stoodFor + 1 : 0;
  }
  const fovea::Pose2 pose = world.robotPose(self);
  const Eigen::Vector2d ball = world.ballPosition();
  // The kick line runs from the ball to the opponent goal's centre (3, 0): the robot stands
  // on it, 0.25 m behind the ball, facing along it; localization error is part of the figure.
  EXPECT_LT(cycle, 1500) << "never stopped";
  EXPECT_NEAR((pose.translation() - ball).norm(), 0.25, 0.12);
  EXPECT_LT(pose.x, ball.x());
  EXPECT_LT(std::abs(fovea::angleDifference(pose.theta, 0.0)), 0.2);
  // The robot's cylinder (0.12 m) never touched the opponent's (0.12 m) or the pole (0.1 m).
  EXPECT_GT(nearestOpponent, 0.24);
  EXPECT_GT(nearestPole, 0.22);
}

}  // namespace
