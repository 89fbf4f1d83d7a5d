#pragma once

#include <cstdint>

#include "fovea/math/Pose2.h"

namespace self_locator {

/// One sample of the filter; `ancestry` is the id of the hypothesis it descends from.
struct Particle {
  fovea::Pose2 pose;
  double weight = 0.0;
  std::uint64_t ancestry = 0;
};

}  // namespace self_locator
