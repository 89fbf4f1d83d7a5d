#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>
#include <cereal/cereal.hpp>

#include "fovea/math/Serialization.h"

namespace fovea {

/// Integer cell coordinates (column, row); may lie outside a grid.
using CellIndex = Eigen::Vector2i;

/// The geometry of a dense, axis-aligned 2D grid in world coordinates: `columns` cells along x,
/// `rows` along y, each `cellSize` wide, cell (0, 0) having its lower-left corner at `origin`.
/// Cells are stored row-major (index = row * columns + column). A default geometry has no cells.
class GridGeometry {
 public:
  /// Largest |cell coordinate| cellOf() returns: far-away or absurd points saturate here, which
  /// keeps every product in the line traversal inside 64-bit integers.
  static constexpr int kMaxCoordinate = 1 << 28;

  GridGeometry() = default;
  /// Throws std::invalid_argument unless cellSize > 0, columns and rows >= 0 and origin is finite.
  GridGeometry(const Eigen::Vector2d& origin, double cellSize, int columns, int rows);
  /// The smallest grid of `cellSize` cells that starts at `min` and covers the rectangle up to `max`.
  static GridGeometry covering(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double cellSize);

  const Eigen::Vector2d& origin() const { return origin_; }  ///< m, corner of cell (0, 0)
  double cellSize() const { return cellSize_; }               ///< m
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  std::size_t cellCount() const { return static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_); }
  Eigen::Vector2d size() const { return {columns_ * cellSize_, rows_ * cellSize_}; }  ///< m

  /// The cell containing a world point, m (floor; saturated at +-kMaxCoordinate, NaN maps to 0).
  CellIndex cellOf(const Eigen::Vector2d& world) const {
    return {saturatedFloor((world.x() - origin_.x()) / cellSize_),
            saturatedFloor((world.y() - origin_.y()) / cellSize_)};
  }
  /// World position of a cell's centre, m.
  Eigen::Vector2d centreOf(const CellIndex& cell) const {
    return origin_ + (cell.cast<double>() + Eigen::Vector2d::Constant(0.5)) * cellSize_;
  }
  bool contains(const CellIndex& cell) const {
    return cell.x() >= 0 && cell.y() >= 0 && cell.x() < columns_ && cell.y() < rows_;
  }
  bool contains(const Eigen::Vector2d& world) const { return contains(cellOf(world)); }
  /// The nearest cell inside the grid (the grid must have cells).
  CellIndex clamp(const CellIndex& cell) const {
    return {std::clamp(cell.x(), 0, columns_ - 1), std::clamp(cell.y(), 0, rows_ - 1)};
  }
  /// Storage index of a cell inside the grid.
  std::size_t index(const CellIndex& cell) const { return index(cell.x(), cell.y()); }
  std::size_t index(int column, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column);
  }
  CellIndex cellAt(std::size_t index) const {
    return {static_cast<int>(index % static_cast<std::size_t>(columns_)), static_cast<int>(index / static_cast<std::size_t>(columns_))};
  }

  bool operator==(const GridGeometry& other) const {
    return origin_ == other.origin_ && cellSize_ == other.cellSize_ && columns_ == other.columns_ && rows_ == other.rows_;
  }

  template <class Archive>
  void serialize(Archive& ar) {
    ar(cereal::make_nvp("origin", origin_), cereal::make_nvp("cellSize", cellSize_), cereal::make_nvp("columns", columns_),
       cereal::make_nvp("rows", rows_));
  }

 private:
  static int saturatedFloor(double v) {
    if (std::isnan(v)) return 0;
    const double limit = kMaxCoordinate;
    return static_cast<int>(std::clamp(std::floor(v), -limit, limit));
  }

  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cellSize_ = 1.0;
  int columns_ = 0;
  int rows_ = 0;
};

}  // namespace fovea
