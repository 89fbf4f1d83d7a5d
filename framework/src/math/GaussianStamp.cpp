#include "fovea/math/GaussianStamp.h"

#include <numbers>

#include <Eigen/LU>

namespace fovea {

GaussianStamp::GaussianStamp(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, double sigmas)
    : mean_(mean), covariance_(0.5 * (covariance + covariance.transpose())), sigmas_(sigmas) {
  const double determinant = covariance_.determinant();
  valid_ = mean_.allFinite() && covariance_.allFinite() && std::isfinite(sigmas) && sigmas > 0.0 &&
           covariance_(0, 0) > 0.0 && determinant > 0.0;
  if (!valid_) return;
  information_ = covariance_.inverse();
  normalisation_ = 1.0 / (2.0 * std::numbers::pi * std::sqrt(determinant));
}

}  // namespace fovea
