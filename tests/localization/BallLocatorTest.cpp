// BallLocator on percepts made from the simulator's ball (exact robot pose, noisy percepts), and in
// closed loop behind the vision chain and SelfLocator.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "LocalizationRig.h"
#include "representations/perception/BallPercept.h"
#include "representations/platform/FrameInfo.h"

namespace {

/// A pipeline of BallLocator alone; the test plays the platform (FrameInfo, BallPercept,
/// RobotPose) from a SimulatedWorld's ball and a robot standing at `robot`.
class BallRig {
 public:
  explicit BallRig(const fovea::Pose2& robot)
      : robot_(robot),
        world_(fovea::SimulatedWorld::fromFiles("configs/scenarios/fig2.yaml", 1)),
        pipeline_("BallLocator", {}, fovea::testing::Platform().clock(&FrameInfo::time)) {}

  fovea::SimulatedWorld& world() { return *world_; }
  /// One cycle; `percept` decides what the camera reports (default: the true ball with noise).
  template <class F>
  void step(F&& percept) {
    RobotPose& pose = pipeline_.get<RobotPose>();
    pose.x = robot_.x;
    pose.y = robot_.y;
    pose.theta = robot_.theta;
    pose.covariance = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
    BallPercept& p = pipeline_.get<BallPercept>();
    p = BallPercept{};
    p.time = world_->time();  // a new image every cycle
    p.seen = true;
    p.position = robot_.inverse() * world_->ballPosition() + Eigen::Vector2d(noise_(rng_), noise_(rng_)) * 0.03;
    p.covariance = Eigen::Matrix2d::Identity() * 0.03 * 0.03;
    percept(p, pose);
    pipeline_.cycle(world_->time());
    world_->step(0.033);
  }
  void step() {
    step([](BallPercept&, RobotPose&) {});
  }
  const BallModel& ball() const { return pipeline_.get<BallModel>(); }
  double positionError() const { return (ball().position - world_->ballPosition()).norm(); }

 private:
  fovea::Pose2 robot_;
  std::unique_ptr<fovea::SimulatedWorld> world_;
  fovea::testing::ModuleHarness pipeline_;
  std::mt19937_64 rng_{3};
  std::normal_distribution<double> noise_;
};

}  // namespace

TEST(BallLocator, TracksARollingBallWithItsVelocity) {
  BallRig rig(fovea::Pose2(-1.0, 0.5, 0.5));
  rig.world().setBall({-0.5, -0.5}, {0.9, 0.3});
  for (int k = 0; k < 45; ++k) rig.step();  // 1.5 s
  const BallModel& b = rig.ball();
  EXPECT_TRUE(b.valid);
  EXPECT_TRUE(b.everSeen);
  EXPECT_LT(rig.positionError(), 0.08);
  EXPECT_LT((b.velocity - rig.world().ballVelocity()).norm(), 0.15) << b.velocity.transpose();
  const fovea::Pose2 robot(-1.0, 0.5, 0.5);
  EXPECT_LT((b.relativePosition - robot.inverse() * b.position).norm(), 1e-9);
  EXPECT_LT((b.relativeVelocity - robot.rotation().transpose() * b.velocity).norm(), 1e-9);
  EXPECT_LT(b.timeSinceLastSeen, 0.04);
}

TEST(BallLocator, GatesAnOutlierButFollowsAKickedBall) {
  BallRig rig(fovea::Pose2(0.0, 0.0, 0.0));
  rig.world().setBall({1.0, 0.2}, {0.0, 0.0});
  for (int k = 0; k < 30; ++k) rig.step();
  rig.step([](BallPercept& p, RobotPose&) { p.position += Eigen::Vector2d(1.5, -1.0); });
  EXPECT_LT(rig.positionError(), 0.05) << "one wild percept must not move the ball";
  // The ball is somewhere else for good: after a few rejections the filter follows.
  rig.world().setBall({2.0, -1.0}, {0.0, 0.0});
  for (int k = 0; k < 15; ++k) rig.step();
  EXPECT_LT(rig.positionError(), 0.08);
  EXPECT_TRUE(rig.ball().valid);
}

TEST(BallLocator, SkipsNonFinitePerceptsAndPoses) {
  BallRig rig(fovea::Pose2(0.0, 0.0, 0.0));
  rig.world().setBall({1.0, 0.2}, {0.0, 0.0});
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 60; ++k) {
    rig.step([&](BallPercept& p, RobotPose& pose) {
      if (k % 3 == 1) p.position.x() = nan;
      if (k % 3 == 2) pose.theta = nan;
      if (k % 5 == 0) p.covariance(1, 1) = std::numeric_limits<double>::infinity();
    });
    ASSERT_TRUE(rig.ball().position.allFinite() && rig.ball().covariance.allFinite()) << "cycle " << k;
  }
  EXPECT_LT(rig.positionError(), 0.08);
}

TEST(BallLocator, BecomesInvalidWhenNotSeenForTheTimeout) {
  BallRig rig(fovea::Pose2(0.0, 0.0, 0.0));
  rig.world().setBall({1.0, 0.2}, {0.0, 0.0});
  for (int k = 0; k < 30; ++k) rig.step();
  ASSERT_TRUE(rig.ball().valid);
  const double lastSeen = rig.world().time() - 0.033;
  for (int k = 0; k < 70; ++k) rig.step([](BallPercept& p, RobotPose&) { p.seen = false; });
  EXPECT_NEAR(rig.ball().timeSinceLastSeen, rig.world().time() - 0.033 - lastSeen, 1e-9);
  EXPECT_FALSE(rig.ball().valid) << "not seen for " << rig.ball().timeSinceLastSeen << " s";
  // A velocity estimated from noise decays by friction, so the ball drifts only a little.
  EXPECT_LT(rig.positionError(), 0.15) << "a resting ball stays near where it was";
}

// A camera that keeps handing over its last image (dropped frames) shows no new ball: the
// repeated percept, stamped with the old image's time, neither corrects the filter nor refreshes
// the time since the ball was seen.
TEST(BallLocator, ARepeatedImageIsNoNewSighting) {
  BallRig rig(fovea::Pose2(0.0, 0.0, 0.0));
  rig.world().setBall({1.0, 0.2}, {0.0, 0.0});
  for (int k = 0; k < 30; ++k) rig.step();
  ASSERT_TRUE(rig.ball().valid);
  const double lastImage = rig.world().time() - 0.033;
  rig.world().setBall({2.0, -1.0}, {0.0, 0.0});  // the ball moves on while the image is stale
  for (int k = 0; k < 70; ++k) {
    rig.step([&](BallPercept& p, RobotPose&) {
      p.time = lastImage;
      p.position = Eigen::Vector2d(2.0, -1.0);
    });
  }
  EXPECT_NEAR(rig.ball().timeSinceLastSeen, rig.world().time() - 0.033 - lastImage, 1e-9);
  EXPECT_FALSE(rig.ball().valid);
  EXPECT_LT((rig.ball().position - Eigen::Vector2d(1.0, 0.2)).norm(), 0.15) << "no correction from the stale image";
}

TEST(BallLocator, FindsTheFig2BallBehindVisionAndSelfLocator) {
  LocalizationRig::Setup s;
  s.withBallLocator = true;
  s.selfLocator["startPose"] = YAML::Load("[-0.5, 0.0, 0.0]");
  LocalizationRig rig(s);
  int valid = 0;
  int accurate = 0;
  int cycles = 0;
  rig.runUntil(20.0, [&] {
    if (rig.time() < 5.0) return;
    ++cycles;
    if (!rig.ball().valid) return;
    ++valid;
    accurate += (rig.ball().position - rig.world().ballPosition()).norm() < 0.2 ? 1 : 0;
  });
  std::printf("ball valid %.1f %% of cycles, within 0.2 m in %.1f %% of those\n", 100.0 * valid / cycles,
              100.0 * accurate / std::max(valid, 1));
  EXPECT_GT(valid, cycles / 3);
  EXPECT_GT(accurate, 0.95 * valid);
}
