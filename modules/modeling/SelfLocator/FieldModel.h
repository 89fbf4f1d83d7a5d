#pragma once

#include <Eigen/Core>
#include <vector>

#include "representations/perception/LinePercept.h"
#include "representations/platform/FieldDimensions.h"

namespace self_locator {

/// A meeting of two field lines at a right angle, as LinePerceptor reports it.
struct ModelIntersection {
  LineIntersection::Type type = LineIntersection::Type::L;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame
  /// rad, field frame: L the bisector into the opening, T the stem away from the bar, X one line.
  double orientation = 0.0;
};

/// The field's markings as the line sensor model needs them, all derived from FieldDimensions
/// (its lines, marks and centre circle diameter), so that any field file works.
struct FieldModel {
  std::vector<FieldLine> lines;
  std::vector<ModelIntersection> intersections;
  Eigen::Vector2d circleCentre = Eigen::Vector2d::Zero();  ///< m, field frame (the centre mark)
  double circleRadius = 0.0;                               ///< m, to the line centre; 0: no circle
  int halfwayLine = -1;                ///< index into `lines` of the line through the circle's centre, -1: none
  std::vector<Eigen::Vector2d> marks;  ///< m, field frame: centre and penalty marks
};

/// Lines and marks as the field file gives them; intersections where two lines meet at about a
/// right angle within a line width: L at an end of both, T at an end of one, X at an end of none.
FieldModel buildFieldModel(const FieldDimensions& field);

/// A field whose two halves look alike: every goal the same colour and no poles to tell them apart.
bool halvesLookAlike(const FieldDimensions& field);

}  // namespace self_locator
