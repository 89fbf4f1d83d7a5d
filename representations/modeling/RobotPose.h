#pragma once

#include <Eigen/Core>
#include <cereal/types/vector.hpp>
#include <vector>

#include "fovea/Representation.h"

/// The robot's own pose on the field as a Gaussian, from self-localization. The field frame is
/// centred on the centre spot, x toward the opponent goal, y to the left, theta anticlockwise from x.
struct RobotPose {
  double x = 0.0;      ///< m, field frame
  double y = 0.0;      ///< m, field frame
  double theta = 0.0;  ///< rad, heading in (-pi, pi]
  /// Covariance of (x, y, theta): m^2 on the position block, rad^2 for theta, m*rad off-diagonal.
  /// The default (3 m, 3 m, pi rad standard deviations) says "anywhere on a KidSize field".
  Eigen::Matrix3d covariance = Eigen::Vector3d(9.0, 9.0, 9.8696044).asDiagonal();
  /// m^2, eigenvalues of the 2x2 position block of `covariance`, largest first (the squared
  /// semi-axes of the 1-sigma position ellipse); the gaze controller looks along the major axis.
  Eigen::Vector2d positionEigenvalues = Eigen::Vector2d(9.0, 9.0);
  /// Unit eigenvectors of the position block as columns, in the order of positionEigenvalues.
  Eigen::Matrix2d positionEigenvectors = Eigen::Matrix2d::Identity();
  double validity = 0.0;  ///< in [0, 1]: how much the estimate is supported by recent observations
  bool valid = false;     ///< true if the estimate is good enough to act on
  /// (x m, y m, theta rad) of each sample that sensor resetting put into the set this cycle, so
  /// that an evaluation can count resets onto a wrong pose.
  std::vector<Eigen::Vector3d> resets;

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(x), CEREAL_NVP(y), CEREAL_NVP(theta), CEREAL_NVP(covariance), CEREAL_NVP(positionEigenvalues),
       CEREAL_NVP(positionEigenvectors), CEREAL_NVP(validity), CEREAL_NVP(valid), CEREAL_NVP(resets));
  }
};
FOVEA_REPRESENTATION(RobotPose, 2);
