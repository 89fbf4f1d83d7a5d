#pragma once

#include <filesystem>

#include "representations/platform/FieldDimensions.h"

namespace fovea {

/// Loads configs/fields/*.yaml (schema in docs/scenarios.md). Derives the line segments and
/// goal post positions from the dimensions. Every bad value is a ConfigError naming
/// file:line:column, what is wrong and what would be right.
/// The file's `lighting:` section is the renderer's, read by loadFieldLighting (Lighting.h).
FieldDimensions loadField(const std::filesystem::path& file);

}  // namespace fovea
