#pragma once

#include <Eigen/Core>

namespace fovea {

/// Principal axes of a 2D covariance: the 1-sigma ellipse.
struct EllipseAxes {
  double major = 0.0;     ///< standard deviation along the major axis (sqrt of the larger eigenvalue)
  double minor = 0.0;     ///< standard deviation along the minor axis
  double angle = 0.0;     ///< rad, direction of the major axis from the x axis, in (-pi/2, pi/2]
  Eigen::Vector2d majorAxis = Eigen::Vector2d::UnitX();  ///< unit eigenvector of the larger eigenvalue
  Eigen::Vector2d minorAxis = Eigen::Vector2d::UnitY();  ///< unit eigenvector of the smaller eigenvalue
};

/// A 2D normal distribution. The covariance must be symmetric positive definite; inputs that
/// are not (a zero covariance from a degenerate fit) are regularised by a tiny diagonal so that
/// distances stay finite instead of poisoning a map with NaN; a non-finite covariance is
/// replaced by an uninformative one ((1 km)^2), whose density is negligible everywhere.
class Gaussian2 {
 public:
  Gaussian2() = default;
  Gaussian2(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance);

  const Eigen::Vector2d& mean() const { return mean_; }
  const Eigen::Matrix2d& covariance() const { return covariance_; }

  /// (p - mean)^T Sigma^-1 (p - mean), dimensionless.
  double squaredMahalanobis(const Eigen::Vector2d& p) const;
  double mahalanobis(const Eigen::Vector2d& p) const;
  /// Probability density at p, 1/m^2.
  double density(const Eigen::Vector2d& p) const;
  EllipseAxes axes() const;

  /// The covariance with the given radial and lateral standard
  /// deviations, m, seen along `bearing`, rad (rotates diag(radial^2, lateral^2)).
  static Eigen::Matrix2d covarianceFromAxes(double bearing, double radialSigma, double lateralSigma);

 private:
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d information_ = Eigen::Matrix2d::Identity();
  double determinant_ = 1.0;
};

}  // namespace fovea
