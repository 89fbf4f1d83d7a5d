// An obstacle whose foot is below the image (docs/navigation.md "Feet below the image"): the
// rendered scene through ObstaclePerceptor, VisionObstacleMapper and ObstacleMapFusion, against
// the obstacle's true position.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "VisionRig.h"
#include "fovea/testing/Harness.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/RobotPose.h"

namespace {

constexpr double kRadius = 0.12;  // m, an opponent robot's body (DD2010's)

// Distance, m, from `from` along the unit direction `direction` to where it enters the circle,
// or empty if it misses it.
std::optional<double> entering(const Eigen::Vector2d& from, const Eigen::Vector2d& direction,
                               const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d m = from - centre;
  const double b = m.dot(direction);
  const double c = m.squaredNorm() - radius * radius;
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return std::nullopt;
  return -b - std::sqrt(discriminant);
}

struct Figures {
  int scanlines = 0;         ///< ending on the obstacle, over all frames
  int footBelowImage = 0;    ///< of those, flagged as a foot below the image
  int holdingTheFoot = 0;    ///< of the flagged, those whose interval holds the true foot (+- 2 cm)
  int nearIsEnd = 0;         ///< of the unflagged, those whose groundNear is groundEnd
  double farEndError = 0.0;  ///< m, mean distance of groundEnd beyond the true foot (flagged lines)
  double mapped = std::numeric_limits<double>::quiet_NaN();     ///< m, the map's obstacle from the robot
  double farMapped = std::numeric_limits<double>::quiet_NaN();  ///< m, the same when every foot is read as seen
};

// The distance from the robot of the ObstacleList centroid nearest to `truth` (robot frame).
double mappedDistance(fovea::testing::PipelineHarness& mapping, const Eigen::Vector2d& truth) {
  double best = std::numeric_limits<double>::infinity();
  double distance = std::numeric_limits<double>::quiet_NaN();
  for (const Obstacle& o : mapping.get<ObstacleList>().obstacles) {
    if ((o.centroid - truth).norm() >= best) continue;
    best = (o.centroid - truth).norm();
    distance = o.centroid.norm();
  }
  return distance;
}

// The vision layer and the fusion on a percept, with the true pose (the robot stands at the
// field's centre facing +x, so the robot frame is the field frame).
fovea::testing::PipelineHarness mappingPipeline() {
  fovea::testing::PipelineHarness mapping(
      fovea::testing::makeConfig(
          {{"VisionObstacleLayer", "VisionObstacleMapper"}, {"ObstacleMap", "ObstacleMapFusion"}},
          {{"ObstacleMapFusion", {{"layers", YAML::Load("[VisionObstacleLayer]")}}}}),
      fovea::testing::Platform()
          .clock(&FrameInfo::time)
          .provide<FieldDimensions>()
          .provide<ObstaclePercept>()
          .provide<RobotPose>());
  mapping.get<RobotPose>().valid = true;
  mapping.get<RobotPose>().covariance.setZero();
  return mapping;
}

// A robot-sized black obstacle whose axis is `distance` m straight ahead of a robot standing at
// the centre circle, the head looking at the ground 1 m ahead (as at a ball there); 20 frames.
// The bottom row sees the ground about 0.44 m ahead.
Figures measure(double distance) {
  VisionRig::Setup setup;
  fovea::ScenarioObstacle walker;
  walker.position = {distance, 0.0};
  walker.radius = kRadius;
  walker.height = 0.6;
  setup.obstacles = {walker};
  VisionRig rig(setup);
  rig.setHead(0.0, tiltToLookAt(1.0));
  fovea::testing::PipelineHarness mapping = mappingPipeline();
  fovea::testing::PipelineHarness farMapping = mappingPipeline();

  Figures f;
  double farEnd = 0.0;
  const Eigen::Vector2d axis(distance, 0.0);
  for (int i = 0; i < 20; ++i) {
    rig.world().step(1.0 / 30.0);
    rig.frame();
    const Eigen::Vector2d cameraFoot = rig.cameraMatrix().cameraInRobot.translation.head<2>();
    ObstaclePercept asSeen = rig.obstacles();
    for (ObstacleScanline& s : asSeen.scanlines) {
      if (!s.endsOnObstacle) continue;
      ++f.scanlines;
      if (!s.footBelowImage) {
        if (s.groundNear == s.groundEnd) ++f.nearIsEnd;
        continue;
      }
      ++f.footBelowImage;
      const double far = (s.groundEnd - cameraFoot).norm();
      const auto foot = entering(cameraFoot, (s.groundEnd - cameraFoot) / far, axis, kRadius);
      if (foot) {
        farEnd += far - *foot;
        if ((s.groundNear - cameraFoot).norm() <= *foot + 0.02 && *foot <= far + 0.02) ++f.holdingTheFoot;
      }
      // What the percept said before it had the interval: a foot at the bottom row.
      s.footBelowImage = false;
      s.groundNear = s.groundEnd;
    }
    const double now = rig.blackboard().get<FrameInfo>().time;
    const auto feed = [&](fovea::testing::PipelineHarness& harness, const ObstaclePercept& percept) {
      harness.get<FieldDimensions>() = rig.blackboard().get<FieldDimensions>();
      harness.get<ObstaclePercept>() = percept;
      harness.cycle(now);
    };
    feed(mapping, rig.obstacles());
    feed(farMapping, asSeen);
  }
  if (f.footBelowImage > 0) f.farEndError = farEnd / f.footBelowImage;
  f.mapped = mappedDistance(mapping, axis);
  f.farMapped = mappedDistance(farMapping, axis);
  return f;
}

// A walker 0.3 and 0.4 m from the robot, its front (the foot the camera would see) 0.18 and
// 0.28 m away, its feet below the image: every scanline on it is flagged and its interval holds
// the true foot. The map has the walker on the near half of its body, within 0.12 m of its front
// (0.11 and 0.02 m here: the middle of what the scanlines allow). Read as a foot at the bottom
// row, as before, the map had it 0.25 and 0.15 m beyond its front, 0.43 m from the robot, where
// a planner inflating the map by the robot's radius saw nothing in its way.
TEST(FootBelowImage, ANearRobotIsMappedAtItsFront) {
  for (const double d : {0.3, 0.4}) {
    const Figures f = measure(d);
    const double front = d - kRadius;
    EXPECT_GT(f.scanlines, 200) << d;
    EXPECT_EQ(f.footBelowImage, f.scanlines) << d;
    EXPECT_GE(f.holdingTheFoot, 0.95 * f.footBelowImage) << d;
    EXPECT_GT(f.farEndError, 0.1) << d;  // the bottom row lies well beyond the foot
    EXPECT_GE(f.mapped, front - 0.02) << d;
    EXPECT_LE(f.mapped, d) << d;
    EXPECT_LE(f.mapped - front, 0.12) << d;
    EXPECT_GT(f.farMapped - front, 0.14) << d;  // the old reading
    EXPECT_LT(f.mapped - front, f.farMapped - front - 0.1) << d;
  }
}

// Feet in view (the walker 1 m away): nothing is flagged, every interval is the foot itself, and
// the map has the walker at its front, as before.
TEST(FootBelowImage, AVisibleFootIsUnchanged) {
  const Figures f = measure(1.0);
  EXPECT_GT(f.scanlines, 100);
  EXPECT_EQ(f.footBelowImage, 0);
  EXPECT_EQ(f.nearIsEnd, f.scanlines);
  EXPECT_NEAR(f.mapped, 1.0 - kRadius, 0.03);
  EXPECT_DOUBLE_EQ(f.mapped, f.farMapped);
}

}  // namespace
