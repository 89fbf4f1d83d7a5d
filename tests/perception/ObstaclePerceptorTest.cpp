// ObstaclePerceptor on rendered images: obstacle points against the geometry of the scene.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>

#include "VisionMeasures.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/WalkRequest.h"

namespace {

TEST(ObstaclePerceptor, ObstaclePoleAt1To3MetresWithinTheProjectionError) {
  // Limits: a few pixels of foot quantisation and the camera matrix's tilt noise (head joint 0.005
  // and torso IMU 0.01 rad, together 0.011 rad) projected, whose mean magnitude is about
  // 0.8 (h^2 + d^2) / h 0.011 = 0.02, 0.07 and 0.15 m at 1, 2 and 3 m.
  for (const auto& [d, meanLimit, maxLimit] :
       {std::array{1.0, 0.03, 0.08}, std::array{2.0, 0.09, 0.25}, std::array{3.0, 0.18, 0.5}}) {
    const ObstacleFigures f = measureObstacle(d, 10);
    EXPECT_EQ(f.misses, 0) << d;
    EXPECT_GE(f.endpoints, 50) << d;
    EXPECT_LT(f.meanError, meanLimit) << d;
    EXPECT_LT(f.maxError, maxLimit) << d;
    // The percept's claimed radial sigma (standing, 0.02 rad) covers the error made.
    EXPECT_LT(f.meanError, f.meanSigma) << d;
  }
}

TEST(ObstaclePerceptor, NoObstaclePointsOnAnEmptyField) {
  const EmptyFieldFigures f = measureEmptyField(12);
  EXPECT_EQ(f.obstaclePoints, 0);
  EXPECT_GT(f.scanlines, 50 * f.frames);
}

}  // namespace

// Two robot-sized black obstacles 1.4 and 2.2 m ahead, the carpet's end 2.5 m behind them, the
// head panning to and fro at up to 3 rad/s (blur up to 15 px): every obstacle point lies on an
// obstacle's foot. Beside a blurred side, the floor above the carpet's end mixes with the body
// into something black; a scanline passing the side met that first and put a foot at the carpet's
// end, far behind the obstacle along the line of sight (issue 16's shadow phantoms).
TEST(ObstaclePerceptor, NoFootBesideAnObstacleWhenTheHeadTurns) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(-0.3, 0.0, 3.14159);
  fovea::ScenarioObstacle near, far;
  near.position = {-1.7, 0.15};
  far.position = {-2.5, -0.35};
  near.radius = far.radius = 0.12;
  near.height = far.height = 0.6;
  setup.obstacles = {near, far};
  VisionRig rig(setup);
  HeadJointRequest head;
  head.tilt = 0.35;
  head.maxSpeed = 3.0;
  int endpoints = 0;
  double worst = 0.0;
  for (int i = 0; i < 90; ++i) {
    head.pan = (i / 15) % 2 == 0 ? 0.6 : -0.6;
    rig.world().applyRequests(0, head, WalkRequest{});
    rig.world().step(1.0 / 30.0);
    rig.frame();
    for (const auto& s : rig.obstacles().scanlines) {
      if (!s.endsOnObstacle) continue;
      ++endpoints;
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& o : setup.obstacles)
        nearest = std::min(nearest, (s.groundEnd - rig.toRobot(o.position)).norm() - o.radius);
      worst = std::max(worst, nearest);
    }
  }
  EXPECT_GT(endpoints, 500);
  // The projection error at 2.4 m (the pole test's limit at 2-3 m).
  EXPECT_LT(worst, 0.5);
}
