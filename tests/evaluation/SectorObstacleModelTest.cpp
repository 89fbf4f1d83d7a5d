#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/SectorObstacleModel.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/OdometryData.h"

namespace {

const fovea::Registry& registry() {
  static const fovea::Registry reg(fovea::Registry::defaultSearchPath());
  return reg;
}

constexpr double kSector = 6.0 * std::numbers::pi / 180.0;

class Harness {
 public:
  explicit Harness(bool withPose) {
    fovea::PipelineConfig config;
    config.file = "test";
    config.providers["SectorObstacleModel"] = {YAML::Node("SectorObstacleModel"), {}};
    fovea::PlatformSpec platform;
    platform.provides = {{"ObstaclePercept", &fovea::typeOps<ObstaclePercept>()},
                         {"FrameInfo", &fovea::typeOps<FrameInfo>()},
                         {"OdometryData", &fovea::typeOps<OdometryData>()}};
    if (withPose) platform.provides.push_back({"RobotPose", &fovea::typeOps<RobotPose>()});
    pipeline_ = std::make_unique<fovea::Pipeline>(config, registry(), platform);
  }
  template <class T>
  T& get() {
    return pipeline_->blackboard().get<T>();
  }
  const SectorObstacleModel& model() { return get<SectorObstacleModel>(); }
  void see(const Eigen::Vector2d& end) {
    ObstacleScanline s;
    s.groundStart = end.normalized() * 0.2;
    s.groundEnd = end;
    s.endsOnObstacle = true;
    get<ObstaclePercept>().scanlines = {s};
  }
  void blind() { get<ObstaclePercept>().scanlines.clear(); }
  /// A cycle at `time` on a new image taken then.
  void step(double time) {
    get<ObstaclePercept>().time = time;
    repeat(time);
  }
  /// A cycle at `time` on the last image again, as after a dropped frame.
  void repeat(double time) {
    get<FrameInfo>().time = time;
    pipeline_->runCycle();
  }

 private:
  std::unique_ptr<fovea::Pipeline> pipeline_;
};

TEST(SectorObstacleModel, ReportsTheNearestEndpointAtTheSectorCentre) {
  Harness h(false);
  const double bearing = 0.01;
  ObstacleScanline near;
  near.groundEnd = 1.0 * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  near.endsOnObstacle = true;
  ObstacleScanline far = near;
  far.groundEnd *= 2.0;
  ObstacleScanline free = near;
  free.groundEnd *= 0.5;
  free.endsOnObstacle = false;
  h.get<ObstaclePercept>().scanlines = {far, near, free};
  h.step(0.1);
  ASSERT_EQ(h.model().obstacles.size(), 1u);
  const Eigen::Vector2d p = h.model().obstacles.front().relative;
  EXPECT_NEAR(p.norm(), 1.0, 1e-9);
  const double centre = -std::numbers::pi + (std::floor((bearing + std::numbers::pi) / kSector) + 0.5) * kSector;
  EXPECT_NEAR(std::atan2(p.y(), p.x()), centre, 1e-9);
  EXPECT_FALSE(h.model().fieldValid);
}

// A walker at the robot's feet fills the image's bottom row: its foot lies between the robot's
// body (0.12 m) and the bottom row's ground (0.52 m). The sector holds the segment's middle,
// 0.32 m, not the bottom row, which is beyond a walker whose front is at 0.2-0.4 m.
TEST(SectorObstacleModel, AFootBelowTheImageIsAtItsSegmentsMiddle) {
  Harness h(false);
  ObstacleScanline s;
  s.groundStart = s.groundEnd = {0.52, 0.0};
  s.groundNear = {0.12, 0.0};
  s.endsOnObstacle = true;
  s.footBelowImage = true;
  h.get<ObstaclePercept>().scanlines = {s};
  h.step(0.1);
  ASSERT_EQ(h.model().obstacles.size(), 1u);
  EXPECT_NEAR(h.model().obstacles.front().relative.norm(), 0.32, 1e-9);
}

TEST(SectorObstacleModel, IgnoresObstaclesBeyondItsRadius) {
  Harness h(false);
  h.see({2.8, 0.0});
  h.step(0.1);
  EXPECT_TRUE(h.model().obstacles.empty());
}

TEST(SectorObstacleModel, SeenCountsAgeEveryAgeingInterval) {
  Harness once(false);
  Harness often(false);
  once.see({1.0, 0.0});
  once.step(0.1);
  for (int i = 1; i <= 5; ++i) {
    often.see({1.0, 0.0});
    often.step(0.1 * i);
  }
  EXPECT_EQ(often.model().obstacles.at(0).seenCount, 3);  // capped at maxSeenCount
  once.blind();
  often.blind();
  once.step(1.1);
  EXPECT_EQ(once.model().obstacles.size(), 1u);  // before the first tick at 1.2 s
  once.step(1.3);
  EXPECT_TRUE(once.model().obstacles.empty());
  for (const double t : {1.3, 2.5}) {
    often.step(t);
    EXPECT_EQ(often.model().obstacles.size(), 1u) << t;
  }
  often.step(3.7);  // third tick: 3 - 3 = 0
  EXPECT_TRUE(often.model().obstacles.empty());
}

TEST(SectorObstacleModel, ADroppedFramesRepeatedPerceptIsNoSecondView) {
  Harness h(false);
  h.see({1.0, 0.0});
  h.step(0.1);
  h.repeat(0.133);
  h.repeat(0.166);
  ASSERT_EQ(h.model().obstacles.size(), 1u);
  EXPECT_EQ(h.model().obstacles[0].seenCount, 1);
  h.step(0.2);
  EXPECT_EQ(h.model().obstacles[0].seenCount, 2);
}

TEST(SectorObstacleModel, MovesWithOdometry) {
  Harness h(false);
  h.get<OdometryData>().pose = {2.0, 1.0, 0.3};  // the odometry frame's origin is arbitrary
  h.see({1.5, 0.0});
  h.step(0.1);
  const Eigen::Vector2d seen = h.model().obstacles.at(0).relative;
  h.blind();
  // Half a metre forward, then a quarter turn to the left.
  h.get<OdometryData>().pose = fovea::Pose2(2.0, 1.0, 0.3) * fovea::Pose2(0.5, 0.0, 0.0);
  h.step(0.2);
  ASSERT_EQ(h.model().obstacles.size(), 1u);
  EXPECT_TRUE(h.model().obstacles[0].relative.isApprox(seen - Eigen::Vector2d(0.5, 0.0), 1e-9));
  h.get<OdometryData>().pose = fovea::Pose2(2.0, 1.0, 0.3) * fovea::Pose2(0.5, 0.0, std::numbers::pi / 2);
  h.step(0.3);
  ASSERT_EQ(h.model().obstacles.size(), 1u);
  const Eigen::Vector2d turned = h.model().obstacles[0].relative;
  EXPECT_NEAR(turned.x(), (seen - Eigen::Vector2d(0.5, 0.0)).y(), 1e-9);
  EXPECT_NEAR(turned.y(), -(seen - Eigen::Vector2d(0.5, 0.0)).x(), 1e-9);
  // Now in the sector to the robot's right, where a new observation would land too.
  const auto k =
      static_cast<std::size_t>(std::floor((std::atan2(turned.y(), turned.x()) + std::numbers::pi) / kSector));
  EXPECT_GT(h.model().sectors.at(k).seenCount, 0);
}

TEST(SectorObstacleModel, FieldPositionsThroughTheRobotPose) {
  Harness h(true);
  RobotPose& pose = h.get<RobotPose>();
  pose.x = 1.0;
  pose.y = -0.5;
  pose.theta = std::numbers::pi / 2;
  pose.valid = true;
  h.see({1.0, 0.0});
  h.step(0.1);
  ASSERT_TRUE(h.model().fieldValid);
  const SectorObstacle& o = h.model().obstacles.at(0);
  EXPECT_TRUE(o.field.isApprox(fovea::Pose2(1.0, -0.5, std::numbers::pi / 2) * o.relative, 1e-12));
  EXPECT_NEAR(o.field.x(), 1.0, 0.06);
  EXPECT_NEAR(o.field.y(), 0.5, 0.06);
}

}  // namespace
