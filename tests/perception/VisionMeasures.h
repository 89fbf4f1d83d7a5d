#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "VisionRig.h"

/// Measurements on rendered frames shared by the tests and fovea-vision-report, so that the
/// figures the report prints are the ones the tests assert.
struct ObstacleFigures {
  double distance = 0.0;  ///< m, pole axis from the robot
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
  double distance = 0.0;  ///< m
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
  int scanlines = 0;       ///< reported scanlines, all frames
  int obstaclePoints = 0;  ///< scanlines ending on an obstacle, all frames
  int ballDetections = 0;  ///< balls seen (there is none on the carpet)
};

/// No robots, obstacles or ball: the robot stands at several places and sweeps its head.
inline EmptyFieldFigures measureEmptyField(int framesPerPose, std::uint64_t seed = 1) {
  EmptyFieldFigures f;
  for (const fovea::Pose2 pose :
       {fovea::Pose2(-1.0, 0.0, 0.0), fovea::Pose2(1.5, -1.0, 2.5), fovea::Pose2(0.0, 1.5, -1.2)}) {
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

/// Ball and goal posts on the 2024 field, from random views, flat light or the sports hall.
struct BallAndPostFigures {
  int frames = 0;
  int ballsInView = 0;            ///< frames whose image shows the ball's centre (8 px from the border)
  int ballsFound = 0;             ///< of those, a ball reported within 0.15 m + 10 % of its distance
  int falseBalls = 0;             ///< balls reported farther from the true one, any frame
  int postsInView = 0;            ///< true goal posts whose foot is in the image, within 5 m
  int postsFound = 0;             ///< of those, one reported within 0.3 m + 15 % of its distance
  int falsePosts = 0;             ///< reported posts with no true post there
  int falsePostsOffCarpet = 0;    ///< of those, standing beyond the carpet (a wall, a door, a person)
  int obstacleEnds = 0;           ///< scanlines ending on an obstacle (there is none on the carpet)
  int obstacleEndsOffCarpet = 0;  ///< of those, beyond the carpet's edge (people, furniture)
};

/// `frames` views from random places on the 2024 field (modern KidSize robot, seeded): the ball
/// 0.5-4 m ahead within 0.5 rad of the robot's heading, the head looking roughly at it, or a
/// third of the views looking far (tilt 0.05-0.25 rad) so that goals, walls and doors show.
inline BallAndPostFigures measureBallAndPosts(int frames, std::uint64_t seed = 1, bool hall = false) {
  BallAndPostFigures f;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  for (int frame = 0; frame < frames; ++frame) {
    const fovea::Pose2 robot(uniform(-4.0, 4.0), uniform(-2.8, 2.8), uniform(-3.14159, 3.14159));
    const double d = uniform(0.5, 4.0);
    const double bearing = uniform(-0.5, 0.5);
    const Eigen::Vector2d ball = robot * Eigen::Vector2d(d * std::cos(bearing), d * std::sin(bearing));
    const bool far = frame % 3 == 2;
    const double pan = bearing + uniform(-0.15, 0.15);
    const double tilt = far ? uniform(0.05, 0.25) : std::atan2(0.74, d) + uniform(-0.05, 0.05);
    VisionRig::Setup setup = hall ? hall2024Setup(robot) : field2024Setup(robot);
    setup.ball = ball;
    setup.seed = seed * 1000 + static_cast<std::uint64_t>(frame);
    VisionRig rig(setup);
    rig.setHead(pan, tilt);
    rig.frame();
    ++f.frames;
    const FieldDimensions& field = rig.world().field();
    const fovea::CameraModel& camera = rig.world().camera(0);
    const fovea::Pose3 pose = rig.world().cameraPose(0);
    const fovea::Pose2 truePose = rig.world().robotPose(0);
    const auto inImage = [&](const Eigen::Vector3d& p, double margin) {
      const auto px = camera.project(pose, p);
      return px && px->x() >= margin && px->y() >= margin && px->x() < camera.width() - margin &&
             px->y() < camera.height() - margin;
    };
    const Eigen::Vector2d ballRel = truePose.inverse() * ball;
    const bool ballVisible = std::abs(ball.x()) < field.carpetHalfLength() &&
                             std::abs(ball.y()) < field.carpetHalfWidth() &&
                             inImage({ball.x(), ball.y(), 0.5 * field.ballDiameter}, 8.0);
    const BallPercept& b = rig.ball();
    const bool ballRight = b.seen && (b.position - ballRel).norm() < 0.15 + 0.1 * ballRel.norm();
    f.ballsInView += ballVisible;
    f.ballsFound += ballVisible && ballRight;
    f.falseBalls += b.seen && !ballRight;
    std::vector<Eigen::Vector2d> posts;
    for (const auto& g : field.goals) posts.insert(posts.end(), {g.leftPost, g.rightPost});
    const auto& reported = rig.landmarks().goalPosts;
    for (const auto& p : posts) {
      const double distance = (truePose.inverse() * p).norm();
      if (distance > 5.0 || !inImage({p.x(), p.y(), 0.0}, 2.0)) continue;
      ++f.postsInView;
      const bool found = std::any_of(reported.begin(), reported.end(), [&](const GoalPostPercept& r) {
        return (Eigen::Vector2d(truePose * r.observation.position) - p).norm() < 0.3 + 0.15 * distance;
      });
      f.postsFound += found;
    }
    for (const auto& s : rig.obstacles().scanlines) {
      if (!s.endsOnObstacle) continue;
      const Eigen::Vector2d at = truePose * s.groundEnd;
      ++f.obstacleEnds;
      f.obstacleEndsOffCarpet +=
          std::abs(at.x()) > field.carpetHalfLength() || std::abs(at.y()) > field.carpetHalfWidth();
    }
    for (const auto& r : reported) {
      const Eigen::Vector2d at = truePose * r.observation.position;
      const double distance = r.observation.position.norm();
      const bool real = std::any_of(posts.begin(), posts.end(),
                                    [&](const Eigen::Vector2d& p) { return (at - p).norm() < 0.3 + 0.15 * distance; });
      if (real) continue;
      ++f.falsePosts;
      f.falsePostsOffCarpet +=
          std::abs(at.x()) > field.carpetHalfLength() || std::abs(at.y()) > field.carpetHalfWidth();
    }
  }
  return f;
}
