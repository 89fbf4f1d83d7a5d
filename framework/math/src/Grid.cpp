#include "fovea/math/Grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fovea {

GridGeometry::GridGeometry(const Eigen::Vector2d& origin, double cellSize, int columns, int rows)
    : origin_(origin), cellSize_(cellSize), columns_(columns), rows_(rows) {
  if (!(cellSize > 0.0) || !std::isfinite(cellSize)) {
    throw std::invalid_argument("grid cell size must be positive and finite, got " + std::to_string(cellSize));
  }
  if (columns < 0 || rows < 0 || columns > kMaxCoordinate || rows > kMaxCoordinate) {
    throw std::invalid_argument("grid of " + std::to_string(columns) + " x " + std::to_string(rows) + " cells is out of range");
  }
  if (!origin.allFinite()) throw std::invalid_argument("grid origin must be finite");
}

GridGeometry GridGeometry::covering(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double cellSize) {
  if (!(cellSize > 0.0)) throw std::invalid_argument("grid cell size must be positive");
  // The tolerance keeps a rectangle that is an exact multiple of the cell size from gaining a
  // row of cells through rounding (6 m / 0.05 m = 120.00000000000001).
  auto count = [cellSize](double extent) {
    return static_cast<int>(std::max(0.0, std::ceil(extent / cellSize - 1e-9)));
  };
  return GridGeometry(min, cellSize, count(max.x() - min.x()), count(max.y() - min.y()));
}

}  // namespace fovea
