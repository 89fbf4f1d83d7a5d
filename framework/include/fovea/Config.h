#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace fovea {

/// Where a value came from: file and 1-based line and column (0 when unknown).
struct Location {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;
};

/// A configuration problem, with its location already in the message ("file:line:col: what").
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ConfigError(const Location& where, const std::string& what);
};

/// A configuration value and where it was written. Assigning one Located to another rebinds the
/// node: a copied YAML::Node refers to the same node as its original, and YAML::Node's own
/// assignment rewrites that node, so after `PipelineConfig c = base; c.parameters[m][k] = value;`
/// base (and every other copy of it) would have had the value too.
struct Located {
  YAML::Node node;
  Location where;

  Located() = default;
  Located(YAML::Node n, Location w = {}) : node(std::move(n)), where(std::move(w)) {}
  Located(const Located&) = default;
  Located& operator=(const Located& other) {
    node.reset(other.node);
    where = other.where;
    return *this;
  }
};

/// The top-level keys a pipeline file may have beyond the framework's own. Keys in `pathKeys`
/// hold file names, resolved against the file that names them.
struct ConfigSchema {
  std::set<std::string> pathKeys;
  std::set<std::string> valueKeys;
};

/// A pipeline configuration after all `extends:` overlays are merged (later files win per key:
/// per representation in `providers`, per parameter in `parameters`, per top-level key otherwise).
struct PipelineConfig {
  std::filesystem::path file;
  std::map<std::string, Located> providers;                          ///< representation -> module name, or `off`
  std::map<std::string, std::map<std::string, Located>> parameters;  ///< module -> name -> value
  std::map<std::string, Location> parameterModules;                  ///< module -> where its parameters were last set
  std::map<std::string, Located> settings;  ///< other top-level keys; path keys already resolved
  std::vector<std::filesystem::path> pluginPath;
  double cycleTime = 0.033;  ///< s

  bool has(const std::string& key) const { return settings.count(key) != 0; }
  /// A resolved path setting; throws ConfigError if it is missing.
  std::filesystem::path path(const std::string& key) const;
};

/// Loads a pipeline file and its overlays. Throws ConfigError for missing or unreadable files,
/// malformed YAML, unknown top-level keys and values of the wrong shape.
PipelineConfig loadConfig(const std::filesystem::path& file, const ConfigSchema& schema = {});

/// Largest YAML file loadYamlFile() reads, bytes: thousands of times the largest pipeline, field,
/// robot or scenario file, small enough that naming a wrong file fails at once.
inline constexpr std::uintmax_t kMaxYamlFileSize = 16 * 1024 * 1024;

/// Loads a YAML file, turning yaml-cpp's exceptions into ConfigError with file:line:column. Only
/// regular files of at most kMaxYamlFileSize bytes are read: a directory, a device (/dev/zero), a
/// FIFO or a larger file is a ConfigError before anything is read.
YAML::Node loadYamlFile(const std::filesystem::path& file);

Location locationOf(const YAML::Node& node, const std::string& file);

}  // namespace fovea
