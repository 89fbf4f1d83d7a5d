#pragma once

#include "fovea/Pipeline.h"

namespace fovea {

/// What SimulatedWorld writes into (provides) and reads from (reads) each robot's blackboard,
/// with GroundTruth restricted to evaluation modules.
PlatformSpec simulatorPlatformSpec();

}  // namespace fovea
