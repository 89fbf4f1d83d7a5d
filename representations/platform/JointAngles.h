#pragma once

#include "fovea/Representation.h"

/// The head joint angles the servos report (measured, with the servos' noise).
struct JointAngles {
  double headPan = 0.0;   ///< rad, positive turns the head to the left
  double headTilt = 0.0;  ///< rad, positive looks down
  double time = 0.0;      ///< s since the start of the run, when the angles were measured

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(headPan), CEREAL_NVP(headTilt), CEREAL_NVP(time));
  }
};
FOVEA_REPRESENTATION(JointAngles, 1);
