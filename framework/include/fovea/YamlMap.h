#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "fovea/Config.h"

namespace fovea {

/// The allowed values of a number in a YAML file, for the check and for the message.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minOpen = false;   ///< min itself is not allowed
  const char* unit = "";  ///< printed after the interval, e.g. "m"

  static Range positive(const char* unit, double max = std::numeric_limits<double>::infinity()) {
    return {0.0, max, true, unit};
  }
  static Range nonNegative(const char* unit, double max = std::numeric_limits<double>::infinity()) {
    return {0.0, max, false, unit};
  }
  static Range any(const char* unit) { return {.unit = unit}; }
  bool contains(double v) const { return (minOpen ? v > min : v >= min) && v <= max; }
  /// "a number in (0, 50] m", "a number >= 0 s", "a number m".
  std::string describe() const;
};

/// One YAML map of a data file (a field, robot or scenario description), its values decoded by
/// ParameterCodec like module parameters, every problem a ConfigError in one line:
/// "file:line:col: what is wrong, what would be right". Construction rejects keys that are not in
/// `known`, with a did-you-mean hint.
class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string file, std::string path, const std::vector<std::string>& known);
  /// Accepts any key (maps whose keys are names the file chooses).
  struct AnyKeys {};
  YamlMap(const YAML::Node& node, std::string file, std::string path, AnyKeys);
  /// Reads a whole file with loadYamlFile(); it must be a map.
  static YamlMap file(const std::filesystem::path& file, const std::vector<std::string>& known);

  const std::string& fileName() const { return file_; }
  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node node(const std::string& key) const;  ///< required
  Location where(const std::string& key) const;
  Location where() const { return locationOf(node_, file_); }
  std::string keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  double number(const std::string& key, const Range& range) const;
  double number(const std::string& key, const Range& range, double fallback) const;
  int integer(const std::string& key, int min, int max) const;
  bool flag(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// One of `choices`; anything else names the choices.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  /// A list of exactly N numbers, each in range.
  Eigen::Vector2d vector2(const std::string& key, const Range& range) const;
  Eigen::Vector3d vector3(const std::string& key, const Range& range) const;
  std::vector<std::string> texts(const std::string& key) const;

  /// The map under `key`; an absent key gives an empty map.
  YamlMap map(const std::string& key, const std::vector<std::string>& known) const;
  /// The map under `key` whose keys are names the file chooses (a colour palette).
  YamlMap openMap(const std::string& key) const;
  std::vector<std::string> keys() const;
  /// The maps of the list under `key`; an absent key gives an empty list.
  std::vector<YamlMap> list(const std::string& key, const std::vector<std::string>& known) const;

 private:
  std::vector<double> numbers(const std::string& key, std::size_t count, const Range& range) const;
  double checkedNumber(const YAML::Node& n, const std::string& path, const Range& range) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace fovea
