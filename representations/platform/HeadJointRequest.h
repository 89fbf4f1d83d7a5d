#pragma once

#include "fovea/Representation.h"

/// Target head joint angles for the platform's servo controllers. The platform clamps them to
/// the robot's joint limits and moves with the robot's speed and acceleration limits.
struct HeadJointRequest {
  double pan = 0.0;       ///< rad, positive turns the head to the left
  double tilt = 0.0;      ///< rad, positive looks down
  double maxSpeed = 0.0;  ///< rad/s, at most the robot's limit; 0 means the robot's limit

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(pan), CEREAL_NVP(tilt), CEREAL_NVP(maxSpeed));
  }
};
FOVEA_REPRESENTATION(HeadJointRequest, 1);
