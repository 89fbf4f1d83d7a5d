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
  int scanlines = 0;        ///< on the obstacle (ending on it), over all frames
  int footBelowImage = 0;   ///< of those, flagged as a foot below the image
  int holdingTheFoot = 0;   ///< of the flagged, those whose interval holds the true foot (+- 2 cm)
  double farEndError = 0.0; ///< m, mean of groundEnd's distance beyond the true foot (flagged lines)
  double mapDistance = std::numeric_limits<double>::quiet_NaN();  ///< m, nearest ObstacleList centroid from the robot
};

// A robot-sized black obstacle `distance` m straight ahead (its axis) of a robot standing at the
// centre circle, the head looking at the ground 1 m ahead (as at a ball there); 20 frames.
Figures measure(double distance) {
  VisionRig::Setup setup;
  fovea::ScenarioObstacle walker;
  walker.position = {distance, 0.0};
  walker.radius = kRadius;
  walker.height = 0.6;
  setup.obstacles = {walker};
  VisionRig rig(setup);
  rig.setHead(0.0, tiltToLookAt(1.0));

  fovea::testing::PipelineHarness mapping(
      fovea::testing::makeConfig({{"VisionObstacleLayer", "VisionObstacleMapper"}, {"ObstacleMap", "ObstacleMapFusion"}},
                                 {{"ObstacleMapFusion", {{"layers", YAML::Load("[VisionObstacleLayer]")}}}}),
      fovea::testing::Platform()
          .clock(&FrameInfo::time)
          .provide<FieldDimensions>()
          .provide<ObstaclePercept>()
          .provide<RobotPose>());
  RobotPose& pose = mapping.get<RobotPose>();
  pose.valid = true;
  pose.covariance.setZero();

  Figures f;
  double farEnd = 0.0;
  const Eigen::Vector2d centre(distance, 0.0);
  for (int i = 0; i < 20; ++i) {
    rig.world().step(1.0 / 30.0);
    rig.frame();
    const Eigen::Vector2d foot = rig.cameraMatrix().cameraInRobot.translation.head<2>();
    for (const ObstacleScanline& s : rig.obstacles().scanlines) {
      if (!s.endsOnObstacle) continue;
      ++f.scanlines;
      if (!s.footBelowImage) continue;
      ++f.footBelowImage;
      const Eigen::Vector2d direction = (s.groundEnd - foot).normalized();
      const auto trueFoot = entering(foot, direction, centre, kRadius);
      if (!trueFoot) continue;
      farEnd += (s.groundEnd - foot).norm() - *trueFoot;
      if ((s.groundNear - foot).norm() <= *trueFoot + 0.02 && *trueFoot <= (s.groundEnd - foot).norm() + 0.02)
        ++f.holdingTheFoot;
    }
    mapping.get<FieldDimensions>() = rig.blackboard().get<FieldDimensions>();
    mapping.get<ObstaclePercept>() = rig.obstacles();
    mapping.cycle(rig.blackboard().get<FrameInfo>().time);
  }
  if (f.footBelowImage > 0) f.farEndError = farEnd / f.footBelowImage;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : mapping.get<ObstacleList>().obstacles) {
    if ((o.centroid - centre).norm() < (nearest - distance)) {}
    if (std::abs(o.centroid.norm() - distance) < std::abs(nearest - distance)) nearest = o.centroid.norm();
  }
  f.mapDistance = nearest;
  return f;
}

TEST(FootBelowImage, Measure) {
  for (const double d : {0.3, 0.4, 1.0}) {
    const Figures f = measure(d);
    std::printf("d %.2f lines %d below %d holding %d farEndErr %.3f map %.3f\n", d, f.scanlines, f.footBelowImage,
                f.holdingTheFoot, f.farEndError, f.mapDistance);
  }
}

}  // namespace
