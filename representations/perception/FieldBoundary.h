#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cereal/types/vector.hpp>
#include <vector>

#include "fovea/Representation.h"
#include "fovea/math/Serialization.h"

/// Where the field ends in one camera image (FieldBoundaryProvider): a polyline of image points
/// (column, row) from the image's left edge to its right edge, convex as the image of a convex
/// carpet is. Everything above it lies beyond the carpet (walls, floor, people) and is ignored by
/// the ball, goal post and line perceptors.
struct FieldBoundary {
  double time = 0.0;  ///< s, CameraImage timestamp of the image
  /// False if the image showed too little carpet to place a boundary; then `points` is empty and
  /// rowAt() is the image height: no part of the image counts as field.
  bool valid = false;
  int imageHeight = 480;  ///< px, rows of the image, what rowAt() says without a boundary
  /// px, (column, row) vertices left to right; the first lies at column 0, the last at the image
  /// width. Rows may be negative when the field reaches above the image's top.
  std::vector<Eigen::Vector2d> points;

  /// px, row of the boundary at column u (linear between the vertices, constant beyond them).
  double rowAt(double u) const {
    if (points.empty()) return imageHeight;
    if (u <= points.front().x()) return points.front().y();
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (u <= points[i].x()) {
        const Eigen::Vector2d& a = points[i - 1];
        const Eigen::Vector2d& b = points[i];
        const double span = b.x() - a.x();
        return span > 0.0 ? a.y() + (b.y() - a.y()) * (u - a.x()) / span : std::min(a.y(), b.y());
      }
    }
    return points.back().y();
  }
  /// True if image point (u, v), px, lies on the field side of the boundary, allowing `margin` px
  /// above it (an object standing at the carpet's far edge rises above the boundary).
  bool onField(double u, double v, double margin = 0.0) const { return valid && v >= rowAt(u) - margin; }

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(time), CEREAL_NVP(valid), CEREAL_NVP(imageHeight), CEREAL_NVP(points));
  }
};
FOVEA_REPRESENTATION(FieldBoundary, 1);
