#include "fovea/YamlMap.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "fovea/Parameter.h"
#include "fovea/Text.h"

namespace fovea {

namespace {

/// The value as the codec reads a module parameter of type T, or nothing if it is not one.
template <class T>
std::optional<T> decoded(const YAML::Node& n) {
  try {
    return ParameterCodec<T>::parse(n);
  } catch (const ParameterError&) {
    return std::nullopt;
  }
}

}  // namespace

std::string Range::describe() const {
  std::string s = "a number";
  const bool hasMin = std::isfinite(min);
  const bool hasMax = std::isfinite(max);
  if (hasMin && hasMax) {
    s += std::string(" in ") + (minOpen ? "(" : "[") + formatNumber(min) + ", " + formatNumber(max) + "]";
  } else if (hasMin) {
    s += (minOpen ? " > " : " >= ") + formatNumber(min);
  } else if (hasMax) {
    s += " <= " + formatNumber(max);
  }
  if (unit[0] != '\0') s += std::string(" ") + unit;
  return s;
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path, const std::vector<std::string>& known)
    : YamlMap(node, std::move(file), std::move(path), AnyKeys{}) {
  for (const auto& kv : node_) {
    const auto key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw ConfigError(locationOf(kv.first, file_), "unknown key '" + keyPath(key) + "'" + didYouMean(key, known));
    }
  }
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path, AnyKeys)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ConfigError(locationOf(node_, file_),
                      (path_.empty() ? std::string("the file must be a YAML map") : "'" + path_ + "' must be a map") +
                          ", got " + describeYaml(node_));
  }
}

YamlMap YamlMap::file(const std::filesystem::path& file, const std::vector<std::string>& known) {
  return YamlMap(loadYamlFile(file), file.string(), "", known);
}

YAML::Node YamlMap::node(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n) throw ConfigError(where(), "missing key '" + keyPath(key) + "'");
  return n;
}

Location YamlMap::where(const std::string& key) const {
  const YAML::Node n = node_[key];
  return n ? locationOf(n, file_) : where();
}

double YamlMap::checkedNumber(const YAML::Node& n, const std::string& path, const Range& range) const {
  const auto v = decoded<double>(n);
  if (!v || !range.contains(*v)) {
    throw ConfigError(locationOf(n, file_), "'" + path + "' must be " + range.describe() + ", got " + describeYaml(n));
  }
  return *v;
}

double YamlMap::number(const std::string& key, const Range& range) const {
  return checkedNumber(node(key), keyPath(key), range);
}

double YamlMap::number(const std::string& key, const Range& range, double fallback) const {
  return has(key) ? number(key, range) : fallback;
}

int YamlMap::integer(const std::string& key, int min, int max) const {
  const YAML::Node n = node(key);
  const auto v = decoded<int>(n);
  if (!v || *v < min || *v > max) {
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a whole number in [" + std::to_string(min) +
                                                ", " + std::to_string(max) + "], got " + describeYaml(n));
  }
  return *v;
}

bool YamlMap::flag(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node(key);
  const auto v = decoded<bool>(n);
  if (!v)
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be true or false, got " + describeYaml(n));
  return *v;
}

std::string YamlMap::text(const std::string& key) const {
  const YAML::Node n = node(key);
  const auto v = decoded<std::string>(n);
  if (!v || v->empty()) {
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a non-empty text, got " + describeYaml(n));
  }
  return *v;
}

std::string YamlMap::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& choices) const {
  const std::string v = text(key);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    throw ConfigError(where(key), "'" + keyPath(key) + "' must be one of " + join(choices, ", ") + ", got '" + v + "'" +
                                      didYouMean(v, choices));
  }
  return v;
}

std::vector<double> YamlMap::numbers(const std::string& key, std::size_t count, const Range& range) const {
  const YAML::Node n = node(key);
  if (!n.IsSequence() || n.size() != count) {
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a list of " + std::to_string(count) +
                                                " numbers, got " + describeYaml(n));
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i)
    v.push_back(checkedNumber(n[i], keyPath(key) + "[" + std::to_string(i) + "]", range));
  return v;
}

Eigen::Vector2d YamlMap::vector2(const std::string& key, const Range& range) const {
  const auto v = numbers(key, 2, range);
  return {v[0], v[1]};
}

Eigen::Vector3d YamlMap::vector3(const std::string& key, const Range& range) const {
  const auto v = numbers(key, 3, range);
  return {v[0], v[1], v[2]};
}

std::vector<std::string> YamlMap::texts(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n.IsSequence()) {
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a list of names, got " + describeYaml(n));
  }
  std::vector<std::string> v;
  for (const auto& e : n) {
    const auto name = decoded<std::string>(e);
    if (!name || name->empty()) {
      throw ConfigError(locationOf(e, file_),
                        "'" + keyPath(key) + "' must be a list of names, got " + describeYaml(e) + " in it");
    }
    v.push_back(*name);
  }
  return v;
}

YamlMap YamlMap::map(const std::string& key, const std::vector<std::string>& known) const {
  if (!has(key)) return YamlMap(YAML::Node(YAML::NodeType::Map), file_, keyPath(key), known);
  return YamlMap(node(key), file_, keyPath(key), known);
}

YamlMap YamlMap::openMap(const std::string& key) const { return YamlMap(node(key), file_, keyPath(key), AnyKeys{}); }

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> k;
  for (const auto& kv : node_) k.push_back(kv.first.as<std::string>());
  return k;
}

std::vector<YamlMap> YamlMap::list(const std::string& key, const std::vector<std::string>& known) const {
  std::vector<YamlMap> items;
  if (!has(key)) return items;
  const YAML::Node n = node(key);
  if (n.IsNull()) return items;
  if (!n.IsSequence())
    throw ConfigError(locationOf(n, file_), "'" + keyPath(key) + "' must be a list, got " + describeYaml(n));
  for (std::size_t i = 0; i < n.size(); ++i)
    items.emplace_back(n[i], file_, keyPath(key) + "[" + std::to_string(i) + "]", known);
  return items;
}

}  // namespace fovea
