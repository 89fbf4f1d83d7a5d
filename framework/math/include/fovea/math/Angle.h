#pragma once

#include <cmath>
#include <numbers>

namespace fovea {

/// The angle wrapped into [-pi, pi), rad.
inline double normalizeAngle(double angle) {
  const double wrapped = std::remainder(angle, 2.0 * std::numbers::pi);
  return wrapped >= std::numbers::pi ? wrapped - 2.0 * std::numbers::pi : wrapped;
}

/// Shortest signed rotation from `from` to `to`, rad in [-pi, pi).
inline double angleDifference(double to, double from) { return normalizeAngle(to - from); }

constexpr double degToRad(double degrees) { return degrees * std::numbers::pi / 180.0; }
constexpr double radToDeg(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace fovea
