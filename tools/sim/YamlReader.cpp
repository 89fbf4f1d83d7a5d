#include "YamlReader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fovea/Text.h"

namespace fovea {

namespace {

std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

std::string formatBound(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string Range::describe() const {
  std::string s = "a number";
  const bool hasMin = std::isfinite(min);
  const bool hasMax = std::isfinite(max);
  if (hasMin && hasMax) {
    s += std::string(" in ") + (minOpen ? "(" : "[") + formatBound(min) + ", " + formatBound(max) + "]";
  } else if (hasMin) {
    s += (minOpen ? " > " : " >= ") + formatBound(min);
  } else if (hasMax) {
    s += " <= " + formatBound(max);
  }
  if (unit[0] != '\0') s += std::string(" ") + unit;
  return s;
}

YamlReader::YamlReader(const YAML::Node& node, std::string file, std::string path, std::initializer_list<const char*> known)
    : YamlReader(node, std::move(file), std::move(path), AnyKeys{}) {
  const std::vector<std::string> names(known.begin(), known.end());
  for (const auto& kv : node_) {
    const auto key = kv.first.as<std::string>();
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      throw ConfigError(locationOf(kv.first, file_), "unknown key '" + keyPath(key) + "'" + didYouMean(key, names));
    }
  }
}

YamlReader::YamlReader(const YAML::Node& node, std::string file, std::string path, AnyKeys)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ConfigError(locationOf(node_, file_), (path_.empty() ? std::string("the file") : "'" + path_ + "'") +
                                                    " must be a map, got " + shown(node_));
  }
}

YamlReader YamlReader::file(const std::string& file, std::initializer_list<const char*> known) {
  const YAML::Node root = loadYamlFile(file);
  if (!root.IsMap()) throw ConfigError(locationOf(root, file), "the file must be a YAML map, got " + shown(root));
  return YamlReader(root, file, "", known);
}

YAML::Node YamlReader::node(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n) throw ConfigError(where(), "missing key '" + keyPath(key) + "'");
  return n;
}

Location YamlReader::where(const std::string& key) const {
  const YAML::Node n = node_[key];
  return n ? locationOf(n, file_) : where();
}

double YamlReader::checkedNumber(const YAML::Node& n, const std::string& path, const Range& range) const {
  double v = 0.0;
  const bool ok = n.IsScalar() && YAML::convert<double>::decode(n, v) && std::isfinite(v) &&
                  (range.minOpen ? v > range.min : v >= range.min) && v <= range.max;
  if (!ok) throw ConfigError(locationOf(n, file_), "'" + path + "' must be " + range.describe() + ", got " + shown(n));
  return v;
}

double YamlReader::number(const std::string& key, const Range& range) const {
  return checkedNumber(node(key), keyPath(key), range);
}

double YamlReader::number(const std::string& key, const Range& range, double fallback) const {
  return has(key) ? number(key, range) : fallback;
}

int YamlReader::integer(const std::string& key, int min, int max) const {
  const YAML::Node n = node(key);
  int v = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v) || v < min || v > max) {
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a whole number in [" + std::to_string(min) +
                                                ", " + std::to_string(max) + "], got " + shown(n));
  }
  return v;
}

int YamlReader::integer(const std::string& key, int min, int max, int fallback) const {
  return has(key) ? integer(key, min, max) : fallback;
}

bool YamlReader::flag(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be true or false, got " + shown(n));
  }
  return v;
}

std::string YamlReader::text(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n.IsScalar() || n.Scalar().empty()) {
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a non-empty text, got " + shown(n));
  }
  return n.Scalar();
}

std::string YamlReader::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::string YamlReader::choice(const std::string& key, const std::vector<std::string>& choices) const {
  const std::string v = text(key);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    throw ConfigError(where(key), "'" + keyPath(key) + "' must be one of " + join(choices, ", ") + ", got '" + v + "'" +
                                      didYouMean(v, choices));
  }
  return v;
}

std::string YamlReader::choice(const std::string& key, const std::vector<std::string>& choices,
                               const std::string& fallback) const {
  return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> YamlReader::numbers(const std::string& key, std::size_t count, const Range& range) const {
  const YAML::Node n = node(key);
  if (!n.IsSequence() || n.size() != count) {
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a list of " + std::to_string(count) +
                                                " numbers, got " + shown(n));
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(checkedNumber(n[i], keyPath(key) + "[" + std::to_string(i) + "]", range));
  return v;
}

Eigen::Vector2d YamlReader::vector2(const std::string& key, const Range& range) const {
  const auto v = numbers(key, 2, range);
  return {v[0], v[1]};
}

Eigen::Vector3d YamlReader::vector3(const std::string& key, const Range& range) const {
  const auto v = numbers(key, 3, range);
  return {v[0], v[1], v[2]};
}

std::vector<std::string> YamlReader::texts(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n.IsSequence()) throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a list of names, got " + shown(n));
  std::vector<std::string> v;
  for (const auto& e : n) {
    if (!e.IsScalar() || e.Scalar().empty()) {
      throw ConfigError(locationOf(e, file_), "'" + keyPath(key) + "' must be a list of names, got " + shown(e) + " in it");
    }
    v.push_back(e.Scalar());
  }
  return v;
}

YamlReader YamlReader::map(const std::string& key, std::initializer_list<const char*> known) const {
  if (!has(key)) return YamlReader(YAML::Node(YAML::NodeType::Map), file_, keyPath(key), known);
  return YamlReader(node(key), file_, keyPath(key), known);
}

YamlReader YamlReader::openMap(const std::string& key) const {
  return YamlReader(node(key), file_, keyPath(key), AnyKeys{});
}

std::vector<std::string> YamlReader::keys() const {
  std::vector<std::string> k;
  for (const auto& kv : node_) k.push_back(kv.first.as<std::string>());
  return k;
}

std::vector<YamlReader> YamlReader::list(const std::string& key, std::initializer_list<const char*> known) const {
  std::vector<YamlReader> items;
  if (!has(key)) return items;
  const YAML::Node n = node(key);
  if (n.IsNull()) return items;
  if (!n.IsSequence()) throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a list, got " + shown(n));
  for (std::size_t i = 0; i < n.size(); ++i) items.emplace_back(n[i], file_, keyPath(key) + "[" + std::to_string(i) + "]", known);
  return items;
}

}  // namespace fovea
