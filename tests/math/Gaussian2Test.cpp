#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fovea/math/Gaussian2.h"

using fovea::Gaussian2;
constexpr double kPi = std::numbers::pi;

TEST(Gaussian2, MahalanobisDistanceScalesByStandardDeviation) {
  const Gaussian2 g({1.0, 1.0}, Eigen::Vector2d(4.0, 1.0).asDiagonal());
  EXPECT_NEAR(g.mahalanobis({3.0, 1.0}), 1.0, 1e-12);
  EXPECT_NEAR(g.mahalanobis({1.0, 2.0}), 1.0, 1e-12);
  EXPECT_NEAR(g.squaredMahalanobis({3.0, 2.0}), 2.0, 1e-12);
  EXPECT_NEAR(g.density({1.0, 1.0}), 1.0 / (2.0 * kPi * 2.0), 1e-12);
}

TEST(Gaussian2, EllipseAxesOfRotatedCovariance) {
  const Eigen::Matrix2d cov = Gaussian2::covarianceFromAxes(kPi / 4, 2.0, 0.5);
  EXPECT_NEAR(cov(0, 0), 0.5 * (4.0 + 0.25), 1e-12);
  EXPECT_NEAR(cov(0, 1), 0.5 * (4.0 - 0.25), 1e-12);
  const auto axes = Gaussian2({0.0, 0.0}, cov).axes();
  EXPECT_NEAR(axes.major, 2.0, 1e-12);
  EXPECT_NEAR(axes.minor, 0.5, 1e-12);
  EXPECT_NEAR(axes.angle, kPi / 4, 1e-12);
  EXPECT_NEAR(axes.majorAxis.dot(axes.minorAxis), 0.0, 1e-12);
  // One standard deviation along the major axis is Mahalanobis distance 1.
  EXPECT_NEAR(Gaussian2({0.0, 0.0}, cov).mahalanobis(2.0 * axes.majorAxis), 1.0, 1e-9);
}

TEST(Gaussian2, DegenerateCovarianceStaysFinite) {
  const Gaussian2 g({0.0, 0.0}, Eigen::Matrix2d::Zero());
  EXPECT_TRUE(std::isfinite(g.mahalanobis({0.1, 0.0})));
  EXPECT_GT(g.mahalanobis({0.1, 0.0}), 100.0);
  const Gaussian2 nan({0.0, 0.0}, Eigen::Matrix2d::Constant(std::nan("")));
  EXPECT_TRUE(std::isfinite(nan.mahalanobis({0.1, 0.0})));
  EXPECT_LT(nan.density({0.0, 0.0}), 1e-6);
}
