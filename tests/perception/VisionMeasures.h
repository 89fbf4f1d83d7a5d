#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "VisionRig.h"

/// Measurements on rendered frames shared by the tests and fovea-vision-report, so that the
/// figures the report prints are the ones the tests assert.
struct ObstacleFigures {
  double distance = 0.0;   ///< m, pole axis from the robot
  int frames = 0;
  int endpoints = 0;       ///< obstacle endpoints on the pole, over all frames
  int misses = 0;          ///< frames without any endpoint on the pole
  double meanError = 0.0;  ///< m, mean | |end - axis| - radius |
  double maxError = 0.0;   ///< m
  double meanSigma = 0.0;  ///< m, mean radial standard deviation the percept claims
};

/// A black pole (radius 0.1 m, 0.9 m tall) straight ahead of a robot at (-2, 1) facing +x, the
/// head looking at its foot.
inline ObstacleFigures measureObstacle(double distance, int frames, std::uint64_t seed = 1) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(-2.0, 1.0, 0.0);
  fovea::ScenarioObstacle pole;
  pole.position = {-2.0 + distance, 1.0};
  pole.radius = 0.1;
  pole.height = 0.9;
  setup.obstacles = {pole};
  setup.seed = seed;
  VisionRig rig(setup);
  rig.setHead(0.0, tiltToLookAt(distance));
  ObstacleFigures f;
  f.distance = distance;
  const Eigen::Vector2d axis(distance, 0.0);
  double sum = 0.0, sigma = 0.0;
  for (int i = 0; i < frames; ++i) {
    rig.frame();
    int onPole = 0;
    for (const auto& s : rig.obstacles().scanlines) {
      if (!s.endsOnObstacle) continue;
      const double error = std::abs((s.groundEnd - axis).norm() - pole.radius);
      ++onPole;
      sum += error;
      f.maxError = std::max(f.maxError, error);
      sigma += std::sqrt(s.endCovariance(0, 0));
    }
    f.endpoints += onPole;
    f.misses += onPole == 0;
  }
  f.frames = frames;
  if (f.endpoints > 0) {
    f.meanError = sum / f.endpoints;
    f.meanSigma = sigma / f.endpoints;
  }
  return f;
}

struct BallFigures {
  double distance = 0.0;   ///< m
  int frames = 0;
  int detections = 0;
  double meanError = 0.0;  ///< m, of the detected positions
  double maxError = 0.0;   ///< m
};

/// The ball at (distance, 0.2) from a robot at (-3, 0) facing +x, the head looking at it.
inline BallFigures measureBall(double distance, int frames, std::uint64_t seed = 1) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(-3.0, 0.0, 0.0);
  setup.ball = {-3.0 + distance, 0.2};
  setup.seed = seed;
  VisionRig rig(setup);
  rig.setHead(std::atan2(0.2, distance), tiltToLookAt(std::hypot(distance, 0.2)));
  BallFigures f;
  f.distance = distance;
  f.frames = frames;
  double sum = 0.0;
  for (int i = 0; i < frames; ++i) {
    rig.frame();
    if (!rig.ball().seen) continue;
    ++f.detections;
    const double error = (rig.ball().position - Eigen::Vector2d(distance, 0.2)).norm();
    sum += error;
    f.maxError = std::max(f.maxError, error);
  }
  if (f.detections > 0) f.meanError = sum / f.detections;
  return f;
}

struct EmptyFieldFigures {
  int frames = 0;
  int scanlines = 0;          ///< reported scanlines, all frames
  int obstaclePoints = 0;     ///< scanlines ending on an obstacle, all frames
  int ballDetections = 0;     ///< balls seen (there is none on the carpet)
};

/// No robots, obstacles or ball: the robot stands at several places and sweeps its head.
inline EmptyFieldFigures measureEmptyField(int framesPerPose, std::uint64_t seed = 1) {
  EmptyFieldFigures f;
  for (const fovea::Pose2 pose : {fovea::Pose2(-1.0, 0.0, 0.0), fovea::Pose2(1.5, -1.0, 2.5), fovea::Pose2(0.0, 1.5, -1.2)}) {
    VisionRig::Setup setup;
    setup.robot = pose;
    setup.seed = seed;
    VisionRig rig(setup);
    for (int i = 0; i < framesPerPose; ++i) {
      const double phase = 2.0 * std::numbers::pi * i / framesPerPose;
      rig.setHead(1.2 * std::sin(phase), 0.45 + 0.35 * std::cos(phase));
      rig.frame();
      ++f.frames;
      f.scanlines += static_cast<int>(rig.obstacles().scanlines.size());
      for (const auto& s : rig.obstacles().scanlines) f.obstaclePoints += s.endsOnObstacle;
      f.ballDetections += rig.ball().seen;
    }
  }
  return f;
}
