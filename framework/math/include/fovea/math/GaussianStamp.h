#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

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
  GaussianStamp(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, double sigmas)
      : mean_(mean), covariance_(0.5 * (covariance + covariance.transpose())), sigmas_(sigmas) {
    const double determinant = covariance_(0, 0) * covariance_(1, 1) - covariance_(1, 0) * covariance_(0, 1);
    valid_ = mean_.allFinite() && covariance_.allFinite() && std::isfinite(sigmas) && sigmas > 0.0 &&
             covariance_(0, 0) > 0.0 && determinant > 0.0;
    if (!valid_) return;
    information_ << covariance_(1, 1), -covariance_(0, 1), -covariance_(1, 0), covariance_(0, 0);
    information_ *= 1.0 / determinant;
    determinant_ = determinant;
  }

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
  double density(const Eigen::Vector2d& p) const { return normalisation() * weight(p); }

  /// Calls `visit(column, row, weight, mass)` for every covered cell inside the grid, row by row:
  /// `weight` as weight() at the cell centre, `mass` the probability that a sample falls into
  /// the cell (midpoint rule: density at the centre times the cell area). Costs the covered cells.
  template <class Visitor>
  void visit(const GridGeometry& grid, Visitor&& visit) const;

 private:
  /// 1 / (2 pi sqrt(det covariance)), 1/m^2; computed where needed, so that a visitor that
  /// ignores the mass does not pay for it.
  double normalisation() const { return valid_ ? 1.0 / (2.0 * std::numbers::pi * std::sqrt(determinant_)) : 0.0; }

  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d information_ = Eigen::Matrix2d::Identity();
  double determinant_ = 0.0;  ///< det covariance, m^4
  double sigmas_ = 3.0;
  bool valid_ = false;
};

template <class Visitor>
void GaussianStamp::visit(const GridGeometry& grid, Visitor&& visit) const {
  if (!valid_ || grid.cellCount() == 0) return;
  // Everything below is in cell units: cell (column, row) has its centre at (column, row) and the
  // mean lies at (u, v). Per stamp this costs four divisions, a square root and an exponential;
  // per row a square root and one or two exponentials; per cell two multiplications.
  const double cell = grid.cellSize();
  const double area = cell * cell;
  const double inverseCell = 1.0 / cell;
  const Eigen::Vector2d& o = grid.origin();
  const double u = (mean_.x() - o.x()) * inverseCell - 0.5;
  const double v = (mean_.y() - o.y()) * inverseCell - 0.5;
  // The cell containing the mean, as GridGeometry::cellOf() finds it (compared in floating point,
  // so that a far-away mean cannot overflow an int).
  const double meanColumn = std::floor((mean_.x() - o.x()) / cell);
  const double meanRow = std::floor((mean_.y() - o.y()) / cell);
  bool meanVisited = !(meanColumn >= 0.0 && meanRow >= 0.0 && meanColumn < grid.columns() && meanRow < grid.rows());
  // Index bounds: the first centre at or after x and the last at or before x, clamped in floating
  // point first (NaN included) so that a far-away mean cannot overflow an int.
  auto clamped = [](double x) { return x >= -2.0 ? (x <= 1e9 ? x : 1e9) : -2.0; };
  auto firstIndex = [&](double x) {
    x = clamped(x);
    const int i = static_cast<int>(x);  // truncation, then ceil
    return i + (static_cast<double>(i) < x ? 1 : 0);
  };
  auto lastIndex = [&](double x) {
    x = clamped(x);
    const int i = static_cast<int>(x);  // truncation, then floor
    return i - (static_cast<double>(i) > x ? 1 : 0);
  };
  // Row r (ey = r - v) holds the centres with d^2 <= k^2 in the interval centre -+ halfWidth,
  // centre = u + ey cov_xy / cov_yy (the conditional mean of x given y), halfWidth^2 =
  // (k^2 - ey^2 cell^2 / cov_yy) * s^2 / cell^2 with s^2 = det / cov_yy (the conditional variance).
  // Rows exist within the vertical extent k sqrt(cov_yy).
  const double k2 = sigmas_ * sigmas_;
  const double inverseYY = 1.0 / covariance_(1, 1);
  const double slope = covariance_(0, 1) * inverseYY;
  const double conditional = (covariance_(0, 0) - covariance_(0, 1) * slope) * inverseCell * inverseCell;  // s^2
  const double widthConstant = k2 * conditional;
  const double widthQuadratic = conditional * area * inverseYY;
  const double halfHeight = sigmas_ * std::sqrt(covariance_(1, 1)) * inverseCell;
  const int rowFirst = std::max(0, firstIndex(v - halfHeight));
  const int rowLast = std::min(grid.rows() - 1, lastIndex(v + halfHeight));
  // Weights from the information matrix in cell units: d^2 = a dx^2 + 2 b dx ey + c ey^2.
  const double a = information_(0, 0) * area;
  const double b = information_(0, 1) * area;
  const double c = information_(1, 1) * area;
  const double ratioStep = std::exp(-a);
  const double mass = normalisation() * area;
  // Rows are handled in batches: first their column intervals and exponents, then the
  // exponentials in one loop, where the independent calls overlap, then the cells.
  constexpr int kBatch = 16;
  struct Span {
    int row, first, last;
  };
  Span spans[kBatch];
  double exponentials[2 * kBatch];
  for (int batchFirst = rowFirst; batchFirst <= rowLast; batchFirst += kBatch) {
    const int batchLast = std::min(rowLast, batchFirst + kBatch - 1);
    int spanCount = 0;
    int exponentialCount = 0;
    for (int row = batchFirst; row <= batchLast; ++row) {
      const double ey = row - v;
      const double halfWidthSquared = widthConstant - widthQuadratic * ey * ey;
      if (!(halfWidthSquared >= 0.0)) continue;
      const double halfWidth = std::sqrt(halfWidthSquared);
      const double centre = u + slope * ey;
      const int colFirst = std::max(0, firstIndex(centre - halfWidth));
      const int colLast = std::min(grid.columns() - 1, lastIndex(centre + halfWidth));
      if (row == meanRow && meanColumn >= colFirst && meanColumn <= colLast) meanVisited = true;
      if (colFirst > colLast) continue;
      // Along a row the weight is a Gaussian in dx, so consecutive weights have the ratio
      // g_k = exp(-(a (2 dx_k + 1) + 2 b ey) / 2), and g_{k+1} = g_k * exp(-a): two exponentials
      // per row (one for a row of one cell) instead of one per cell.
      const double dx = colFirst - u;
      exponentials[exponentialCount++] = -0.5 * ((a * dx + 2.0 * b * ey) * dx + c * ey * ey);
      if (colFirst < colLast) exponentials[exponentialCount++] = -0.5 * (a * (2.0 * dx + 1.0) + 2.0 * b * ey);
      spans[spanCount++] = {row, colFirst, colLast};
    }
    for (int i = 0; i < exponentialCount; ++i) exponentials[i] = std::exp(exponentials[i]);
    const double* next = exponentials;
    for (int i = 0; i < spanCount; ++i) {
      const Span& span = spans[i];
      double w = *next++;
      visit(span.first, span.row, w, mass * w);
      if (span.first == span.last) continue;
      double ratio = *next++;
      for (int column = span.first + 1; column <= span.last; ++column) {
        w *= ratio;
        ratio *= ratioStep;
        visit(column, span.row, w, mass * w);
      }
    }
  }
  if (!meanVisited) {
    const int column = static_cast<int>(meanColumn);
    const int row = static_cast<int>(meanRow);
    const double w = weight(grid.centreOf({column, row}));
    visit(column, row, w, mass * w);
  }
}

}  // namespace fovea
