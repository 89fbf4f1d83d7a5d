#pragma once

#include <filesystem>

#include "representations/platform/RobotDescription.h"

namespace fovea {

/// Loads robots/*.yaml (schema in docs/scenarios.md), rejecting every bad value with a located
/// one-line ConfigError.
RobotDescription loadRobot(const std::filesystem::path& file);

}  // namespace fovea
