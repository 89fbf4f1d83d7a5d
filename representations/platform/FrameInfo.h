#pragma once

#include <cstdint>

#include "fovea/Representation.h"

/// The time of the current cognition cycle, as the platform saw it.
struct FrameInfo {
  double time = 0.0;           ///< s since the start of the run (simulated time in the simulator)
  std::uint64_t cycle = 0;     ///< number of this cycle, from 0
  double cycleTime = 0.033;    ///< s between cycles

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(time), CEREAL_NVP(cycle), CEREAL_NVP(cycleTime));
  }
};
FOVEA_REPRESENTATION(FrameInfo, 1);
