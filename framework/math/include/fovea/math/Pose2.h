#pragma once

#include <Eigen/Core>
#include <cereal/cereal.hpp>

namespace fovea {

/// A rigid motion in the plane: rotate by theta, then translate by (x, y). As a pose it maps
/// points from the posed (child) frame into the reference (parent) frame.
struct Pose2 {
  double x = 0.0;      ///< m
  double y = 0.0;      ///< m
  double theta = 0.0;  ///< rad, anticlockwise from the parent's x axis

  Pose2() = default;
  Pose2(double x_, double y_, double theta_) : x(x_), y(y_), theta(theta_) {}
  Pose2(const Eigen::Vector2d& translation, double theta_) : x(translation.x()), y(translation.y()), theta(theta_) {}

  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Matrix2d rotation() const;

  /// this * other: first other, then this (other is expressed in this pose's frame). The
  /// heading is normalised to [-pi, pi).
  Pose2 operator*(const Pose2& other) const;
  /// Maps a point from this pose's frame into the parent frame, m.
  Eigen::Vector2d operator*(const Eigen::Vector2d& point) const;
  Pose2 inverse() const;
  /// The homogeneous 3x3 matrix, for code that chains transforms with Eigen.
  Eigen::Matrix3d matrix() const;

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(x), CEREAL_NVP(y), CEREAL_NVP(theta));
  }
};

}  // namespace fovea
