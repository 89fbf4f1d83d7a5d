// SelfLocator in closed loop on the simulator against the true pose: rendered images through
// CameraMatrixProvider and the vision chain (LocalizationRig), and synthetic percepts for the
// bad-input and determinism cases.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "LocalizationRig.h"
#include "fovea/Config.h"
#include "fovea/math/Gaussian2.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/LinePercept.h"
#include "representations/platform/CameraImage.h"

namespace {

LocalizationRig::Setup walking(bool knownStart, std::uint64_t seed = 1) {
  LocalizationRig::Setup s;
  s.worldSeed = seed;
  s.waypoints = LocalizationRig::fieldLoop();
  s.selfLocator["seed"] = YAML::Node(static_cast<int>(seed));
  if (knownStart) s.selfLocator["startPose"] = YAML::Load("[-0.5, 0.0, 0.0]");  // fig2's start
  return s;
}

/// Kidnaps the robot at `at` s (across the field and turned, odometry unaware) and returns the
/// recovery time below 0.3 m; also checks that the kidnap really made the estimate wrong.
std::optional<double> kidnapRecovery(LocalizationRig::Setup setup, double at, double until, double& errorAfterKidnap) {
  LocalizationRig rig(setup);
  RecoveryTimer timer(at);
  bool kidnapped = false;
  errorAfterKidnap = 0.0;
  rig.runUntil(until, [&] {
    if (!kidnapped && rig.time() >= at) {
      const fovea::Pose2 p = rig.world().robotPose(rig.robot());
      rig.world().setRobotPose(rig.robot(), fovea::Pose2(-p.x, -0.5 * p.y, fovea::normalizeAngle(p.theta + 2.0)));
      kidnapped = true;
      return;
    }
    if (kidnapped && errorAfterKidnap == 0.0) errorAfterKidnap = rig.positionError();
    if (kidnapped) timer.add(rig.time(), rig.positionError());
  });
  return timer.recoveryTime();
}

}  // namespace

TEST(SelfLocator, TracksTheWalkingRobotInTheFig2Scene) {
  LocalizationRig rig(walking(true));
  TrackingStatistics stats;
  int validCycles = 0;
  int cycles = 0;
  rig.runUntil(40.0, [&] {
    stats.add(rig.time(), rig.positionError(), rig.headingError());
    if (rig.time() < 10.0) return;
    ++cycles;
    validCycles += rig.pose().valid ? 1 : 0;
    const RobotPose& p = rig.pose();
    ASSERT_TRUE(p.covariance.allFinite());
    ASSERT_GE(p.positionEigenvalues.x(), p.positionEigenvalues.y());
    ASSERT_GT(p.positionEigenvalues.y(), 0.0);
    ASSERT_NEAR(std::abs(p.positionEigenvectors.col(0).dot(p.positionEigenvectors.col(1))), 0.0, 1e-9);
    const Eigen::Vector2d major = p.positionEigenvectors.col(0);
    ASSERT_NEAR(major.dot(p.covariance.topLeftCorner<2, 2>() * major), p.positionEigenvalues.x(), 1e-9);
  });
  const TrackingFigures f = stats.figures();
  std::printf("tracking: position RMSE %.3f m, heading RMSE %.3f rad, lost %.1f %%\n", f.positionRmse, f.headingRmse,
              100.0 * f.lostShare);
  EXPECT_LT(f.positionRmse, 0.15);
  EXPECT_LT(f.headingRmse, 0.08);
  EXPECT_EQ(f.lostShare, 0.0);
  EXPECT_GT(validCycles, 0.9 * cycles);
}

TEST(SelfLocator, LocalizesGloballyFromAnUnknownStart) {
  LocalizationRig rig(walking(false, 2));
  bool wrongButValid = false;
  rig.runUntil(0.1, [&] { wrongButValid = wrongButValid || (rig.pose().valid && rig.positionError() > 0.5); });
  TrackingStatistics stats;
  rig.runUntil(30.0, [&] { stats.add(rig.time(), rig.positionError(), rig.headingError()); });
  const TrackingFigures f = stats.figures();
  std::printf("global: position RMSE %.3f m, heading RMSE %.3f rad after 10 s\n", f.positionRmse, f.headingRmse);
  EXPECT_FALSE(wrongButValid) << "a wrong pose must not claim to be valid";
  EXPECT_LT(f.positionRmse, 0.15);
  EXPECT_LT(f.headingRmse, 0.08);
  EXPECT_TRUE(rig.pose().valid);
}

TEST(SelfLocator, RecoversFromAKidnapWithinFiveSeconds) {
  double errorAfterKidnap = 0.0;
  const std::optional<double> recovery = kidnapRecovery(walking(true), 15.0, 30.0, errorAfterKidnap);
  EXPECT_GT(errorAfterKidnap, 1.0) << "the kidnap must have made the estimate wrong";
  ASSERT_TRUE(recovery.has_value());
  std::printf("kidnap recovery %.2f s\n", *recovery);
  EXPECT_LT(*recovery, 5.0);
}

// The 2011 field is point-symmetric but for its colours; the estimate must use them. The robot
// stands on the opponent half facing its own goal (the mirror image of fig2's start) while the
// filter is told it stands at fig2's start: the colours must pull it to the truth.
TEST(SelfLocator, ColouredGoalsResolveTheMirroredStart) {
  LocalizationRig::Setup s = walking(true);
  LocalizationRig rig(s);
  const fovea::Pose2 truth(0.5, 0.0, 3.14159);
  rig.world().setRobotPose(rig.robot(), truth);
  int nearMirror = 0;
  TrackingStatistics stats;
  rig.runUntil(25.0, [&] {
    stats.add(rig.time(), rig.positionError(), rig.headingError());
    const fovea::Pose2 t = rig.truth();
    const double mirrorError = std::hypot(rig.pose().x + t.x, rig.pose().y + t.y);
    if (rig.time() >= 10.0 && mirrorError < 0.3 &&
        std::abs(fovea::angleDifference(rig.pose().theta, t.theta + 3.14159)) < 0.3)
      ++nearMirror;
  });
  EXPECT_EQ(nearMirror, 0);
  EXPECT_LT(stats.figures().positionRmse, 0.15);
  EXPECT_LT(stats.figures().headingRmse, 0.08);
}

// The ablation, side by side on the same world: both track; maturing keeps recovery within the
// target. Which is faster on one seed is not asserted (the report runs several seeds).
TEST(SelfLocator, MaturingOnAndOffSideBySide) {
  for (const bool maturing : {true, false}) {
    LocalizationRig::Setup s = walking(true, 3);
    s.selfLocator["maturing"] = YAML::Node(maturing);
    double errorAfterKidnap = 0.0;
    const std::optional<double> recovery = kidnapRecovery(s, 15.0, 35.0, errorAfterKidnap);
    LocalizationRig rig(s);
    TrackingStatistics stats;
    rig.runUntil(30.0, [&] { stats.add(rig.time(), rig.positionError(), rig.headingError()); });
    const TrackingFigures f = stats.figures();
    std::printf("maturing %-3s: position RMSE %.3f m, heading RMSE %.3f rad, kidnap recovery %.2f s\n",
                maturing ? "on" : "off", f.positionRmse, f.headingRmse, recovery.value_or(-1.0));
    EXPECT_LT(f.positionRmse, 0.15);
    EXPECT_LT(f.headingRmse, 0.08);
    ASSERT_TRUE(recovery.has_value());
    if (maturing) {
      EXPECT_LT(*recovery, 5.0);
    }
  }
}

// --- synthetic percepts: a pipeline whose platform also writes LandmarkPercept ---------------

namespace {

/// SelfLocator alone on the simulator's platform, with the test writing LandmarkPercept.
fovea::testing::ModuleHarness selfLocator(const std::map<std::string, YAML::Node>& parameters) {
  return fovea::testing::ModuleHarness(
      "SelfLocator", parameters,
      fovea::testing::Platform(fovea::simulatorPlatformSpec()).provide<LandmarkPercept>().provide<LinePercept>());
}

class SyntheticRig {
 public:
  explicit SyntheticRig(const std::map<std::string, YAML::Node>& parameters)
      : world_(fovea::SimulatedWorld::fromFiles("configs/scenarios/fig2.yaml", 1)),
        pipeline_(selfLocator(parameters)) {}

  /// One cycle with the true landmarks within 4 m and +-0.6 rad as percepts (noisy), plus `extra`.
  void step(double turnRate, const std::vector<PolePercept>& extra = {}) {
    fovea::Blackboard& bb = pipeline_.blackboard();
    world_->fillInputs(0, bb);
    LandmarkPercept& percept = bb.get<LandmarkPercept>();
    percept = LandmarkPercept{};
    percept.time = bb.get<CameraImage>().timestamp;  // SelfLocator weighs an image's percepts once
    const fovea::Pose2 truth = world_->robotPose(0);
    truth_ = truth;
    for (const FieldPole& pole : world_->field().poles) addIfVisible(truth, pole.position, pole.bands, percept);
    for (const FieldGoal& goal : world_->field().goals) {
      for (const auto& [post, side] : {std::pair{goal.leftPost, GoalPostPercept::Side::left},
                                       std::pair{goal.rightPost, GoalPostPercept::Side::right}}) {
        PolePercept p;
        if (!addIfVisible(truth, post, {}, percept, &p)) continue;
        percept.goalPosts.push_back({goal.colour, side, p.observation});
        percept.poles.pop_back();
      }
    }
    for (const PolePercept& p : extra) percept.poles.push_back(p);
    pipeline_.cycle();
    WalkRequest walk;
    walk.mode = WalkRequest::Mode::velocity;
    walk.vx = 0.1;
    walk.vtheta = turnRate;
    world_->applyRequests(0, HeadJointRequest{}, walk);
    world_->step(0.033);
  }

  const RobotPose& pose() const { return pipeline_.get<RobotPose>(); }
  double positionError() const { return std::hypot(pose().x - truth_.x, pose().y - truth_.y); }

 private:
  bool addIfVisible(const fovea::Pose2& truth, const Eigen::Vector2d& where, const std::vector<std::string>& bands,
                    LandmarkPercept& percept, PolePercept* out = nullptr) {
    const Eigen::Vector2d rel = truth.inverse() * where;
    const double bearing = std::atan2(rel.y(), rel.x());
    if (rel.norm() > 4.0 || std::abs(bearing) > 0.6) return false;
    PolePercept p;
    p.bands = bands;
    p.observation.distance = rel.norm() * (1.0 + 0.05 * noise_(rng_));
    p.observation.bearing = bearing + 0.01 * noise_(rng_);
    p.observation.position =
        p.observation.distance * Eigen::Vector2d(std::cos(p.observation.bearing), std::sin(p.observation.bearing));
    p.observation.covariance = fovea::Gaussian2::covarianceFromAxes(bearing, 0.1 * rel.norm(), 0.04 * rel.norm());
    p.observation.footVisible = true;
    percept.poles.push_back(p);
    if (out) *out = p;
    return true;
  }

  std::unique_ptr<fovea::SimulatedWorld> world_;
  fovea::testing::ModuleHarness pipeline_;
  fovea::Pose2 truth_;
  std::mt19937_64 rng_{7};
  std::normal_distribution<double> noise_;
};

PolePercept garbagePole(int k) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr double inf = std::numeric_limits<double>::infinity();
  PolePercept p;
  p.bands = {"yellow", "blue", "yellow"};
  switch (k % 4) {
    case 0:
      p.observation.bearing = nan;
      p.observation.distance = 1.0;
      break;
    case 1:
      p.observation.bearing = 0.1;
      p.observation.distance = inf;
      break;
    case 2:
      p.observation.bearing = 0.1;
      p.observation.distance = -2.0;
      break;
    default:
      p.observation.bearing = 0.1;
      p.observation.distance = 1.0;
      p.observation.covariance(0, 1) = nan;
      break;
  }
  return p;
}

}  // namespace

TEST(SelfLocator, NonFinitePerceptsNeverCorruptTheEstimate) {
  SyntheticRig clean({{"startPose", YAML::Load("[-0.5, 0.0, 0.0]")}});
  SyntheticRig dirty({{"startPose", YAML::Load("[-0.5, 0.0, 0.0]")}});
  for (int k = 0; k < 300; ++k) {
    clean.step(0.4);
    dirty.step(0.4, {garbagePole(k), garbagePole(k + 1)});
    ASSERT_TRUE(std::isfinite(dirty.pose().x) && std::isfinite(dirty.pose().theta) &&
                dirty.pose().covariance.allFinite())
        << "cycle " << k;
    // The garbage is skipped, so both filters see the same evidence and draw the same numbers.
    ASSERT_EQ(dirty.pose().x, clean.pose().x) << "cycle " << k;
  }
  EXPECT_LT(dirty.positionError(), 0.2);
}

TEST(SelfLocator, SameSeedSameEstimateOtherSeedOtherSamples) {
  SyntheticRig a({{"seed", YAML::Node(5)}});
  SyntheticRig b({{"seed", YAML::Node(5)}});
  SyntheticRig c({{"seed", YAML::Node(6)}});
  bool differs = false;
  for (int k = 0; k < 200; ++k) {
    a.step(0.5);
    b.step(0.5);
    c.step(0.5);
    ASSERT_EQ(a.pose().x, b.pose().x);
    ASSERT_EQ(a.pose().theta, b.pose().theta);
    differs = differs || a.pose().x != c.pose().x;
  }
  EXPECT_TRUE(differs);
  EXPECT_LT(a.positionError(), 0.3) << "global localization on synthetic percepts";
}

TEST(SelfLocator, RejectsAMalformedStartPose) {
  EXPECT_EQ(fovea::testing::configError([] {
              selfLocator({{"startPose", YAML::Load("[1.0, 2.0]")}});
            }),
            "test: module 'SelfLocator': startPose must be [x, y, theta] or empty");
}

// End to end on the field of the current rules: rendered images, the vision chain with
// LinePerceptor, SelfLocator on lines alone (the white posts are alike), the robot walking the
// localization-2024 figure eight with a head sweep. Short, for CI; the experiment
// (configs/experiments/localization-2024.yaml) and fovea-line-localization-report run longer.
TEST(SelfLocator, TracksOnLinesOnThe2024Field) {
  LocalizationRig::Setup s;
  s.scenario = "configs/scenarios/localization-2024.yaml";
  s.waypoints = {{0.0, 0.0}, {3.0, 2.0}, {3.0, -2.0}};
  s.selfLocator["startPose"] = YAML::Load("[-3.0, -2.0, 0.588]");
  s.selfLocator["startDeviation"] = YAML::Load("[0.1, 0.1, 0.1]");
  s.tilt = 0.4;
  LocalizationRig rig(s);
  TrackingStatistics stats(3.0);
  rig.runUntil(12.0, [&] { stats.add(rig.time(), rig.positionError(), rig.headingError()); });
  const TrackingFigures f = stats.figures();
  std::printf("2024 field: position RMSE %.3f m, heading RMSE %.3f rad\n", f.positionRmse, f.headingRmse);
  EXPECT_LT(f.positionRmse, 0.08);
  EXPECT_LT(f.headingRmse, 0.05);
  EXPECT_TRUE(rig.pose().valid);
}
