#pragma once

#include <Eigen/Core>

#include "fovea/Representation.h"

/// Torso orientation and rates from the IMU (accelerometer, gyroscopes), in the torso frame
/// (x forward, y left, z up).
struct InertialData {
  double roll = 0.0;   ///< rad, torso rotation about x, positive lifts the left side (leans right)
  double pitch = 0.0;  ///< rad, torso rotation about y, positive leans forward
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();  ///< rad/s about x, y, z
  Eigen::Vector3d acc = Eigen::Vector3d(0.0, 0.0, 9.81);  ///< m/s^2, specific force (reads +g upright at rest)

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(roll), CEREAL_NVP(pitch), CEREAL_NVP(gyro), CEREAL_NVP(acc));
  }
};
FOVEA_REPRESENTATION(InertialData, 1);
