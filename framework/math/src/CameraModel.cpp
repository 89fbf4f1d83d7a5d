#include "fovea/math/CameraModel.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fovea {

std::optional<double> HorizonLine::rowAt(double u) const {
  if (std::abs(b) < 1e-12) return std::nullopt;
  return -(a * u + c) / b;
}

CameraModel::CameraModel(int width, int height, double horizontalFov)
    : width_(width), height_(height), horizontalFov_(horizontalFov) {
  if (width <= 0 || height <= 0 || !(horizontalFov > 0.0 && horizontalFov < 3.1)) {
    throw std::invalid_argument("camera needs a positive resolution and a field of view in (0, 3.1) rad");
  }
  f_ = 0.5 * width / std::tan(0.5 * horizontalFov);
  cx_ = 0.5 * width;
  cy_ = 0.5 * height;
  verticalFov_ = 2.0 * std::atan(0.5 * height / f_);
}

Eigen::Vector3d CameraModel::pixelToRay(const Eigen::Vector2d& p) const {
  return {1.0, (cx_ - p.x()) / f_, (cy_ - p.y()) / f_};
}

std::optional<Eigen::Vector2d> CameraModel::rayToPixel(const Eigen::Vector3d& c) const {
  if (c.x() <= 1e-9) return std::nullopt;
  return Eigen::Vector2d(cx_ - f_ * c.y() / c.x(), cy_ - f_ * c.z() / c.x());
}

std::optional<Eigen::Vector2d> CameraModel::project(const Pose3& cameraInWorld, const Eigen::Vector3d& point) const {
  return rayToPixel(cameraInWorld.rotation.transpose() * (point - cameraInWorld.translation));
}

bool CameraModel::inImage(const Eigen::Vector2d& p) const {
  return p.x() >= 0.0 && p.y() >= 0.0 && p.x() < width_ && p.y() < height_;
}

std::optional<Eigen::Vector2d> CameraModel::groundPoint(const Pose3& cameraInWorld, const Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d ray = cameraInWorld.rotation * pixelToRay(pixel);
  if (ray.z() >= 0.0) return std::nullopt;
  const Eigen::Vector3d& t = cameraInWorld.translation;
  return (t - (t.z() / ray.z()) * ray).head<2>();
}

HorizonLine CameraModel::horizon(const Pose3& cameraInWorld) const {
  // ray_z = r20 + r21 (cx - u) / f + r22 (cy - v) / f, linear in (u, v).
  const Eigen::Matrix3d& r = cameraInWorld.rotation;
  return {-r(2, 1) / f_, -r(2, 2) / f_, r(2, 0) + r(2, 1) * cx_ / f_ + r(2, 2) * cy_ / f_};
}

std::vector<Eigen::Vector2d> CameraModel::fieldOfViewPolygon(const Pose3& cameraInWorld, double maxDistance,
                                                             int samplesPerEdge) const {
  const Eigen::Vector2d foot = cameraInWorld.translation.head<2>();
  // Image border counter-clockwise as seen on the ground: top-left, bottom-left, bottom-right, top-right.
  const Eigen::Vector2d corners[4] = {{0.0, 0.0}, {0.0, double(height_)}, {double(width_), double(height_)}, {double(width_), 0.0}};

  bool allCornersInRange = true;
  std::vector<Eigen::Vector2d> cornerPoints;
  for (const auto& c : corners) {
    const auto g = groundPoint(cameraInWorld, c);
    if (!g || (*g - foot).norm() > maxDistance) {
      allCornersInRange = false;
      break;
    }
    cornerPoints.push_back(*g);
  }
  // A projective map keeps straight lines straight, so the four corners are the exact footprint.
  if (allCornersInRange) return cornerPoints;

  std::vector<Eigen::Vector2d> polygon;
  bool anyGround = false;
  const int n = std::max(1, samplesPerEdge);
  for (int edge = 0; edge < 4; ++edge) {
    const Eigen::Vector2d& from = corners[edge];
    const Eigen::Vector2d& to = corners[(edge + 1) % 4];
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d pixel = from + (to - from) * (double(i) / n);
      const Eigen::Vector3d ray = cameraInWorld.rotation * pixelToRay(pixel);
      const auto g = groundPoint(cameraInWorld, pixel);
      if (g) anyGround = true;
      if (g && (*g - foot).norm() <= maxDistance) {
        polygon.push_back(*g);
        continue;
      }
      const Eigen::Vector2d horizontal = ray.head<2>();
      if (horizontal.norm() < 1e-12) continue;
      polygon.push_back(foot + horizontal.normalized() * maxDistance);
    }
  }
  if (!anyGround) return {};
  return polygon;
}

GroundSigma CameraModel::groundSigma(double h, double d, double sigmaTilt, double sigmaPan) {
  const double depression = std::atan2(h, d) - sigmaTilt;
  const double radial = depression <= 0.0 ? std::numeric_limits<double>::infinity() : h / std::tan(depression) - d;
  return {radial, std::tan(sigmaPan) * d};
}

}  // namespace fovea
