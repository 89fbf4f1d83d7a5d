#include "fovea/math/Pose2.h"

#include <cmath>

#include <Eigen/Geometry>

#include "fovea/math/Angle.h"

namespace fovea {

Eigen::Matrix2d Pose2::rotation() const { return Eigen::Rotation2Dd(theta).toRotationMatrix(); }

Pose2 Pose2::operator*(const Pose2& other) const {
  return {translation() + rotation() * other.translation(), normalizeAngle(theta + other.theta)};
}

Eigen::Vector2d Pose2::operator*(const Eigen::Vector2d& point) const { return rotation() * point + translation(); }

Pose2 Pose2::inverse() const {
  const Eigen::Matrix2d inv = rotation().transpose();
  return {-(inv * translation()), normalizeAngle(-theta)};
}

Eigen::Matrix3d Pose2::matrix() const {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m.topLeftCorner<2, 2>() = rotation();
  m.topRightCorner<2, 1>() = translation();
  return m;
}

}  // namespace fovea
