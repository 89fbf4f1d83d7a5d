#pragma once

#include <Eigen/Core>

#include "fovea/Representation.h"

/// The ball as one camera image showed it (BallPerceptor). Only meaningful when `seen`.
struct BallPercept {
  bool seen = false;   ///< true if a ball was found in this image
  double time = 0.0;   ///< s, CameraImage timestamp of the image the ball was found in
  /// m, robot frame (x forward, y left): the ball centre projected onto the ground.
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  /// m^2, covariance of `position` from the camera's angular uncertainty (and the fit's spread).
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  Eigen::Vector2d imageCentre = Eigen::Vector2d::Zero();  ///< px, (column, row) of the ball's centre
  double imageRadius = 0.0;  ///< px, radius of the ball in the image
  double bearing = 0.0;      ///< rad, direction of `position` from the robot's x axis, anticlockwise
  double distance = 0.0;     ///< m, ground distance of `position` from the robot's origin

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(seen), CEREAL_NVP(time), CEREAL_NVP(position), CEREAL_NVP(covariance), CEREAL_NVP(imageCentre),
       CEREAL_NVP(imageRadius), CEREAL_NVP(bearing), CEREAL_NVP(distance));
  }
};
FOVEA_REPRESENTATION(BallPercept, 1);
