#pragma once

#include <filesystem>

#include "RobotErrors.h"
#include "representations/platform/RobotDescription.h"

namespace fovea {

/// Loads robots/*.yaml (schema in docs/scenarios.md), rejecting every bad value with a located
/// one-line ConfigError.
RobotDescription loadRobot(const std::filesystem::path& file);
/// The file's `errors:` section (all zero without one), checked the same way.
RobotErrors loadRobotErrors(const std::filesystem::path& file);

}  // namespace fovea
