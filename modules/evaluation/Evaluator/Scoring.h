// Error statistics and the true objects obstacle models are scored against (Evaluator.cpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "representations/evaluation/EvaluationMetrics.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/GroundTruth.h"

/// Sums of error samples, turned into population statistics on demand.
struct Accumulator {
  double sum = 0.0;
  double sumSquares = 0.0;
  std::uint64_t count = 0;

  void add(double v) {
    sum += v;
    sumSquares += v * v;
    ++count;
  }
  ErrorStatistics statistics() const {
    ErrorStatistics s;
    s.count = count;
    if (count == 0) return s;
    s.mean = sum / static_cast<double>(count);
    s.std = std::sqrt(std::max(0.0, sumSquares / static_cast<double>(count) - s.mean * s.mean));
    return s;
  }
};

struct TrueObject {
  std::string name;
  Eigen::Vector2d position;
  std::string kind = "robot";  ///< "robot", "pole" (obstacle and landmark poles) or "post"
  double radius = 0.1;         ///< m
  bool moving = false;         ///< a robot or obstacle that is not static
};

inline double percent(std::uint64_t part, std::uint64_t whole) {
  return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

/// Whether the ground at `cell` is hidden from a camera at `eye`, `eyeHeight` m up, by one of the
/// occluders (the rule in Evaluator.cpp's header).
inline bool occluded(const std::vector<GroundTruthObject>& occluders, const Eigen::Vector2d& eye, double eyeHeight,
                     const Eigen::Vector2d& cell) {
  const Eigen::Vector2d ray = cell - eye;
  const double length2 = ray.squaredNorm();
  for (const GroundTruthObject& o : occluders) {
    const Eigen::Vector2d toCentre = o.position - eye;
    if ((cell - o.position).squaredNorm() <= o.radius * o.radius) return true;
    if (length2 <= 0.0) continue;
    // Entry parameter t of the segment eye + t * ray into the circle.
    const double along = toCentre.dot(ray) / length2;
    const double distance2 = (toCentre - along * ray).squaredNorm();
    const double r2 = o.radius * o.radius;
    if (distance2 >= r2) continue;
    const double halfChord = std::sqrt((r2 - distance2) / length2);
    if (along + halfChord <= 0.0) continue;  // the circle lies behind the eye
    // Clamped at 0 when the eye stands inside the circle: blocked from the start.
    const double t = std::max(0.0, along - halfChord);
    if (t >= 1.0) continue;  // the circle begins beyond the cell
    if (eyeHeight * (1.0 - t) < o.height) return true;
  }
  return false;
}

/// The objects obstacle models are scored against: other robots, obstacle poles, goal posts and
/// landmark poles.
inline std::vector<TrueObject> trueObjects(const GroundTruth& truth, const FieldDimensions& field) {
  std::vector<TrueObject> objects;
  for (const GroundTruthObject& o : truth.robots)
    objects.push_back({o.name, o.position, "robot", o.radius, !o.isStatic});
  for (const GroundTruthObject& o : truth.obstacles)
    objects.push_back({o.name, o.position, "pole", o.radius, !o.isStatic});
  for (const FieldGoal& g : field.goals) {
    objects.push_back({"post", g.leftPost, "post", 0.5 * g.postDiameter, false});
    objects.push_back({"post", g.rightPost, "post", 0.5 * g.postDiameter, false});
  }
  for (const FieldPole& p : field.poles) objects.push_back({"pole", p.position, "pole", 0.5 * p.diameter, false});
  return objects;
}
