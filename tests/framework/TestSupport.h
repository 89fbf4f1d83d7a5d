#pragma once

#include <filesystem>
#include <string>

#include "fovea/Config.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"

inline std::filesystem::path testPlugins(const std::string& kind = "good") {
  return std::filesystem::path(FOVEA_TEST_PLUGIN_DIR) / kind;
}
inline std::filesystem::path testConfig(const std::string& name) {
  return std::filesystem::path(FOVEA_TEST_CONFIG_DIR) / name;
}

/// The message of the ConfigError thrown while loading and building `file`, or "" if none.
inline std::string configError(const std::string& file, const fovea::Registry& registry,
                               const fovea::PlatformSpec& platform = {}) {
  try {
    fovea::Pipeline pipeline(fovea::loadConfig(testConfig(file)), registry, platform);
  } catch (const fovea::ConfigError& e) {
    return e.what();
  }
  return "";
}
