#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "fovea/math/Grid.h"

namespace fovea {

/// A 2D Gaussian laid onto a grid: the cells whose centres lie within `sigmas` Mahalanobis
/// distance of the mean, each with the Gaussian's weight and probability mass there.
///
/// The cell containing the mean is always visited, even when the Gaussian is so narrow that no
/// centre lies inside its ellipse, so that a precise observation is never lost between centres.
class GaussianStamp {
 public:
  /// `covariance` (m^2) is symmetrised; a covariance that is not finite and positive definite
  /// makes an invalid stamp, which visits nothing.
  GaussianStamp(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, double sigmas);

  bool valid() const { return valid_; }
  const Eigen::Vector2d& mean() const { return mean_; }
  double sigmas() const { return sigmas_; }

  double squaredMahalanobis(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - mean_;
    return d.dot(information_ * d);
  }
  /// exp(-d^2 / 2) for the Mahalanobis distance d: 1 at the mean, dimensionless.
  double weight(const Eigen::Vector2d& p) const { return std::exp(-0.5 * squaredMahalanobis(p)); }
  /// Probability density, 1/m^2.
  double density(const Eigen::Vector2d& p) const { return normalisation_ * weight(p); }

  /// Calls `visit(column, row, weight, mass)` for every covered cell inside the grid, row by row:
  /// `weight` as weight() at the cell centre, `mass` the probability that a sample falls into
  /// the cell (midpoint rule: density at the centre times the cell area). Costs the covered cells.
  template <class Visitor>
  void visit(const GridGeometry& grid, Visitor&& visit) const;

 private:
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d information_ = Eigen::Matrix2d::Identity();
  double normalisation_ = 0.0;  ///< 1 / (2 pi sqrt(det covariance)), 1/m^2
  double sigmas_ = 3.0;
  bool valid_ = false;
};

template <class Visitor>
void GaussianStamp::visit(const GridGeometry& grid, Visitor&& visit) const {
  if (!valid_ || grid.cellCount() == 0) return;
  const double cell = grid.cellSize();
  const double area = cell * cell;
  const CellIndex meanCell = grid.cellOf(mean_);
  bool meanVisited = !grid.contains(meanCell);
  // Index bounds are clamped in floating point first: a far-away mean must not overflow an int.
  auto firstIndex = [](double v) { return static_cast<int>(std::clamp(std::ceil(v), -1.0, 1e9)); };
  auto lastIndex = [](double v) { return static_cast<int>(std::clamp(std::floor(v), -1.0, 1e9)); };
  // Rows whose centres lie within the ellipse's vertical extent, sigmas * sqrt(cov_yy).
  const double halfHeight = sigmas_ * std::sqrt(covariance_(1, 1));
  const Eigen::Vector2d& o = grid.origin();
  const int rowFirst = std::max(0, firstIndex((mean_.y() - halfHeight - o.y()) / cell - 0.5));
  const int rowLast = std::min(grid.rows() - 1, lastIndex((mean_.y() + halfHeight - o.y()) / cell - 0.5));
  const double a = information_(0, 0);
  const double b = information_(0, 1);
  const double c = information_(1, 1);
  const double k2 = sigmas_ * sigmas_;
  const double ratioStep = std::exp(-a * cell * cell);
  for (int row = rowFirst; row <= rowLast; ++row) {
    // Within the row, d^2(dx) = a dx^2 + 2 b dx dy + c dy^2 <= k^2 is an interval of dx.
    const double dy = o.y() + (row + 0.5) * cell - mean_.y();
    const double discriminant = b * b * dy * dy - a * (c * dy * dy - k2);
    if (discriminant < 0.0) continue;
    const double root = std::sqrt(discriminant);
    const double xLow = mean_.x() + (-b * dy - root) / a;
    const double xHigh = mean_.x() + (-b * dy + root) / a;
    const int colFirst = std::max(0, firstIndex((xLow - o.x()) / cell - 0.5));
    const int colLast = std::min(grid.columns() - 1, lastIndex((xHigh - o.x()) / cell - 0.5));
    if (row == meanCell.y() && meanCell.x() >= colFirst && meanCell.x() <= colLast) meanVisited = true;
    if (colFirst > colLast) continue;
    // Along a row the weight is a Gaussian in dx, so consecutive weights have the ratio
    // g_k = exp(-(a (2 dx_k h + h^2) + 2 b dy h) / 2), and g_{k+1} = g_k * exp(-a h^2): two
    // exponentials per row instead of one per cell.
    const double dx = o.x() + (colFirst + 0.5) * cell - mean_.x();
    double w = std::exp(-0.5 * (a * dx * dx + 2.0 * b * dx * dy + c * dy * dy));
    double ratio = std::exp(-0.5 * (a * (2.0 * dx * cell + cell * cell) + 2.0 * b * dy * cell));
    for (int column = colFirst; column <= colLast; ++column) {
      visit(column, row, w, normalisation_ * w * area);
      w *= ratio;
      ratio *= ratioStep;
    }
  }
  if (!meanVisited) {
    const double w = weight(grid.centreOf(meanCell));
    visit(meanCell.x(), meanCell.y(), w, normalisation_ * w * area);
  }
}

}  // namespace fovea
