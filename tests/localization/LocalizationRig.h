#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "SimulatedWorld.h"
#include "SimulatorPlatform.h"
#include "fovea/math/Angle.h"
#include "fovea/testing/Harness.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/WalkRequest.h"

/// A cognition robot of a scenario with a pipeline of CameraMatrixProvider, the vision chain,
/// SelfLocator (and BallLocator), driven the way `fovea run` drives it. The test plays the
/// behaviour: a head sweep (pan sinusoid at a fixed tilt) and a walk along waypoints, steered
/// from the true pose (the behaviour is not under test; localization is). Run from the repository
/// root (scenario, field and robot files are loaded by relative path).
class LocalizationRig {
 public:
  struct Setup {
    std::string scenario = "configs/scenarios/fig2.yaml";
    std::uint64_t worldSeed = 1;
    std::map<std::string, YAML::Node> selfLocator;  ///< SelfLocator parameters
    std::map<std::string, YAML::Node> ballLocator;  ///< BallLocator parameters
    bool withBallLocator = false;                   ///< also run BallLocator
    /// Field-frame points to walk through in a loop; empty: stand.
    std::vector<Eigen::Vector2d> waypoints;
    double sweepAmplitude = 1.4;  ///< rad, head pan
    double sweepPeriod = 4.0;     ///< s
    double tilt = 0.3;            ///< rad, looking down
  };

  /// The walk the report and the tracking tests use on the 2011 field: a loop through all four
  /// quarters past fig2's robots, starting at fig2's start (-0.5, 0).
  static std::vector<Eigen::Vector2d> fieldLoop() {
    return {{1.6, 0.1}, {1.9, 1.3}, {0.2, 1.5}, {-0.3, 0.3}, {-1.9, -0.3}, {-1.4, -1.6}, {1.4, -1.5}, {0.3, -0.2}};
  }

  explicit LocalizationRig(const Setup& setup)
      : setup_(setup),
        world_(fovea::SimulatedWorld::fromFiles(setup.scenario, setup.worldSeed)),
        pipeline_(config(setup), fovea::simulatorPlatformSpec()),
        robot_(world_->cognitionRobots().at(0)) {}

  /// One cognition cycle and one world step.
  void step() {
    fovea::Blackboard& bb = pipeline_.blackboard();
    world_->fillInputs(robot_, bb);
    pipeline_.cycle();
    HeadJointRequest& head = bb.get<HeadJointRequest>();
    head.pan = setup_.sweepAmplitude * std::sin(2.0 * std::numbers::pi * world_->time() / setup_.sweepPeriod);
    head.tilt = setup_.tilt;
    head.maxSpeed = 0.0;
    WalkRequest& walk = bb.get<WalkRequest>();
    walk = steer();
    world_->applyRequests(robot_, head, walk);
    world_->step(pipeline_.pipeline().cycleTime());
  }

  fovea::SimulatedWorld& world() { return *world_; }
  std::size_t robot() const { return robot_; }
  double time() const { return world_->time(); }
  fovea::Pipeline& pipeline() { return pipeline_.pipeline(); }
  const RobotPose& pose() const { return pipeline_.get<RobotPose>(); }
  const BallModel& ball() const { return pipeline_.get<BallModel>(); }
  /// The true pose at the time the last cycle's inputs were taken.
  fovea::Pose2 truth() const { return truth_; }

  double positionError() const { return std::hypot(pose().x - truth_.x, pose().y - truth_.y); }
  double headingError() const { return std::abs(fovea::angleDifference(pose().theta, truth_.theta)); }

  /// Runs until `until` s, calling observe() after every cycle.
  template <class F>
  void runUntil(double until, F&& observe) {
    while (world_->time() < until - 1e-9) {
      truth_ = world_->robotPose(robot_);
      step();
      observe();
    }
  }

 private:
  static fovea::PipelineConfig config(const Setup& setup) {
    fovea::testing::Parameters parameters{{"SelfLocator", setup.selfLocator}, {"BallLocator", setup.ballLocator}};
    std::erase_if(parameters, [](const auto& module) { return module.second.empty(); });
    fovea::testing::Providers providers{{"CameraMatrix", "CameraMatrixProvider"},
                                        {"ColorTable", "ColorTableProvider"},
                                        {"ColorScanlines", "ColorScanlineProvider"},
                                        {"FieldBoundary", "FieldBoundaryProvider"},
                                        {"ObstaclePercept", "ObstaclePerceptor"},
                                        {"BallPercept", "BallPerceptor"},
                                        {"LandmarkPercept", "LandmarkPerceptor"},
                                        {"LinePercept", "LinePerceptor"},
                                        {"RobotPose", "SelfLocator"}};
    if (setup.withBallLocator) providers["BallModel"] = "BallLocator";
    return fovea::testing::makeConfig(providers, parameters);
  }

  WalkRequest steer() {
    WalkRequest w;
    if (setup_.waypoints.empty()) return w;
    const fovea::Pose2 pose = world_->robotPose(robot_);
    Eigen::Vector2d target = setup_.waypoints[waypoint_];
    if ((target - pose.translation()).norm() < 0.2) {
      waypoint_ = (waypoint_ + 1) % setup_.waypoints.size();
      target = setup_.waypoints[waypoint_];
    }
    const Eigen::Vector2d rel = pose.inverse() * target;
    const double angle = std::atan2(rel.y(), rel.x());
    w.mode = WalkRequest::Mode::velocity;
    w.vtheta = std::clamp(1.5 * angle, -0.8, 0.8);
    w.vx = std::abs(angle) < 0.5 ? 0.2 : 0.03;
    return w;
  }

  Setup setup_;
  std::unique_ptr<fovea::SimulatedWorld> world_;
  fovea::testing::PipelineHarness pipeline_;
  std::size_t robot_ = 0;
  std::size_t waypoint_ = 0;
  fovea::Pose2 truth_;
};

/// Localization figures over one run (REFERENCE "localization error").
struct TrackingFigures {
  double positionRmse = 0.0;  ///< m
  double headingRmse = 0.0;   ///< rad
  double lostShare = 0.0;     ///< share of cycles with a position error above 0.5 m
  int cycles = 0;
};

/// Accumulates TrackingFigures over the cycles after `from` s.
class TrackingStatistics {
 public:
  explicit TrackingStatistics(double from = 10.0) : from_(from) {}
  void add(double time, double positionError, double headingError) {
    if (time < from_) return;
    position_ += positionError * positionError;
    heading_ += headingError * headingError;
    lost_ += positionError > 0.5 ? 1 : 0;
    ++n_;
  }
  TrackingFigures figures() const {
    if (n_ == 0) return {};
    const double n = static_cast<double>(n_);
    return {std::sqrt(position_ / n), std::sqrt(heading_ / n), static_cast<double>(lost_) / n, n_};
  }

 private:
  double from_;
  double position_ = 0.0;
  double heading_ = 0.0;
  int lost_ = 0;
  int n_ = 0;
};

/// Time from `since` until the position error fell below `threshold` m and stayed there for
/// `hold` s; nullopt if that never happened.
class RecoveryTimer {
 public:
  RecoveryTimer(double since, double threshold = 0.3, double hold = 1.0)
      : since_(since), threshold_(threshold), hold_(hold) {}
  void add(double time, double positionError) {
    if (time < since_ || recovered_) return;
    if (positionError >= threshold_) {
      below_ = false;
      return;
    }
    if (!below_) {
      below_ = true;
      belowSince_ = time;
    }
    if (time - belowSince_ >= hold_) recovered_ = belowSince_ - since_;
  }
  std::optional<double> recoveryTime() const { return recovered_; }

 private:
  double since_;
  double threshold_;
  double hold_;
  bool below_ = false;
  double belowSince_ = 0.0;  ///< s, valid while below_
  std::optional<double> recovered_;
};

/// A recovery time for the reports: "1.23 s", or "never".
inline std::string seconds(const std::optional<double>& t) {
  char buffer[32];
  if (!t) return "never";
  std::snprintf(buffer, sizeof buffer, "%.2f s", *t);
  return buffer;
}
