#include "fovea/math/Gaussian2.h"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace fovea {

namespace {
// Smallest variance kept, m^2: (0.1 mm)^2, far below any sensor's resolution.
constexpr double kMinVariance = 1e-8;
// Variance standing for "no information", m^2: (1 km)^2, so a density update from it is negligible.
constexpr double kUninformativeVariance = 1e6;
}  // namespace

Gaussian2::Gaussian2(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance) : mean_(mean) {
  covariance_ = 0.5 * (covariance + covariance.transpose());
  if (!covariance_.allFinite()) covariance_ = Eigen::Matrix2d::Identity() * kUninformativeVariance;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance_);
  if (eigen.eigenvalues()(0) < kMinVariance) {
    covariance_ += Eigen::Matrix2d::Identity() * (kMinVariance - std::min(0.0, eigen.eigenvalues()(0)));
  }
  determinant_ = covariance_.determinant();
  information_ = covariance_.inverse();
}

double Gaussian2::squaredMahalanobis(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - mean_;
  return d.dot(information_ * d);
}

double Gaussian2::mahalanobis(const Eigen::Vector2d& p) const { return std::sqrt(squaredMahalanobis(p)); }

double Gaussian2::density(const Eigen::Vector2d& p) const {
  return std::exp(-0.5 * squaredMahalanobis(p)) / (2.0 * std::numbers::pi * std::sqrt(determinant_));
}

EllipseAxes Gaussian2::axes() const {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance_);
  EllipseAxes e;
  // Eigen sorts eigenvalues ascending.
  e.minor = std::sqrt(std::max(0.0, eigen.eigenvalues()(0)));
  e.major = std::sqrt(std::max(0.0, eigen.eigenvalues()(1)));
  e.majorAxis = eigen.eigenvectors().col(1);
  if (e.majorAxis.x() < 0 || (e.majorAxis.x() == 0 && e.majorAxis.y() < 0)) e.majorAxis = -e.majorAxis;
  e.minorAxis = {-e.majorAxis.y(), e.majorAxis.x()};
  e.angle = std::atan2(e.majorAxis.y(), e.majorAxis.x());
  return e;
}

Eigen::Matrix2d Gaussian2::covarianceFromAxes(double bearing, double radialSigma, double lateralSigma) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(bearing).toRotationMatrix();
  return r * Eigen::Vector2d(radialSigma * radialSigma, lateralSigma * lateralSigma).asDiagonal() * r.transpose();
}

}  // namespace fovea
