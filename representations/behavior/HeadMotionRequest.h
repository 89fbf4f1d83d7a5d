#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "fovea/Representation.h"

/// What the head should look at, from a head behaviour (ActiveGazeControl, LookAtBall,
/// ScanPattern); HeadMotionController turns it into joint angles.
struct HeadMotionRequest {
  enum class Mode : std::uint8_t {
    gazePoint = 0,  ///< point the optical axis at `gazePoint` on the ground
    panTilt = 1,    ///< move the joints to `pan`, `tilt`
  };
  Mode mode = Mode::panTilt;
  Eigen::Vector2d gazePoint = Eigen::Vector2d(1.0, 0.0);  ///< m, on the ground, robot frame (mode gazePoint)
  double pan = 0.0;   ///< rad, positive turns left (mode panTilt)
  double tilt = 0.4;  ///< rad, positive looks down (mode panTilt)
  double maxSpeed = 0.0;  ///< rad/s per joint, 0: the controller's limit

  template <class Archive>
  void serialize(Archive& ar) {
    auto m = static_cast<std::uint8_t>(mode);
    ar(cereal::make_nvp("mode", m), CEREAL_NVP(gazePoint), CEREAL_NVP(pan), CEREAL_NVP(tilt), CEREAL_NVP(maxSpeed));
    mode = m == 0 ? Mode::gazePoint : Mode::panTilt;
  }
};
FOVEA_REPRESENTATION(HeadMotionRequest, 1);
