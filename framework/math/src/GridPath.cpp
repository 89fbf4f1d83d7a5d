#include "fovea/math/GridPath.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fovea/math/Bresenham.h"

namespace fovea {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr float kUnreached = std::numeric_limits<float>::infinity();
constexpr double kSqrt2 = 1.4142135623730951;

// The open list: a radix heap (Ahuja, Mehlhorn, Orlin and Tarjan) on the f values' bit patterns,
// which order like the values for non-negative floats. A* with a consistent heuristic pops f in
// non-decreasing order, which is all a radix heap needs; then a push costs O(1) and a pop O(1)
// amortised plus a bucket's redistribution, several times cheaper than a binary heap's cache
// misses on the tens of thousands of entries a field-sized search makes. Keys below the last
// popped one (float rounding, Theta*'s parent changes) are raised to it. Among equal keys the
// newest entry comes first, which prefers deeper nodes as a g tie-break would; the order is fixed,
// so results are reproducible bit for bit.
class OpenList {
 public:
  bool empty() const { return size_ == 0; }

  void push(float f, std::uint32_t index) {
    std::uint32_t key = 0;
    std::memcpy(&key, &f, sizeof key);
    key = std::max(key, last_);
    buckets_[bucketOf(key)].push_back({key, index});
    ++size_;
  }

  std::uint32_t pop() {
    if (buckets_[0].empty()) {
      std::size_t b = 1;
      while (buckets_[b].empty()) ++b;
      std::vector<Entry>& from = buckets_[b];
      last_ =
          std::min_element(from.begin(), from.end(), [](const Entry& x, const Entry& y) { return x.key < y.key; })->key;
      for (const Entry& e : from) buckets_[bucketOf(e.key)].push_back(e);
      from.clear();
    }
    const std::uint32_t index = buckets_[0].back().index;
    buckets_[0].pop_back();
    --size_;
    return index;
  }

 private:
  struct Entry {
    std::uint32_t key;
    std::uint32_t index;
  };
  std::size_t bucketOf(std::uint32_t key) const {
    return key == last_ ? 0 : static_cast<std::size_t>(32 - std::countl_zero(key ^ last_));
  }

  std::array<std::vector<Entry>, 33> buckets_;
  std::uint32_t last_ = 0;
  std::size_t size_ = 0;
};

struct Neighbour {
  int dx;
  int dy;
  float length;  // in cells
};
constexpr Neighbour kNeighbours[8] = {{1, 0, 1.0f},
                                      {0, 1, 1.0f},
                                      {-1, 0, 1.0f},
                                      {0, -1, 1.0f},
                                      {1, 1, static_cast<float>(kSqrt2)},
                                      {-1, 1, static_cast<float>(kSqrt2)},
                                      {-1, -1, static_cast<float>(kSqrt2)},
                                      {1, -1, static_cast<float>(kSqrt2)}};

double distance(const CellIndex& a, const CellIndex& b) { return (a - b).cast<double>().norm(); }

// The search runs on a copy of the costs with a ring of blocked cells round the grid, so that
// neighbours need no bounds checks; cells are addressed by their index in that padded grid.
class Search {
 public:
  Search(const CostGrid& grid, GridSearch kind) : grid_(grid), kind_(kind), width_(grid.geometry.columns() + 2) {
    const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(grid.geometry.rows() + 2);
    cost_.assign(n, CostGrid::kBlocked);
    for (int row = 0; row < grid.geometry.rows(); ++row) {
      const float* from = grid.cost.data() + grid.geometry.index(0, row);
      std::copy(from, from + grid.geometry.columns(), cost_.begin() + padded(0, row));
    }
    g_.assign(n, kUnreached);
    parent_.assign(n, kNone);
    closed_.assign(n, 0);
    for (int k = 0; k < 8; ++k) offset_[k] = kNeighbours[k].dx + kNeighbours[k].dy * width_;
  }

  GridPathResult run(const CellIndex& start, const CellIndex& goal, std::size_t maxExpansions, bool nearest) {
    GridPathResult result;
    if (!grid_.passable(start)) return result;
    const bool goalPassable = grid_.passable(goal);
    if (!goalPassable && !nearest) return result;
    const std::uint32_t startIndex = padded(start.x(), start.y());
    // An impassable goal is never reached: the search then exhausts what it can reach.
    const std::uint32_t goalIndex = goalPassable ? padded(goal.x(), goal.y()) : kNone;
    goalX_ = goal.x();
    goalY_ = goal.y();
    g_[startIndex] = 0.0f;
    parent_[startIndex] = startIndex;
    open_.push(heuristic(start.x(), start.y()), startIndex);
    while (!open_.empty()) {
      const std::uint32_t top = open_.pop();
      if (closed_[top]) continue;  // a stale entry: the cell was pushed again with a lower f
      if (top == goalIndex) break;
      if (result.expansions == maxExpansions) {
        result.budgetExceeded = true;
        break;
      }
      closed_[top] = 1;
      ++result.expansions;
      expand(top);
    }
    std::uint32_t end = goalIndex;
    if (result.budgetExceeded || goalIndex == kNone || g_[goalIndex] == kUnreached) {
      if (!nearest) return result;
      end = nearestClosed(goal);
    }
    result.found = true;
    result.reachedGoal = end == goalIndex;
    const double cellSize = grid_.geometry.cellSize();
    result.cost = static_cast<double>(g_[end]) * cellSize;
    std::vector<std::uint32_t> chain;
    for (std::uint32_t i = end;; i = parent_[i]) {
      chain.push_back(i);
      if (i == startIndex) break;
    }
    std::reverse(chain.begin(), chain.end());
    if (kind_ == GridSearch::aStar) {
      shortcut(chain, result);
    } else {
      for (const std::uint32_t i : chain) result.waypoints.push_back(cellOf(i));
      // The segments' cost in double precision, as the shortcuts' is.
      result.cost = 0.0;
      for (std::size_t k = 1; k < result.waypoints.size(); ++k) {
        result.cost += segmentCost(grid_, result.waypoints[k - 1], result.waypoints[k]);
      }
    }
    for (std::size_t k = 1; k < result.waypoints.size(); ++k) {
      result.length += distance(result.waypoints[k - 1], result.waypoints[k]) * cellSize;
    }
    return result;
  }

 private:
  std::uint32_t padded(int column, int row) const {
    return static_cast<std::uint32_t>((row + 1) * width_ + column + 1);
  }
  CellIndex cellOf(std::uint32_t index) const {
    return {static_cast<int>(index % static_cast<std::uint32_t>(width_)) - 1,
            static_cast<int>(index / static_cast<std::uint32_t>(width_)) - 1};
  }

  // A*: the octile distance, the length of the shortest 8-connected path on an empty grid;
  // Theta*: the straight line. Both in cells, both admissible since every cell costs >= 1.
  float heuristic(int column, int row) const {
    const auto dx = static_cast<float>(std::abs(column - goalX_));
    const auto dy = static_cast<float>(std::abs(row - goalY_));
    if (kind_ == GridSearch::thetaStar) return std::sqrt(dx * dx + dy * dy);
    return std::max(dx, dy) + static_cast<float>(kSqrt2 - 1.0) * std::min(dx, dy);
  }

  void expand(std::uint32_t index) {
    const CellIndex cell = cellOf(index);
    const float cost = cost_[index];
    const float g0 = g_[index];
    const std::uint32_t parent = parent_[index];
    const bool theta = kind_ == GridSearch::thetaStar && parent != index;
    const CellIndex parentCell = cellOf(parent);
    for (int k = 0; k < 8; ++k) {
      const std::uint32_t next = index + static_cast<std::uint32_t>(offset_[k]);
      const float nextCost = cost_[next];
      if (nextCost == CostGrid::kBlocked || closed_[next]) continue;
      const Neighbour& n = kNeighbours[k];
      // No corner cutting: a diagonal step needs both cells it squeezes between to be passable.
      if (k >= 4 && (cost_[index + static_cast<std::uint32_t>(n.dx)] == CostGrid::kBlocked ||
                     cost_[index + static_cast<std::uint32_t>(n.dy * width_)] == CostGrid::kBlocked)) {
        continue;
      }
      float g = g0 + n.length * 0.5f * (cost + nextCost);
      std::uint32_t via = index;
      const int column = cell.x() + n.dx;
      const int row = cell.y() + n.dy;
      if (theta) {
        const auto direct =
            static_cast<float>(g_[parent] + segmentCost(grid_, parentCell, {column, row}) / grid_.geometry.cellSize());
        if (direct <= g) {
          g = direct;
          via = parent;
        }
      }
      if (g < g_[next]) {
        g_[next] = g;
        parent_[next] = via;
        open_.push(g + heuristic(column, row), next);
      }
    }
  }

  // The expanded cell whose centre is nearest the goal's (ties by cell index, which the padded
  // index orders as the grid's does); the start at least is expanded.
  std::uint32_t nearestClosed(const CellIndex& goal) const {
    std::uint32_t best = kNone;
    std::int64_t bestDistance = std::numeric_limits<std::int64_t>::max();
    for (std::uint32_t i = 0; i < closed_.size(); ++i) {
      if (!closed_[i]) continue;
      const CellIndex c = cellOf(i);
      const std::int64_t dx = c.x() - goal.x();
      const std::int64_t dy = c.y() - goal.y();
      const std::int64_t d = dx * dx + dy * dy;
      if (d < bestDistance) {
        bestDistance = d;
        best = i;
      }
    }
    return best;
  }

  // Replaces runs of the 8-connected chain by straight segments wherever the segment is passable
  // and costs no more than the run it replaces, so the path keeps A*'s cost or gets cheaper.
  void shortcut(const std::vector<std::uint32_t>& chain, GridPathResult& result) const {
    const double cellSize = grid_.geometry.cellSize();
    std::size_t i = 0;
    result.waypoints.push_back(cellOf(chain[0]));
    double cost = 0.0;
    while (i + 1 < chain.size()) {
      const CellIndex from = cellOf(chain[i]);
      std::size_t best = i + 1;
      double bestCost = static_cast<double>(g_[chain[best]] - g_[chain[i]]) * cellSize;
      for (std::size_t j = i + 2; j < chain.size(); ++j) {
        const double direct = segmentCost(grid_, from, cellOf(chain[j]));
        if (!std::isfinite(direct)) break;
        // A little slack for the single-precision g: a shortcut as cheap as the run is taken.
        if (direct <= static_cast<double>(g_[chain[j]] - g_[chain[i]]) * cellSize * (1.0 + 1e-6)) {
          best = j;
          bestCost = direct;
        }
      }
      result.waypoints.push_back(cellOf(chain[best]));
      cost += bestCost;
      i = best;
    }
    result.cost = cost;
  }

  const CostGrid& grid_;
  GridSearch kind_;
  int width_;
  int goalX_ = 0;
  int goalY_ = 0;
  int offset_[8] = {};
  std::vector<float> cost_;
  std::vector<float> g_;  // in cells (cost-weighted), kUnreached while unreached
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint8_t> closed_;
  OpenList open_;
};

}  // namespace

double segmentCost(const CostGrid& grid, const CellIndex& from, const CellIndex& to) {
  const double length = distance(from, to) * grid.geometry.cellSize();
  if (!grid.geometry.contains(from) || !grid.geometry.contains(to)) return std::numeric_limits<double>::infinity();
  double sum = 0.0;
  int count = 0;
  bresenhamLine(grid.geometry, from, to, [&](int column, int row) {
    sum += grid.cost[grid.geometry.index(column, row)];
    ++count;
  });
  return count == 0 ? std::numeric_limits<double>::infinity() : length * sum / count;
}

GridPathResult findGridPath(const CostGrid& grid, const CellIndex& start, const CellIndex& goal, GridSearch search,
                            std::size_t maxExpansions, bool nearestIfUnreachable) {
  return Search(grid, search).run(start, goal, maxExpansions, nearestIfUnreachable);
}

bool nearestPassableCell(const CostGrid& grid, const CellIndex& cell, double maxDistance, CellIndex& result) {
  const CellIndex centre = cell;  // `result` may be `cell`
  const int radius = static_cast<int>(std::ceil(maxDistance / grid.geometry.cellSize()));
  double bestDistance = std::numeric_limits<double>::infinity();
  bool found = false;
  // Row-major order over the window makes the first of equally near cells the lowest index.
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const CellIndex candidate(centre.x() + dx, centre.y() + dy);
      const double d = std::hypot(dx, dy);
      if (d * grid.geometry.cellSize() > maxDistance || d >= bestDistance || !grid.passable(candidate)) continue;
      bestDistance = d;
      result = candidate;
      found = true;
    }
  }
  return found;
}

}  // namespace fovea
