#pragma once

#include "fovea/Representation.h"
#include "fovea/math/Pose2.h"

/// Accumulated walking odometry: the robot's pose in an odometry frame that starts at the
/// robot's start pose and drifts. Modules use differences between cycles, never the absolute value.
struct OdometryData {
  fovea::Pose2 pose;  ///< x, y in m, theta in rad, since the start of the run

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(pose));
  }
};
FOVEA_REPRESENTATION(OdometryData, 1);
