#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <Eigen/LU>

#include "fovea/math/Bresenham.h"
#include "fovea/math/GaussianStamp.h"
#include "fovea/math/Grid.h"

namespace {

using Cells = std::vector<std::pair<int, int>>;

Cells traverse(const fovea::GridGeometry& g, fovea::CellIndex a, fovea::CellIndex b) {
  Cells out;
  fovea::bresenhamLine(g, a, b, [&](int c, int r) { out.emplace_back(c, r); });
  return out;
}

// Reference, written independently of the implementation: step along the major axis and round
// the exact rational minor coordinate i * dMinor / n to the nearest integer, halves away from the
// start (computed in long double, which is exact for the small coordinates used here), then keep
// the cells inside the grid.
Cells reference(const fovea::GridGeometry& g, fovea::CellIndex a, fovea::CellIndex b) {
  Cells out;
  const long dx = b.x() - a.x();
  const long dy = b.y() - a.y();
  const long n = std::max(std::labs(dx), std::labs(dy));
  for (long i = 0; i <= n; ++i) {
    long x = a.x();
    long y = a.y();
    if (n > 0) {
      const bool xMajor = std::labs(dx) >= std::labs(dy);
      const long major = xMajor ? dx : dy;
      const long minor = xMajor ? dy : dx;
      const long step = (major > 0 ? 1 : -1) * i;
      const long double exact = static_cast<long double>(i) * std::labs(minor) / n;
      const long rounded = static_cast<long>(std::floor(exact + 0.5L)) * (minor < 0 ? -1 : 1);
      x += xMajor ? step : rounded;
      y += xMajor ? rounded : step;
    }
    if (x >= 0 && y >= 0 && x < g.columns() && y < g.rows()) out.emplace_back(static_cast<int>(x), static_cast<int>(y));
  }
  return out;
}

TEST(GridGeometry, WorldToCellAndBack) {
  const fovea::GridGeometry g(Eigen::Vector2d(-1.0, -0.5), 0.1, 20, 10);
  EXPECT_EQ(g.cellOf({-1.0, -0.5}), fovea::CellIndex(0, 0));
  EXPECT_EQ(g.cellOf({-0.95, -0.45}), fovea::CellIndex(0, 0));
  EXPECT_EQ(g.cellOf({0.0, 0.0}), fovea::CellIndex(10, 5));
  EXPECT_EQ(g.cellOf({-1.01, -0.5}), fovea::CellIndex(-1, 0));
  EXPECT_EQ(g.cellOf({0.999, 0.499}), fovea::CellIndex(19, 9));
  EXPECT_TRUE(g.contains(Eigen::Vector2d(0.999, 0.499)));
  EXPECT_FALSE(g.contains(Eigen::Vector2d(1.0, 0.0)));
  EXPECT_FALSE(g.contains(Eigen::Vector2d(0.0, -0.51)));
  EXPECT_TRUE(g.centreOf({10, 5}).isApprox(Eigen::Vector2d(0.05, 0.05)));
  EXPECT_EQ(g.clamp({-4, 30}), fovea::CellIndex(0, 9));
  EXPECT_EQ(g.index(3, 2), 43u);
  EXPECT_EQ(g.cellAt(43), fovea::CellIndex(3, 2));
  EXPECT_EQ(g.cellOf({1e300, -1e300}), fovea::CellIndex(fovea::GridGeometry::kMaxCoordinate, -fovea::GridGeometry::kMaxCoordinate));
}

TEST(GridGeometry, CoveringAnExactMultipleAddsNoCell) {
  const auto g = fovea::GridGeometry::covering({-3.7, -2.7}, {3.7, 2.7}, 0.05);
  EXPECT_EQ(g.columns(), 148);
  EXPECT_EQ(g.rows(), 108);
  const auto h = fovea::GridGeometry::covering({0.0, 0.0}, {1.01, 1.0}, 0.1);
  EXPECT_EQ(h.columns(), 11);
  EXPECT_EQ(h.rows(), 10);
  EXPECT_THROW(fovea::GridGeometry({0.0, 0.0}, 0.0, 1, 1), std::invalid_argument);
}

TEST(Bresenham, HandListedLines) {
  const fovea::GridGeometry g({0.0, 0.0}, 1.0, 10, 10);
  EXPECT_EQ(traverse(g, {1, 1}, {5, 3}), (Cells{{1, 1}, {2, 2}, {3, 2}, {4, 3}, {5, 3}}));
  // Halves round away from the start, so the reverse line is not the mirror image.
  EXPECT_EQ(traverse(g, {5, 3}, {1, 1}), (Cells{{5, 3}, {4, 2}, {3, 2}, {2, 1}, {1, 1}}));
  EXPECT_EQ(traverse(g, {2, 7}, {2, 4}), (Cells{{2, 7}, {2, 6}, {2, 5}, {2, 4}}));
  EXPECT_EQ(traverse(g, {0, 0}, {3, 3}), (Cells{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
  EXPECT_EQ(traverse(g, {4, 4}, {4, 4}), (Cells{{4, 4}}));
  EXPECT_EQ(traverse(g, {0, 9}, {2, 3}), (Cells{{0, 9}, {0, 8}, {1, 7}, {1, 6}, {1, 5}, {2, 4}, {2, 3}}));
}

TEST(Bresenham, ClipsAtTheEdgeInsteadOfDropping) {
  const fovea::GridGeometry g({0.0, 0.0}, 1.0, 10, 10);
  // From inside to far outside: the visible part runs up to the edge.
  EXPECT_EQ(traverse(g, {7, 5}, {14, 5}), (Cells{{7, 5}, {8, 5}, {9, 5}}));
  // Both endpoints outside, crossing the grid.
  EXPECT_EQ(traverse(g, {-3, 2}, {12, 2}).size(), 10u);
  EXPECT_EQ(traverse(g, {-3, 2}, {12, 2}).front(), std::make_pair(0, 2));
  // Both outside and missing it.
  EXPECT_TRUE(traverse(g, {-3, -1}, {12, -1}).empty());
  // Grazing the corner: exactly one cell is visible.
  EXPECT_EQ(traverse(g, {-5, 4}, {5, 14}), (Cells{{0, 9}}));
  // A far endpoint costs only the visible cells and keeps the direction.
  const Cells far = traverse(g, {0, 0}, {1000000, 1000000});
  EXPECT_EQ(far.size(), 10u);
  EXPECT_EQ(far.back(), std::make_pair(9, 9));
}

TEST(Bresenham, MatchesReferenceCellForCell) {
  const fovea::GridGeometry g({0.0, 0.0}, 1.0, 23, 17);
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> coordinate(-30, 50);
  for (int k = 0; k < 20000; ++k) {
    const fovea::CellIndex a(coordinate(rng), coordinate(rng));
    const fovea::CellIndex b(coordinate(rng), coordinate(rng));
    ASSERT_EQ(traverse(g, a, b), reference(g, a, b)) << "from " << a.transpose() << " to " << b.transpose();
  }
}

TEST(Bresenham, IsEightConnectedAndReachesBothEnds) {
  const fovea::GridGeometry g({0.0, 0.0}, 1.0, 100, 100);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(0, 99);
  for (int k = 0; k < 1000; ++k) {
    const fovea::CellIndex a(coordinate(rng), coordinate(rng));
    const fovea::CellIndex b(coordinate(rng), coordinate(rng));
    const Cells cells = traverse(g, a, b);
    ASSERT_EQ(cells.front(), std::make_pair(a.x(), a.y()));
    ASSERT_EQ(cells.back(), std::make_pair(b.x(), b.y()));
    ASSERT_EQ(static_cast<int>(cells.size()), std::max(std::abs(b.x() - a.x()), std::abs(b.y() - a.y())) + 1);
    for (std::size_t i = 1; i < cells.size(); ++i) {
      ASSERT_LE(std::abs(cells[i].first - cells[i - 1].first), 1);
      ASSERT_LE(std::abs(cells[i].second - cells[i - 1].second), 1);
    }
  }
}

TEST(GaussianStamp, MassWithinThreeSigmaAndShape) {
  // sigma_x = 0.2 m, sigma_y = 0.1 m, rotated by 30 degrees, on 1 cm cells.
  const fovea::GridGeometry g({-2.0, -2.0}, 0.01, 400, 400);
  const double angle = 0.5235987755982988;
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Eigen::Matrix2d covariance = rotation * Eigen::Vector2d(0.04, 0.01).asDiagonal() * rotation.transpose();
  const Eigen::Vector2d mean(0.303, -0.117);
  const fovea::GaussianStamp stamp(mean, covariance, 3.0);
  ASSERT_TRUE(stamp.valid());
  double mass = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  double maxWeight = 0.0;
  std::set<std::pair<int, int>> seen;
  stamp.visit(g, [&](int c, int r, double w, double m) {
    ASSERT_TRUE(seen.insert({c, r}).second) << "cell visited twice";
    const Eigen::Vector2d p = g.centreOf({c, r});
    ASSERT_LE(stamp.squaredMahalanobis(p), 9.0 + 1e-9);
    ASSERT_NEAR(w, std::exp(-0.5 * stamp.squaredMahalanobis(p)), 1e-12);
    mass += m;
    first += m * p;
    second += m * p * p.transpose();
    maxWeight = std::max(maxWeight, w);
  });
  // Mass of a 2D Gaussian within Mahalanobis radius 3: 1 - exp(-4.5).
  EXPECT_NEAR(mass, 1.0 - std::exp(-4.5), 2e-3);
  EXPECT_TRUE((first / mass).isApprox(mean, 1e-3));
  const Eigen::Matrix2d spread = second / mass - (first / mass) * (first / mass).transpose();
  // The truncated Gaussian's covariance is (1 - 4.5 exp(-4.5) / (1 - exp(-4.5))) of the full one.
  const double truncation = 1.0 - 4.5 * std::exp(-4.5) / (1.0 - std::exp(-4.5));
  EXPECT_TRUE(spread.isApprox(truncation * covariance, 2e-2)) << spread;
  EXPECT_GT(maxWeight, 0.99);
  // Every cell centre within the ellipse is visited: count them by brute force.
  std::size_t inside = 0;
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.columns(); ++c)
      if (stamp.squaredMahalanobis(g.centreOf({c, r})) <= 9.0) ++inside;
  EXPECT_EQ(seen.size(), inside);
}

TEST(GaussianStamp, VisitsExactlyTheCentresInsideAnyEllipse) {
  // Random means, scales, orientations and correlations up to 0.999 (thin, tilted ellipses), on
  // a grid the ellipses overlap: the visited cells are the brute-force set of centres within
  // the Mahalanobis radius (plus the mean's cell), each once, with weight exp(-d^2 / 2).
  const fovea::GridGeometry g({-1.0, -0.5}, 0.05, 40, 30);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> position(-1.3, 1.3);
  std::uniform_real_distribution<double> logSigma(std::log(0.005), std::log(0.5));
  std::uniform_real_distribution<double> correlation(-0.999, 0.999);
  std::uniform_real_distribution<double> sigmas(1.0, 5.0);
  for (int k = 0; k < 500; ++k) {
    const double sx = std::exp(logSigma(rng));
    const double sy = std::exp(logSigma(rng));
    const double rho = correlation(rng);
    Eigen::Matrix2d covariance;
    covariance << sx * sx, rho * sx * sy, rho * sx * sy, sy * sy;
    const fovea::GaussianStamp stamp({position(rng), position(rng)}, covariance, sigmas(rng));
    ASSERT_TRUE(stamp.valid());
    std::set<std::pair<int, int>> seen;
    stamp.visit(g, [&](int c, int r, double w, double) {
      ASSERT_TRUE(g.contains(fovea::CellIndex(c, r)));
      ASSERT_TRUE(seen.insert({c, r}).second) << "cell visited twice";
      ASSERT_NEAR(w, stamp.weight(g.centreOf({c, r})), 1e-12);
    });
    std::set<std::pair<int, int>> expected;
    std::vector<std::pair<int, int>> rim;  // centres within rounding of the rim may go either way
    const double radius2 = stamp.sigmas() * stamp.sigmas();
    for (int r = 0; r < g.rows(); ++r) {
      for (int c = 0; c < g.columns(); ++c) {
        const double d2 = stamp.squaredMahalanobis(g.centreOf({c, r}));
        if (std::abs(d2 - radius2) < 1e-9 * radius2) {
          rim.emplace_back(c, r);
        } else if (d2 <= radius2) {
          expected.insert({c, r});
        }
      }
    }
    const fovea::CellIndex meanCell = g.cellOf(stamp.mean());
    if (g.contains(meanCell)) expected.insert({meanCell.x(), meanCell.y()});
    for (const auto& cell : rim) {
      seen.erase(cell);
      expected.erase(cell);
    }
    ASSERT_EQ(seen, expected) << "stamp " << k;
  }
}

TEST(GaussianStamp, NarrowGaussianStillMarksItsCellAndBadCovarianceNothing) {
  const fovea::GridGeometry g({0.0, 0.0}, 0.1, 10, 10);
  std::vector<std::pair<int, int>> cells;
  fovea::GaussianStamp({0.201, 0.399}, Eigen::Matrix2d::Identity() * 1e-8, 3.0).visit(g, [&](int c, int r, double, double) {
    cells.emplace_back(c, r);
  });
  EXPECT_EQ(cells, (std::vector<std::pair<int, int>>{{2, 3}}));
  int visits = 0;
  Eigen::Matrix2d nan = Eigen::Matrix2d::Identity();
  nan(0, 1) = std::nan("");
  fovea::GaussianStamp({0.5, 0.5}, nan, 3.0).visit(g, [&](int, int, double, double) { ++visits; });
  fovea::GaussianStamp({0.5, 0.5}, -Eigen::Matrix2d::Identity(), 3.0).visit(g, [&](int, int, double, double) { ++visits; });
  fovea::GaussianStamp({1e12, 0.5}, Eigen::Matrix2d::Identity(), 3.0).visit(g, [&](int, int, double, double) { ++visits; });
  EXPECT_EQ(visits, 0);
}

TEST(GaussianStamp, ClipsToTheGrid) {
  const fovea::GridGeometry g({0.0, 0.0}, 0.1, 10, 10);
  int visits = 0;
  fovea::GaussianStamp({0.0, 0.0}, Eigen::Matrix2d::Identity() * 0.01, 3.0).visit(g, [&](int c, int r, double, double) {
    EXPECT_TRUE(g.contains(fovea::CellIndex(c, r)));
    ++visits;
  });
  // A quarter of the disc of radius 0.3 m: the centres (0.05 + 0.1 i, 0.05 + 0.1 j) within 0.3 m.
  int expected = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      if (std::hypot(0.05 + 0.1 * i, 0.05 + 0.1 * j) <= 0.3) ++expected;
  EXPECT_EQ(visits, expected);
}

}  // namespace
