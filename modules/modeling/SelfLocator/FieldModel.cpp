#include "FieldModel.h"

#include <cmath>

namespace self_locator {

FieldModel buildFieldModel(const FieldDimensions& field) {
  FieldModel m;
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
      ModelIntersection x;
      x.position = a.from + s * da;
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
      } else {
        x.type = LineIntersection::Type::X;
        x.orientation = std::atan2(da.y(), da.x());
      }
      m.intersections.push_back(x);
    }
  }
  return m;
}

bool halvesLookAlike(const FieldDimensions& field) {
  if (!field.poles.empty()) return false;
  for (const FieldGoal& g : field.goals)
    if (g.colour != field.goals.front().colour) return false;
  return true;
}

}  // namespace self_locator
