#pragma once

#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "fovea/Config.h"

namespace fovea {

/// The allowed values of a number in a description file, for checking and for the message.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minOpen = false;  ///< min itself is not allowed
  const char* unit = "";  ///< printed after the interval, e.g. "m"

  static Range positive(const char* unit, double max = std::numeric_limits<double>::infinity()) { return {0.0, max, true, unit}; }
  static Range nonNegative(const char* unit, double max = std::numeric_limits<double>::infinity()) { return {0.0, max, false, unit}; }
  static Range any(const char* unit) { return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), false, unit}; }
  std::string describe() const;
};

/// One YAML map of a description file (field, robot, scenario), read with located one-line
/// errors: "file:line:col: what is wrong, what would be right". Construction rejects keys that
/// are not in `known`, with a did-you-mean hint.
class YamlReader {
 public:
  YamlReader(const YAML::Node& node, std::string file, std::string path, std::initializer_list<const char*> known);
  /// Accepts any key (maps whose keys are names the file chooses).
  struct AnyKeys {};
  YamlReader(const YAML::Node& node, std::string file, std::string path, AnyKeys);
  /// Reads the whole file; it must be a map.
  static YamlReader file(const std::string& file, std::initializer_list<const char*> known);

  const std::string& fileName() const { return file_; }
  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node node(const std::string& key) const;  ///< required
  Location where(const std::string& key) const;
  Location where() const { return locationOf(node_, file_); }
  std::string keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  double number(const std::string& key, const Range& range) const;
  double number(const std::string& key, const Range& range, double fallback) const;
  int integer(const std::string& key, int min, int max) const;
  int integer(const std::string& key, int min, int max, int fallback) const;
  bool flag(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// One of `choices`; anything else names the choices.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  std::string choice(const std::string& key, const std::vector<std::string>& choices, const std::string& fallback) const;
  /// A list of exactly N numbers, each in range.
  Eigen::Vector2d vector2(const std::string& key, const Range& range) const;
  Eigen::Vector3d vector3(const std::string& key, const Range& range) const;
  std::vector<std::string> texts(const std::string& key) const;

  /// The map under `key` as a reader; an absent key gives an empty map.
  YamlReader map(const std::string& key, std::initializer_list<const char*> known) const;
  /// The map under `key` whose keys are names the file chooses (a colour palette).
  YamlReader openMap(const std::string& key) const;
  std::vector<std::string> keys() const;
  /// The maps of the list under `key`; an absent key gives an empty list.
  std::vector<YamlReader> list(const std::string& key, std::initializer_list<const char*> known) const;

 private:
  std::vector<double> numbers(const std::string& key, std::size_t count, const Range& range) const;
  double checkedNumber(const YAML::Node& n, const std::string& path, const Range& range) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace fovea
