#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace fovea {

/// Thrown by a parameter's parser; the pipeline prefixes the YAML location.
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// How one C++ parameter type reads from YAML, prints, and exposes numbers for range checks.
template <class V>
struct ParameterCodec;

template <>
struct ParameterCodec<bool> {
  static constexpr const char* kType = "bool";
  static bool parse(const YAML::Node& n);
};
template <>
struct ParameterCodec<int> {
  static constexpr const char* kType = "int";
  static int parse(const YAML::Node& n);
};
template <>
struct ParameterCodec<double> {
  static constexpr const char* kType = "double";
  static double parse(const YAML::Node& n);
};
template <>
struct ParameterCodec<std::string> {
  static constexpr const char* kType = "string";
  static std::string parse(const YAML::Node& n);
};
template <class E>
struct ParameterCodec<std::vector<E>> {
  static inline const std::string kType = std::string("list<") + ParameterCodec<E>::kType + ">";
  static std::vector<E> parse(const YAML::Node& n) {
    if (!n.IsSequence()) throw ParameterError("expects a list, got " + describe(n));
    std::vector<E> out;
    for (const auto& e : n) out.push_back(ParameterCodec<E>::parse(e));
    return out;
  }
  static std::string describe(const YAML::Node& n);
};
template <class E>
struct ParameterCodec<std::map<std::string, E>> {
  static inline const std::string kType = std::string("map<string,") + ParameterCodec<E>::kType + ">";
  static std::map<std::string, E> parse(const YAML::Node& n) {
    if (!n.IsMap()) throw ParameterError("expects a map, got " + ParameterCodec<std::vector<E>>::describe(n));
    std::map<std::string, E> out;
    for (const auto& kv : n) out[kv.first.as<std::string>()] = ParameterCodec<E>::parse(kv.second);
    return out;
  }
};

/// A short rendering of a YAML value for error messages.
std::string describeYaml(const YAML::Node& n);

template <class E>
std::string ParameterCodec<std::vector<E>>::describe(const YAML::Node& n) {
  return describeYaml(n);
}

/// Numbers inside a parameter value, for range checks (every element of a list or map).
inline void collectNumbers(double v, std::vector<double>& out) { out.push_back(v); }
inline void collectNumbers(int v, std::vector<double>& out) { out.push_back(v); }
inline void collectNumbers(bool, std::vector<double>&) {}
inline void collectNumbers(const std::string&, std::vector<double>&) {}
template <class E>
void collectNumbers(const std::vector<E>& v, std::vector<double>& out) {
  for (const auto& e : v) collectNumbers(e, out);
}
template <class E>
void collectNumbers(const std::map<std::string, E>& v, std::vector<double>& out) {
  for (const auto& [k, e] : v) collectNumbers(e, out);
}

struct ParameterSpec;
template <class P, class V>
ParameterSpec makeParameterSpec(std::string name, V P::*member, std::string doc);

/// Static description of one module parameter: what `fovea modules` lists and how YAML is applied.
struct ParameterSpec {
  std::string name;
  std::string type;          ///< "double", "int", "bool", "string", "list<...>", "map<string,...>"
  std::string defaultValue;  ///< the default, as YAML flow text
  std::string doc;
  std::string unit;  ///< SI unit, empty if dimensionless
  std::optional<double> min;
  std::optional<double> max;
  /// For list<string> parameters: the current names (used for inputs named by a parameter).
  std::function<std::vector<std::string>(const void* parameters)> strings;

  /// Parses `node` into the parameter inside the module's parameter struct. Throws
  /// ParameterError if it does not parse or a number in it lies outside [min, max] (the range as
  /// it is now, whether set before or after the spec was made); the struct is then unchanged.
  void apply(void* parameters, const YAML::Node& node) const {
    store_(parameters, node, [this](double x) { checkRange(x); });
  }

  ParameterSpec& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  ParameterSpec& withUnit(std::string u) {
    unit = std::move(u);
    return *this;
  }

 private:
  template <class P, class V>
  friend ParameterSpec makeParameterSpec(std::string name, V P::*member, std::string doc);

  void checkRange(double x) const;

  /// Parses the node, passes every number in the value to `check`, then stores the value.
  std::function<void(void* parameters, const YAML::Node& node, const std::function<void(double)>& check)> store_;
};

std::string formatNumber(double v);
std::string toYamlText(const YAML::Node& n);

template <class V>
YAML::Node toYaml(const V& v) {
  if constexpr (std::is_same_v<V, bool> || std::is_same_v<V, int> || std::is_same_v<V, std::string>) {
    return YAML::Node(v);
  } else if constexpr (std::is_same_v<V, double>) {
    return YAML::Node(formatNumber(v));
  } else if constexpr (requires { typename V::key_type; }) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& [k, e] : v) n[k] = toYaml(e);
    return n;
  } else {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& e : v) n.push_back(toYaml(e));
    return n;
  }
}

template <class P, class V>
ParameterSpec makeParameterSpec(std::string name, V P::*member, std::string doc) {
  ParameterSpec spec;
  spec.name = std::move(name);
  spec.type = ParameterCodec<V>::kType;
  spec.defaultValue = toYamlText(toYaml(P{}.*member));
  spec.doc = std::move(doc);
  spec.store_ = [member](void* parameters, const YAML::Node& node, const std::function<void(double)>& check) {
    V value = ParameterCodec<V>::parse(node);
    std::vector<double> numbers;
    collectNumbers(value, numbers);
    for (double x : numbers) check(x);
    static_cast<P*>(parameters)->*member = std::move(value);
  };
  if constexpr (std::is_same_v<V, std::vector<std::string>>) {
    spec.strings = [member](const void* parameters) { return static_cast<const P*>(parameters)->*member; };
  }
  return spec;
}

}  // namespace fovea
