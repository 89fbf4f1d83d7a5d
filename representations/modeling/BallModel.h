#pragma once

#include <Eigen/Core>

#include "fovea/Representation.h"

/// The estimated ball, from the ball filter.
struct BallModel {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();          ///< m, field frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();          ///< m/s, field frame
  Eigen::Vector2d relativePosition = Eigen::Vector2d::Zero();  ///< m, robot frame (x forward, y left)
  Eigen::Vector2d relativeVelocity = Eigen::Vector2d::Zero();  ///< m/s, robot frame
  /// Covariance of the field-frame state (x, y, vx, vy): m^2, m^2/s and m^2/s^2 blocks. The
  /// default (3 m, 3 m, 1 m/s, 1 m/s standard deviations) says "unknown".
  Eigen::Matrix4d covariance = Eigen::Vector4d(9.0, 9.0, 1.0, 1.0).asDiagonal();
  double timeSinceLastSeen = 0.0;  ///< s since the last ball percept was incorporated (0 if never seen)
  bool valid = false;              ///< true if the estimate is good enough to act on
  bool everSeen = false;           ///< false until the first ball percept

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(position), CEREAL_NVP(velocity), CEREAL_NVP(relativePosition), CEREAL_NVP(relativeVelocity),
       CEREAL_NVP(covariance), CEREAL_NVP(timeSinceLastSeen), CEREAL_NVP(valid), CEREAL_NVP(everSeen));
  }
};
FOVEA_REPRESENTATION(BallModel, 1);
