#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "fovea/math/Grid.h"

namespace fovea {

/// A traversal cost per cell of a grid: walking a distance d through a cell of cost c costs c * d.
/// Costs are >= 1 (so the straight-line distance is an admissible heuristic) or kBlocked.
struct CostGrid {
  static constexpr float kBlocked = std::numeric_limits<float>::infinity();

  GridGeometry geometry;
  std::vector<float> cost;  ///< row-major, geometry.cellCount() entries

  bool passable(const CellIndex& cell) const {
    return geometry.contains(cell) && cost[geometry.index(cell)] != kBlocked;
  }
};

/// How findGridPath searches.
enum class GridSearch {
  /// A* on the 8-connected grid: optimal among paths that move between neighbouring cell centres,
  /// so its paths bend only at multiples of 45 degrees.
  aStar,
  /// Theta*: A* that lets a cell's parent be any earlier cell in line of sight, which gives
  /// any-angle paths (near the true shortest path) at the price of a line check per expansion.
  thetaStar,
};

struct GridPathResult {
  /// A path was found: to the goal, or (with nearestIfUnreachable) to the reachable cell nearest it.
  bool found = false;
  bool reachedGoal = false;  ///< the path ends at the goal itself
  /// The search stopped because it had expanded maxExpansions cells; found is then false, or,
  /// with nearestIfUnreachable, the path leads to the expanded cell nearest the goal.
  bool budgetExceeded = false;
  /// The corners of the path from start to goal, both included (A*: every cell where the
  /// direction changes; Theta*: the parents chain).
  std::vector<CellIndex> waypoints;
  double cost = 0.0;    ///< m (cost-weighted length, >= length)
  double length = 0.0;  ///< m, along the waypoints
  std::size_t expansions = 0;
};

/// The cheapest path from `start` to `goal` through passable cells. A blocked or outside start
/// gives found = false, and so does a goal that is blocked, outside or not connected to the start,
/// or a search that runs out of budget, unless `nearestIfUnreachable`: then the search runs until
/// it has expanded every cell it can reach (or maxExpansions) and returns the cheapest path to the
/// expanded cell whose centre is nearest the goal's (ties by cell index): the best partial answer. Ties in the search
/// are broken by a fixed order (f, then g, then cell index), so the result depends on the input alone.
GridPathResult findGridPath(const CostGrid& grid, const CellIndex& start, const CellIndex& goal, GridSearch search,
                            std::size_t maxExpansions = std::numeric_limits<std::size_t>::max(),
                            bool nearestIfUnreachable = false);

/// Cost of walking the straight segment between two cell centres (Bresenham cells, each taking an
/// equal share of the length); kBlocked if a cell on it is blocked or outside.
double segmentCost(const CostGrid& grid, const CellIndex& from, const CellIndex& to);

/// The passable cell nearest to `cell` (Euclidean, ties by cell index), searched up to
/// `maxDistance` m away; `cell` itself when it is passable, nothing found: returns false.
bool nearestPassableCell(const CostGrid& grid, const CellIndex& cell, double maxDistance, CellIndex& result);

}  // namespace fovea
