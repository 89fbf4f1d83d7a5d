#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "representations/perception/LinePercept.h"
#include "representations/platform/FieldDimensions.h"

// The field's static markings as localization uses them, derived from FieldDimensions alone (its
// lines, marks and centre circle diameter), so that any field file works. Not a representation
// (nothing provides it): a helper beside FieldDimensions, so that modules that may not depend on
// each other (SelfLocator's line sensor model, EntropyMapProvider's localization targets) derive
// the same features in the same way.

/// A meeting of two field lines at a right angle, in LinePerceptor's terms.
struct FieldIntersection {
  LineIntersection::Type type = LineIntersection::Type::L;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame
  /// rad, field frame: L the bisector into the opening, T the stem away from the bar, X one line.
  double orientation = 0.0;
  int first = 0;   ///< index into FieldFeatures::lines (for T: the bar)
  int second = 0;  ///< index into FieldFeatures::lines (for T: the stem)
};

/// The field's lines, their intersections, the centre circle and the marks.
struct FieldFeatures {
  std::vector<FieldLine> lines;  ///< the field file's straight lines, in its order
  std::vector<FieldIntersection> intersections;
  Eigen::Vector2d circleCentre = Eigen::Vector2d::Zero();  ///< m, field frame (the centre mark)
  double circleRadius = 0.0;                               ///< m, to the line centre; 0: no circle
  int halfwayLine = -1;                ///< index into `lines` of the line through the circle's centre, -1: none
  std::vector<Eigen::Vector2d> marks;  ///< m, field frame: centre and penalty marks

  bool hasCircle() const { return circleRadius > 0.0; }
};

/// Lines and marks as the field file gives them; intersections where two lines meet at about a
/// right angle (within about 11 deg) within a line width: L at an end of both, T at an end of one,
/// X at an end of none.
inline FieldFeatures fieldFeatures(const FieldDimensions& field) {
  FieldFeatures m;
  m.lines = field.lines;
  for (const FieldMark& mark : field.marks) m.marks.push_back(mark.position);
  m.circleRadius = 0.5 * field.centreCircleDiameter;
  const double tolerance = std::max(field.lineWidth, 1e-3);
  for (std::size_t i = 0; i < m.lines.size(); ++i) {
    const FieldLine& l = m.lines[i];
    const Eigen::Vector2d d = l.to - l.from;
    if (d.norm() > tolerance && std::abs(d.normalized().dot(m.circleCentre - l.from)) < d.norm() + tolerance) {
      const Eigen::Vector2d n(-d.y() / d.norm(), d.x() / d.norm());
      if (std::abs(n.dot(m.circleCentre - l.from)) < tolerance && m.halfwayLine < 0)
        m.halfwayLine = static_cast<int>(i);
    }
  }
  for (std::size_t i = 0; i < m.lines.size(); ++i) {
    for (std::size_t j = i + 1; j < m.lines.size(); ++j) {
      const FieldLine& a = m.lines[i];
      const FieldLine& b = m.lines[j];
      const double la = (a.to - a.from).norm();
      const double lb = (b.to - b.from).norm();
      if (la < tolerance || lb < tolerance) continue;
      const Eigen::Vector2d da = (a.to - a.from) / la;
      const Eigen::Vector2d db = (b.to - b.from) / lb;
      const double cross = da.x() * db.y() - da.y() * db.x();
      if (std::abs(cross) < 0.98) continue;  // only right angles (within about 11 deg)
      // a.from + s da = b.from + t db
      const Eigen::Vector2d w = b.from - a.from;
      const double s = (w.x() * db.y() - w.y() * db.x()) / cross;
      const double t = (w.x() * da.y() - w.y() * da.x()) / cross;
      if (s < -tolerance || s > la + tolerance || t < -tolerance || t > lb + tolerance) continue;
      const bool endA = s < tolerance || s > la - tolerance;
      const bool endB = t < tolerance || t > lb - tolerance;
      FieldIntersection x;
      x.position = a.from + s * da;
      x.first = static_cast<int>(i);
      x.second = static_cast<int>(j);
      // The arm of a line that leaves the meeting point (for a line ending there: towards its other end).
      const Eigen::Vector2d armA = s < tolerance ? da : -da;
      const Eigen::Vector2d armB = t < tolerance ? db : -db;
      if (endA && endB) {
        x.type = LineIntersection::Type::L;
        const Eigen::Vector2d bisector = armA + armB;
        x.orientation = std::atan2(bisector.y(), bisector.x());
      } else if (endA || endB) {
        x.type = LineIntersection::Type::T;
        const Eigen::Vector2d stem = endA ? armA : armB;
        x.orientation = std::atan2(stem.y(), stem.x());
        if (endA) std::swap(x.first, x.second);
      } else {
        x.type = LineIntersection::Type::X;
        x.orientation = std::atan2(da.y(), da.x());
      }
      m.intersections.push_back(x);
    }
  }
  return m;
}

/// A field whose two halves look alike: every goal the same colour and no poles to tell them apart.
inline bool halvesLookAlike(const FieldDimensions& field) {
  if (!field.poles.empty()) return false;
  for (const FieldGoal& g : field.goals)
    if (g.colour != field.goals.front().colour) return false;
  return true;
}
