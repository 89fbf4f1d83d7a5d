#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include <Eigen/Core>

#include "fovea/math/Grid.h"

namespace fovea {

namespace detail {
inline std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}
inline std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return -floorDiv(-a, b); }
}  // namespace detail

/// Visits the 8-connected Bresenham line from cell `from` to cell `to`, both included, calling
/// `visit(column, row)` for every cell of it that lies inside `grid`, in order from `from`.
///
/// The line is defined in closed form along its major axis: step i in [0, n], n = the larger of
/// |dx| and |dy|, is the cell (major0 + i * s_major, minor0 + s_minor * round(i * |d_minor| / n)),
/// where round() rounds halves away from `from`. That is the classic integer Bresenham sequence.
/// Endpoints outside the grid are clipped, not dropped: the visible part of the line is exactly
/// the unclipped line's cells that lie inside the grid (a digital line meets a rectangle in one
/// contiguous run), found by solving for the first and last step inside, so the cost is the
/// number of cells visited, however far away the endpoints are.
template <class Visitor>
void bresenhamLine(const GridGeometry& grid, const CellIndex& from, const CellIndex& to, Visitor&& visit) {
  using detail::ceilDiv;
  using detail::floorDiv;
  const std::int64_t dx = std::int64_t{to.x()} - from.x();
  const std::int64_t dy = std::int64_t{to.y()} - from.y();
  const bool xMajor = std::abs(dx) >= std::abs(dy);
  // Work in (major, minor) coordinates; `limit` is the grid's extent along each.
  const std::int64_t major0 = xMajor ? from.x() : from.y();
  const std::int64_t minor0 = xMajor ? from.y() : from.x();
  const std::int64_t dMajor = xMajor ? dx : dy;
  const std::int64_t dMinor = xMajor ? dy : dx;
  const std::int64_t majorLimit = xMajor ? grid.columns() : grid.rows();
  const std::int64_t minorLimit = xMajor ? grid.rows() : grid.columns();
  const std::int64_t n = std::abs(dMajor);
  const std::int64_t m = std::abs(dMinor);
  const std::int64_t sMajor = dMajor < 0 ? -1 : 1;
  const std::int64_t sMinor = dMinor < 0 ? -1 : 1;
  auto emit = [&](std::int64_t major, std::int64_t minor) {
    if (xMajor) {
      visit(static_cast<int>(major), static_cast<int>(minor));
    } else {
      visit(static_cast<int>(minor), static_cast<int>(major));
    }
  };
  if (n == 0) {
    if (grid.contains(from)) emit(major0, minor0);
    return;
  }

  // Steps [first, last] of the line lie inside the grid; q is the minor offset at step `first`
  // and error the remainder of its numerator. With both ends inside (the common case) that is
  // the whole line, and no division is needed.
  const std::int64_t twoN = 2 * n;
  std::int64_t first = 0;
  std::int64_t last = n;
  std::int64_t q = 0;
  std::int64_t error = n;  // numerator 2 i m + n at i = 0
  if (!grid.contains(from) || !grid.contains(to)) {
    // Steps whose major coordinate is inside: 0 <= major0 + sMajor * i < majorLimit.
    if (sMajor > 0) {
      first = std::max(first, -major0);
      last = std::min(last, majorLimit - 1 - major0);
    } else {
      first = std::max(first, major0 - (majorLimit - 1));
      last = std::min(last, major0);
    }
    // The minor offset q(i) = floor((2 i m + n) / (2 n)) is non-decreasing in i; the minor
    // coordinate minor0 + sMinor * q is inside for q in [qLow, qHigh].
    const std::int64_t qLow = sMinor > 0 ? -minor0 : minor0 - (minorLimit - 1);
    const std::int64_t qHigh = sMinor > 0 ? minorLimit - 1 - minor0 : minor0;
    if (qLow > qHigh) return;
    if (m == 0) {
      if (qLow > 0 || qHigh < 0) return;
    } else {
      // q(i) >= qLow  <=>  2 i m + n >= 2 n qLow;   q(i) <= qHigh  <=>  2 i m + n < 2 n (qHigh + 1).
      first = std::max(first, ceilDiv(2 * n * qLow - n, 2 * m));
      last = std::min(last, ceilDiv(2 * n * (qHigh + 1) - n, 2 * m) - 1);
    }
    if (first > last) return;
    const std::int64_t numerator = 2 * first * m + n;
    q = floorDiv(numerator, twoN);
    error = numerator - q * twoN;  // in [0, 2n)
  }

  std::int64_t major = major0 + sMajor * first;
  for (std::int64_t i = first; i <= last; ++i) {
    emit(major, minor0 + sMinor * q);
    major += sMajor;
    error += 2 * m;
    if (error >= twoN) {
      error -= twoN;
      ++q;
    }
  }
}

/// The Bresenham line between the cells containing two world points, m.
template <class Visitor>
void bresenhamLine(const GridGeometry& grid, const Eigen::Vector2d& from, const Eigen::Vector2d& to, Visitor&& visit) {
  bresenhamLine(grid, grid.cellOf(from), grid.cellOf(to), visit);
}

}  // namespace fovea
