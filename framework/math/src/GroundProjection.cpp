#include "fovea/math/GroundProjection.h"

#include <algorithm>
#include <cmath>

#include "fovea/math/Gaussian2.h"

namespace fovea {

namespace {

constexpr double kMinGroundSigma = 0.001;  // m

bool finite(const Pose3& p) { return p.rotation.allFinite() && p.translation.allFinite(); }

}  // namespace

std::optional<Eigen::Vector2d> imageToGround(const CameraModel& camera, const Pose3& cameraInRobot,
                                             const Eigen::Vector2d& pixel, double planeHeight) {
  if (!pixel.allFinite() || !finite(cameraInRobot) || !std::isfinite(planeHeight)) return std::nullopt;
  if (cameraInRobot.translation.z() <= planeHeight) return std::nullopt;
  Pose3 lowered = cameraInRobot;
  lowered.translation.z() -= planeHeight;
  return camera.groundPoint(lowered, pixel);
}

std::optional<Eigen::Vector2d> groundToImage(const CameraModel& camera, const Pose3& cameraInRobot,
                                             const Eigen::Vector2d& ground, double height) {
  if (!ground.allFinite() || !finite(cameraInRobot) || !std::isfinite(height)) return std::nullopt;
  return camera.project(cameraInRobot, Eigen::Vector3d(ground.x(), ground.y(), height));
}

Eigen::Matrix2d groundPointCovariance(const Pose3& cameraInRobot, const Eigen::Vector2d& point, double sigmaTilt,
                                      double sigmaPan, double height, double maxSigma) {
  const double cap = std::isfinite(maxSigma) && maxSigma > kMinGroundSigma ? maxSigma : kMaxGroundSigma;
  const Eigen::Vector2d offset = point - cameraInRobot.translation.head<2>();
  const double h = cameraInRobot.translation.z() - height;
  if (!offset.allFinite() || !std::isfinite(h) || h <= 0.0 || !std::isfinite(sigmaTilt) || !std::isfinite(sigmaPan)) {
    return Eigen::Matrix2d::Identity() * cap * cap;
  }
  const double d = offset.norm();
  const GroundSigma s = CameraModel::groundSigma(h, d, std::abs(sigmaTilt), std::abs(sigmaPan));
  auto clampSigma = [cap](double sigma) { return std::isfinite(sigma) ? std::clamp(sigma, kMinGroundSigma, cap) : cap; };
  const double bearing = d > 1e-9 ? std::atan2(offset.y(), offset.x()) : 0.0;
  return Gaussian2::covarianceFromAxes(bearing, clampSigma(s.radial), clampSigma(s.lateral));
}

double apparentDiameter(const CameraModel& camera, const Pose3& cameraInRobot, const Eigen::Vector2d& pixel,
                        double diameter, double centreHeight) {
  const auto ground = imageToGround(camera, cameraInRobot, pixel, centreHeight);
  if (!ground) return 0.0;
  const Eigen::Vector3d centre(ground->x(), ground->y(), centreHeight);
  const double range = (centre - cameraInRobot.translation).norm();
  return range > 1e-9 ? camera.focalLength() * diameter / range : 0.0;
}

}  // namespace fovea
