#pragma once

#include <cstdint>

#include "fovea/Representation.h"
#include "fovea/math/Pose2.h"

/// What the walking engine should do. Velocities and targets are in the robot frame
/// (x forward, y left); the platform limits them to the robot's speed and acceleration.
struct WalkRequest {
  enum class Mode : std::uint8_t { stand = 0, velocity = 1, target = 2 };

  Mode mode = Mode::stand;  ///< stand still, walk with (vx, vy, vtheta), or walk to `target`
  double vx = 0.0;          ///< m/s forward (mode velocity)
  double vy = 0.0;          ///< m/s to the left (mode velocity)
  double vtheta = 0.0;      ///< rad/s anticlockwise (mode velocity)
  /// m, m, rad: pose relative to the robot's pose when the request is applied (mode target);
  /// a module re-sends it every cycle from its current estimate, so it shrinks as the robot arrives.
  fovea::Pose2 target;

  template <class Archive>
  void serialize(Archive& ar) {
    auto m = static_cast<std::uint8_t>(mode);
    ar(cereal::make_nvp("mode", m), CEREAL_NVP(vx), CEREAL_NVP(vy), CEREAL_NVP(vtheta), CEREAL_NVP(target));
    mode = m <= 2 ? static_cast<Mode>(m) : Mode::stand;  // a corrupt log must not make the robot walk
  }
};
FOVEA_REPRESENTATION(WalkRequest, 1);
