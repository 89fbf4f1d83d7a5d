#pragma once

#include <optional>

#include <Eigen/Core>

#include "fovea/math/CameraModel.h"
#include "fovea/math/Pose3.h"

namespace fovea {

/// Largest standard deviation, m, a projected ground point is given: beyond it (a tilt error
/// that could lift the ray over the horizon) the point says nothing useful, and a finite cap
/// keeps every covariance usable instead of infinite.
constexpr double kMaxGroundSigma = 10.0;

/// Where the ray through an image point meets the horizontal plane z = planeHeight, m, in the
/// frame the camera pose is given in (the robot frame for CameraMatrix::cameraInRobot). Empty at
/// or above that plane's horizon, when the camera is not above the plane, or for a non-finite input.
std::optional<Eigen::Vector2d> imageToGround(const CameraModel& camera, const Pose3& cameraInRobot,
                                             const Eigen::Vector2d& pixel, double planeHeight = 0.0);

/// Image point, px, of the point (ground.x, ground.y, height); empty behind the camera.
std::optional<Eigen::Vector2d> groundToImage(const CameraModel& camera, const Pose3& cameraInRobot,
                                             const Eigen::Vector2d& ground, double height = 0.0);

/// Covariance, m^2, of a point at `height` above the ground projected from the image, from the
/// camera's angular standard deviations (rad): radial sigma h / tan(atan(h/d) - sigmaTilt) - d and
/// lateral sigma tan(sigmaPan) d for the camera h above the point's plane and the point d from the
/// camera's foot, rotated to the bearing from that foot (REFERENCE "Camera projection and
/// uncertainty"). The radial term is the far side of the skewed error, so it is conservative
/// for distant points, where the linearisation ((h^2 + d^2) / h) sigmaTilt is too small. Each
/// sigma is capped at maxSigma and floored at 1 mm, so the result is finite and positive definite.
Eigen::Matrix2d groundPointCovariance(const Pose3& cameraInRobot, const Eigen::Vector2d& point, double sigmaTilt,
                                      double sigmaPan, double height = 0.0, double maxSigma = kMaxGroundSigma);

/// Apparent diameter, px, of a sphere of the given diameter, m, whose centre projects to `pixel`
/// and lies at `centreHeight` above the ground; 0 where the ray misses that plane.
double apparentDiameter(const CameraModel& camera, const Pose3& cameraInRobot, const Eigen::Vector2d& pixel,
                        double diameter, double centreHeight);

}  // namespace fovea
