#pragma once

#include <Eigen/Core>
#include <cereal/cereal.hpp>

#include "fovea/math/Serialization.h"

namespace fovea {

/// A rigid motion in space: rotate, then translate. As a pose it maps points from the posed
/// (child) frame into the reference (parent) frame.
struct Pose3 {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< m

  Pose3() = default;
  Pose3(const Eigen::Matrix3d& rotation_, const Eigen::Vector3d& translation_)
      : rotation(rotation_), translation(translation_) {}

  Pose3 operator*(const Pose3& other) const { return {rotation * other.rotation, rotation * other.translation + translation}; }
  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const { return rotation * point + translation; }
  Pose3 inverse() const {
    const Eigen::Matrix3d inv = rotation.transpose();
    return {inv, -(inv * translation)};
  }
  Pose3 translated(const Eigen::Vector3d& offsetInThisFrame) const {
    return {rotation, translation + rotation * offsetInThisFrame};
  }
  Pose3 rotated(const Eigen::Matrix3d& rotationInThisFrame) const { return {rotation * rotationInThisFrame, translation}; }

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(rotation), CEREAL_NVP(translation));
  }
};

}  // namespace fovea
