#include "fovea/math/PolygonFill.h"

#include <algorithm>
#include <cmath>

namespace fovea {

void fillPolygon(const GridGeometry& grid, const std::vector<Eigen::Vector2d>& polygon, const CellIndex& low,
                 const CellIndex& high, std::vector<CellSpan>& spans) {
  spans.clear();
  if (polygon.size() < 3) return;
  double minY = polygon.front().y();
  double maxY = minY;
  for (const Eigen::Vector2d& p : polygon) {
    minY = std::min(minY, p.y());
    maxY = std::max(maxY, p.y());
  }
  const int firstRow = std::max(low.y(), grid.cellOf({0.0, minY}).y());
  const int lastRow = std::min(high.y(), grid.cellOf({0.0, maxY}).y());
  const double origin = grid.origin().x();
  const double size = grid.cellSize();
  std::vector<double> crossings;
  for (int row = firstRow; row <= lastRow; ++row) {
    const double y = grid.centreOf({0, row}).y();
    crossings.clear();
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Eigen::Vector2d& a = polygon[k];
      const Eigen::Vector2d& b = polygon[(k + 1) % polygon.size()];
      if ((a.y() <= y) == (b.y() <= y)) continue;
      crossings.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Cells whose centre x lies in [crossings[k], crossings[k + 1]].
      const int from = std::max(low.x(), static_cast<int>(std::ceil((crossings[k] - origin) / size - 0.5)));
      const int to = std::min(high.x(), static_cast<int>(std::floor((crossings[k + 1] - origin) / size - 0.5)));
      if (from <= to) spans.push_back({row, from, to});
    }
  }
}

}  // namespace fovea
