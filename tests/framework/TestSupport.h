#pragma once

#include <filesystem>
#include <string>

#include "fovea/testing/Harness.h"

inline std::filesystem::path testPlugins(const std::string& kind = "good") {
  return std::filesystem::path(FOVEA_TEST_PLUGIN_DIR) / kind;
}
inline std::filesystem::path testConfig(const std::string& name) {
  return std::filesystem::path(FOVEA_TEST_CONFIG_DIR) / name;
}
/// The test plugins of tests/framework/plugins (a registry of their own, never the real modules).
inline const fovea::Registry& testRegistry() { return fovea::testing::plugins({testPlugins()}); }

/// The message of the ConfigError thrown while loading and building configs/`file`, or "" if none.
inline std::string configError(const std::string& file, const fovea::Registry& registry,
                               const fovea::PlatformSpec& platform = {}) {
  return fovea::testing::configError(testConfig(file), platform, {}, registry);
}
