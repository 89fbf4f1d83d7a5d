#pragma once

#include <Eigen/Core>
#include <vector>

#include "fovea/math/Grid.h"

namespace fovea {

/// The cells of one grid row whose centres lie inside a polygon: columns first..last.
struct CellSpan {
  int row = 0;
  int first = 0;
  int last = 0;
};

/// Rasterises a polygon (field coordinates, any orientation, not necessarily convex) onto the
/// cells of `grid` within the window [low, high] (cell coordinates, both inclusive, inside the
/// grid): `spans` receives, row by row, the runs of cells whose centres lie inside by the even-odd
/// rule. A vertex exactly on a row's centre line counts for the edge above it only (half-open), so
/// a crossing is never counted twice. `spans` is cleared first; fewer than three vertices give none.
void fillPolygon(const GridGeometry& grid, const std::vector<Eigen::Vector2d>& polygon, const CellIndex& low,
                 const CellIndex& high, std::vector<CellSpan>& spans);

}  // namespace fovea
