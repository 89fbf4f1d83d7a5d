#pragma once

#include "fovea/Representation.h"

/// A kick the behaviour asks the motion for: the ball, if it lies at a foot, leaves in
/// `direction` at `speed` (the simulator adds the robot file's kick noise). While `active` stays
/// true the motion kicks whenever the ball is at a foot and the last kick is over.
struct KickRequest {
  bool active = false;     ///< false: no kick
  double direction = 0.0;  ///< rad, robot frame: 0 straight ahead, positive to the left
  double speed = 0.0;      ///< m/s the ball should leave the foot with

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(active), CEREAL_NVP(direction), CEREAL_NVP(speed));
  }
};
FOVEA_REPRESENTATION(KickRequest, 1);
