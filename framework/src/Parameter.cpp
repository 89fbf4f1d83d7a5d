#include "fovea/Parameter.h"

#include <charconv>
#include <cmath>

namespace fovea {

std::string describeYaml(const YAML::Node& n) {
  if (!n || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  return "a map";
}

std::string formatNumber(double v) {
  // Shortest text that reads back to the same double.
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

void ParameterSpec::checkRange(double x) const {
  if ((min && x < *min) || (max && x > *max)) {
    throw ParameterError("value " + formatNumber(x) + " is out of range [" + formatNumber(min.value_or(-1e300)) + ", " +
                         formatNumber(max.value_or(1e300)) + "]");
  }
}

std::string toYamlText(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

namespace {
void requireScalar(const YAML::Node& n, const char* type) {
  if (!n.IsScalar()) throw ParameterError(std::string("expects ") + type + ", got " + describeYaml(n));
}
}  // namespace

bool ParameterCodec<bool>::parse(const YAML::Node& n) {
  requireScalar(n, "true or false");
  bool v = false;
  if (!YAML::convert<bool>::decode(n, v)) throw ParameterError("expects true or false, got " + describeYaml(n));
  return v;
}

int ParameterCodec<int>::parse(const YAML::Node& n) {
  requireScalar(n, "an integer");
  int v = 0;
  if (!YAML::convert<int>::decode(n, v)) throw ParameterError("expects an integer, got " + describeYaml(n));
  return v;
}

double ParameterCodec<double>::parse(const YAML::Node& n) {
  requireScalar(n, "a number");
  double v = 0;
  if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    throw ParameterError("expects a finite number, got " + describeYaml(n));
  }
  return v;
}

std::string ParameterCodec<std::string>::parse(const YAML::Node& n) {
  requireScalar(n, "a string");
  return n.Scalar();
}

}  // namespace fovea
