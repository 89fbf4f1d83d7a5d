#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fovea/math/Bresenham.h"
#include "fovea/math/GridPath.h"

namespace {

using fovea::CellIndex;
using fovea::CostGrid;
using fovea::GridSearch;

CostGrid emptyGrid(int columns, int rows, double cellSize = 0.1) {
  CostGrid g;
  g.geometry = fovea::GridGeometry({0.0, 0.0}, cellSize, columns, rows);
  g.cost.assign(g.geometry.cellCount(), 1.0f);
  return g;
}

void block(CostGrid& g, int column, int rowFrom, int rowTo) {
  for (int r = rowFrom; r <= rowTo; ++r) g.cost[g.geometry.index(column, r)] = CostGrid::kBlocked;
}

// Every segment of the path is passable: no Bresenham cell between two waypoints is blocked.
bool passable(const CostGrid& g, const std::vector<CellIndex>& waypoints) {
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    if (!std::isfinite(fovea::segmentCost(g, waypoints[k - 1], waypoints[k]))) return false;
  }
  return true;
}

TEST(GridPath, OnAnEmptyGridBothSearchesGiveTheStraightLine) {
  const CostGrid g = emptyGrid(50, 30);
  for (const GridSearch search : {GridSearch::aStar, GridSearch::thetaStar}) {
    const auto r = fovea::findGridPath(g, {2, 3}, {42, 23}, search);
    ASSERT_TRUE(r.found);
    // 40 x 20 cells of 0.1 m: the straight line is sqrt(4^2 + 2^2) m.
    EXPECT_NEAR(r.length, std::sqrt(20.0), 1e-9);
    EXPECT_NEAR(r.cost, std::sqrt(20.0), 1e-9);
    EXPECT_EQ(r.waypoints.size(), 2u);
    EXPECT_EQ(r.waypoints.front(), CellIndex(2, 3));
    EXPECT_EQ(r.waypoints.back(), CellIndex(42, 23));
  }
}

TEST(GridPath, GoesRoundAWallThroughItsGapAndNeverThroughIt) {
  CostGrid g = emptyGrid(40, 40);
  block(g, 20, 0, 34);  // a wall at column 20 with a gap in rows 35..39
  for (const GridSearch search : {GridSearch::aStar, GridSearch::thetaStar}) {
    const auto r = fovea::findGridPath(g, {5, 5}, {35, 5}, search);
    ASSERT_TRUE(r.found);
    EXPECT_TRUE(passable(g, r.waypoints));
    // No path is shorter than the string pulled taut round the wall's top edge, from (5, 5) to
    // the corners (19.5, 34.5) and (20.5, 34.5) and on to (35, 5), at 0.1 m per cell.
    const double viaCorner = 0.1 * (2.0 * std::hypot(14.5, 29.5) + 1.0);
    EXPECT_GE(r.length, viaCorner - 1e-9);
    EXPECT_LT(r.length, viaCorner * 1.08);
  }
}

TEST(GridPath, ShortcutsNeverCostMoreThanTheEightConnectedPath) {
  // Costly bands across the way: straight lines through them would be cheaper in length and
  // dearer in cost, so shortcuts may only be taken where they do not add cost.
  CostGrid g = emptyGrid(60, 40);
  for (int r = 0; r < 40; ++r) {
    for (int c = 25; c < 35; ++c) g.cost[g.geometry.index(c, r)] = r < 30 ? 8.0f : 1.0f;
  }
  const auto a = fovea::findGridPath(g, {5, 5}, {55, 5}, GridSearch::aStar);
  ASSERT_TRUE(a.found);
  // Through the band's cheap rows (30..39) and back: the detour is cheaper than 1 m at cost 8.
  double maxRow = 0;
  for (const CellIndex& w : a.waypoints) maxRow = std::max(maxRow, double(w.y()));
  EXPECT_GE(maxRow, 30);
  double recomputed = 0.0;
  for (std::size_t k = 1; k < a.waypoints.size(); ++k)
    recomputed += fovea::segmentCost(g, a.waypoints[k - 1], a.waypoints[k]);
  EXPECT_NEAR(a.cost, recomputed, 1e-9);
  EXPECT_GE(a.cost, a.length - 1e-9);
}

TEST(GridPath, BlockedEndsAndDisconnectedGoalsFindNothing) {
  CostGrid g = emptyGrid(20, 20);
  block(g, 10, 0, 19);
  EXPECT_FALSE(fovea::findGridPath(g, {2, 2}, {15, 2}, GridSearch::aStar).found);
  EXPECT_FALSE(fovea::findGridPath(g, {10, 2}, {15, 2}, GridSearch::aStar).found);
  EXPECT_FALSE(fovea::findGridPath(g, {2, 2}, {10, 5}, GridSearch::thetaStar).found);
  EXPECT_FALSE(fovea::findGridPath(g, {2, 2}, {25, 2}, GridSearch::aStar).found);
}

TEST(GridPath, DiagonalStepsDoNotSqueezeBetweenTwoBlockedCells) {
  CostGrid g = emptyGrid(3, 3);
  g.cost[g.geometry.index(1, 0)] = CostGrid::kBlocked;
  g.cost[g.geometry.index(0, 1)] = CostGrid::kBlocked;
  g.cost[g.geometry.index(2, 1)] = CostGrid::kBlocked;
  g.cost[g.geometry.index(1, 2)] = CostGrid::kBlocked;
  EXPECT_FALSE(fovea::findGridPath(g, {0, 0}, {1, 1}, GridSearch::aStar).found);
}

TEST(GridPath, TheBudgetStopsTheSearchAndSaysSo) {
  CostGrid g = emptyGrid(100, 100);
  block(g, 50, 0, 98);
  const auto r = fovea::findGridPath(g, {10, 10}, {90, 10}, GridSearch::aStar, 100);
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.budgetExceeded);
  EXPECT_EQ(r.expansions, 100u);
  const auto full = fovea::findGridPath(g, {10, 10}, {90, 10}, GridSearch::aStar);
  EXPECT_TRUE(full.found);
  EXPECT_FALSE(full.budgetExceeded);
  EXPECT_GT(full.expansions, 100u);
  // Asked for the nearest instead: the partial path to the expanded cell nearest the goal.
  const auto partial = fovea::findGridPath(g, {10, 10}, {90, 10}, GridSearch::aStar, 100, true);
  EXPECT_TRUE(partial.found);
  EXPECT_TRUE(partial.budgetExceeded);
  EXPECT_FALSE(partial.reachedGoal);
  EXPECT_GT(partial.waypoints.back().x(), 10);
  EXPECT_LT(partial.waypoints.back().x(), 50);
}

TEST(GridPath, SameInputSameOutput) {
  CostGrid g = emptyGrid(80, 60);
  block(g, 40, 10, 50);
  const auto a = fovea::findGridPath(g, {5, 30}, {75, 30}, GridSearch::aStar);
  const auto b = fovea::findGridPath(g, {5, 30}, {75, 30}, GridSearch::aStar);
  EXPECT_EQ(a.waypoints, b.waypoints);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.expansions, b.expansions);
}

TEST(GridPath, AnUnreachableGoalGivesThePathToTheNearestReachedCell) {
  CostGrid g = emptyGrid(30, 30);
  // A closed box round (20..26, 20..26): the goal (23, 23) inside it is passable but unreachable.
  block(g, 19, 19, 27);
  block(g, 27, 19, 27);
  for (int c = 19; c <= 27; ++c) {
    g.cost[g.geometry.index(c, 19)] = CostGrid::kBlocked;
    g.cost[g.geometry.index(c, 27)] = CostGrid::kBlocked;
  }
  EXPECT_FALSE(fovea::findGridPath(g, {2, 2}, {23, 23}, GridSearch::aStar).found);
  for (const GridSearch search : {GridSearch::aStar, GridSearch::thetaStar}) {
    const auto r = fovea::findGridPath(g, {2, 2}, {23, 23}, search, 1000000, true);
    ASSERT_TRUE(r.found);
    EXPECT_FALSE(r.reachedGoal);
    // Outside the box, the nearest cells to (23, 23) are at distance 5: (23, 18) has the lowest
    // index of (23, 18), (18, 23), (28, 23), (23, 28).
    EXPECT_EQ(r.waypoints.back(), CellIndex(23, 18));
    EXPECT_TRUE(passable(g, r.waypoints));
    EXPECT_NEAR(r.length, std::hypot(2.1, 1.6), 1e-9);  // straight from (2, 2), 0.1 m cells
  }
  // A blocked goal, too: the nearest reachable cell to the wall cell (19, 23) is beside it.
  const auto wall = fovea::findGridPath(g, {2, 2}, {19, 23}, GridSearch::aStar, 1000000, true);
  ASSERT_TRUE(wall.found);
  EXPECT_EQ(wall.waypoints.back(), CellIndex(18, 23));
  const auto reached = fovea::findGridPath(g, {2, 2}, {10, 10}, GridSearch::aStar, 1000000, true);
  EXPECT_TRUE(reached.reachedGoal);
}

TEST(GridPath, NearestPassableCellSearchesOnlyAsFarAsAsked) {
  CostGrid g = emptyGrid(20, 20);
  for (int r = 5; r <= 15; ++r) block(g, r, 5, 15);
  CellIndex out;
  EXPECT_FALSE(fovea::nearestPassableCell(g, {10, 10}, 0.45, out));
  ASSERT_TRUE(fovea::nearestPassableCell(g, {10, 10}, 0.65, out));
  EXPECT_EQ(out, CellIndex(10, 4));  // distance 6 cells; (10, 4) is the lowest index of the four
  ASSERT_TRUE(fovea::nearestPassableCell(g, {1, 1}, 0.1, out));
  EXPECT_EQ(out, CellIndex(1, 1));
}

}  // namespace
