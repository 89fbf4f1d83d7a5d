#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fovea {

/// Right-handed rotations about the frame axes (x forward, y left, z up). A positive rotation
/// about y turns x towards -z, i.e. pitches the nose down.
inline Eigen::Matrix3d rotationX(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
inline Eigen::Matrix3d rotationY(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
inline Eigen::Matrix3d rotationZ(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

/// Rz(yaw) * Ry(pitch) * Rx(roll), rad: the usual aircraft order, yaw applied last.
inline Eigen::Matrix3d rotationFromRollPitchYaw(double roll, double pitch, double yaw) {
  return rotationZ(yaw) * rotationY(pitch) * rotationX(roll);
}

/// (roll, pitch, yaw) in rad with R = Rz(yaw) Ry(pitch) Rx(roll); pitch in [-pi/2, pi/2].
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& rotation);

}  // namespace fovea
