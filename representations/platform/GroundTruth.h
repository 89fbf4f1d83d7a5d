#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "fovea/Representation.h"
#include "fovea/math/Pose2.h"
#include "fovea/math/Pose3.h"

/// A robot or obstacle as it really is.
struct GroundTruthObject {
  std::string name;  ///< scenario name of the robot, or "obstacle<N>"
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame
  double theta = 0.0;   ///< rad, heading (0 for obstacles)
  double radius = 0.1;  ///< m
  double height = 0.6;  ///< m
  bool teammate = false;  ///< on the same team as this robot
  bool isStatic = false;  ///< never moves (field obstacles, static scenario obstacles)

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(name), CEREAL_NVP(position), CEREAL_NVP(theta), CEREAL_NVP(radius), CEREAL_NVP(height),
       CEREAL_NVP(teammate), CEREAL_NVP(isStatic));
  }
};

/// The true state of the simulated world from this robot's point of view. Only evaluation
/// modules may require it (the platform restricts it), so that cognition cannot cheat.
struct GroundTruth {
  std::string robotName;  ///< scenario name of this robot
  fovea::Pose2 robotPose;  ///< this robot in the field frame, m, m, rad
  fovea::Pose3 cameraPose;  ///< camera in the field frame (x along the optical axis, y left, z up), m
  double headPan = 0.0;    ///< rad, true
  double headTilt = 0.0;   ///< rad, true
  bool walking = false;    ///< the walking engine is stepping
  Eigen::Vector2d ballPosition = Eigen::Vector2d::Zero();  ///< m, field frame, centre projected to the ground
  Eigen::Vector2d ballVelocity = Eigen::Vector2d::Zero();  ///< m/s, field frame
  double ballRadius = 0.0325;  ///< m
  std::vector<GroundTruthObject> robots;     ///< every other robot
  std::vector<GroundTruthObject> obstacles;  ///< static and moving obstacle poles

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(robotName), CEREAL_NVP(robotPose), CEREAL_NVP(cameraPose), CEREAL_NVP(headPan), CEREAL_NVP(headTilt),
       CEREAL_NVP(walking), CEREAL_NVP(ballPosition), CEREAL_NVP(ballVelocity), CEREAL_NVP(ballRadius),
       CEREAL_NVP(robots), CEREAL_NVP(obstacles));
  }
};
FOVEA_REPRESENTATION(GroundTruth, 1);
