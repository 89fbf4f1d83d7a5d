#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fovea/math/Angle.h"
#include "fovea/math/Grid.h"
#include "fovea/math/PolygonFill.h"
#include "fovea/math/Pose2.h"
#include "fovea/math/Pose3.h"
#include "fovea/math/Rotation.h"

using fovea::Pose2;
using fovea::Pose3;
constexpr double kPi = std::numbers::pi;

TEST(Angle, NormalizesIntoHalfOpenInterval) {
  EXPECT_NEAR(fovea::normalizeAngle(2 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(fovea::normalizeAngle(-2 * kPi - 0.1), -0.1, 1e-12);
  EXPECT_NEAR(fovea::normalizeAngle(3 * kPi), -kPi, 1e-12);
  EXPECT_NEAR(fovea::normalizeAngle(kPi), -kPi, 1e-12);
  EXPECT_NEAR(fovea::angleDifference(-3.0, 3.0), 2 * kPi - 6.0, 1e-12);
}

TEST(Pose2, ComposesRotationThenTranslation) {
  const Pose2 a(1.0, 0.0, kPi / 2);
  const Pose2 b(1.0, 0.0, 0.0);
  const Pose2 c = a * b;  // one metre ahead of a, which faces +y
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, 1.0, 1e-12);
  EXPECT_NEAR(c.theta, kPi / 2, 1e-12);
  const Eigen::Vector2d p = Pose2(1.0, 2.0, kPi / 2) * Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

TEST(Pose2, InverseUndoesThePose) {
  const Pose2 a(0.3, -1.2, 2.5);
  const Pose2 i = a.inverse() * a;
  EXPECT_NEAR(i.x, 0.0, 1e-12);
  EXPECT_NEAR(i.y, 0.0, 1e-12);
  EXPECT_NEAR(i.theta, 0.0, 1e-12);
  // A field point seen from a robot at (1, 1) facing -x lies behind it for x > 1.
  const Eigen::Vector2d local = Pose2(1.0, 1.0, kPi).inverse() * Eigen::Vector2d(2.0, 1.0);
  EXPECT_NEAR(local.x(), -1.0, 1e-12);
  EXPECT_NEAR(local.y(), 0.0, 1e-12);
  const Eigen::Vector3d h = a.matrix() * Eigen::Vector3d(1.0, 0.0, 1.0);
  const Eigen::Vector2d direct = a * Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(h.x(), direct.x(), 1e-12);
  EXPECT_NEAR(h.y(), direct.y(), 1e-12);
}

TEST(Rotation, PositivePitchLooksDown) {
  const Eigen::Vector3d forward = fovea::rotationY(0.1) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(forward.z(), -std::sin(0.1), 1e-12);
  const Eigen::Vector3d left = fovea::rotationZ(kPi / 2) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(left.y(), 1.0, 1e-12);
}

TEST(Rotation, RollPitchYawRoundTrip) {
  const Eigen::Vector3d rpy = fovea::rollPitchYaw(fovea::rotationFromRollPitchYaw(0.1, -0.4, 2.0));
  EXPECT_NEAR(rpy.x(), 0.1, 1e-12);
  EXPECT_NEAR(rpy.y(), -0.4, 1e-12);
  EXPECT_NEAR(rpy.z(), 2.0, 1e-12);
}

TEST(Pose3, ComposeAndInverse) {
  const Pose3 a(fovea::rotationZ(kPi / 2), Eigen::Vector3d(1.0, 0.0, 0.5));
  const Eigen::Vector3d p = a * Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 1.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.5, 1e-12);
  const Pose3 i = a.inverse() * a;
  EXPECT_TRUE(i.rotation.isIdentity(1e-12));
  EXPECT_TRUE(i.translation.isZero(1e-12));
  // translated() moves along the pose's own axes.
  const Eigen::Vector3d t = a.translated(Eigen::Vector3d(2.0, 0.0, 0.0)).translation;
  EXPECT_NEAR(t.x(), 1.0, 1e-12);
  EXPECT_NEAR(t.y(), 2.0, 1e-12);
}

TEST(PolygonFill, SpansHoldExactlyTheCellCentresInsideByTheEvenOddRule) {
  // A concave "U" (two prongs on one bar) on 0.1 m cells: rows crossing the prongs have two spans.
  const fovea::GridGeometry grid({-1.0, -1.0}, 0.1, 20, 20);
  const std::vector<Eigen::Vector2d> u = {{-0.6, -0.6}, {0.6, -0.6},  {0.6, 0.6},  {0.2, 0.6},
                                          {0.2, -0.2},  {-0.2, -0.2}, {-0.2, 0.6}, {-0.6, 0.6}};
  std::vector<fovea::CellSpan> spans;
  fovea::fillPolygon(grid, u, {0, 0}, {19, 19}, spans);
  std::vector<int> filled(grid.cellCount(), 0);
  for (const fovea::CellSpan& s : spans)
    for (int c = s.first; c <= s.last; ++c) ++filled[grid.index(c, s.row)];
  for (std::size_t i = 0; i < grid.cellCount(); ++i) {
    const Eigen::Vector2d p = grid.centreOf(grid.cellAt(i));
    const bool bar = std::abs(p.x()) < 0.6 && p.y() > -0.6 && p.y() < -0.2;
    const bool prong = std::abs(p.x()) > 0.2 && std::abs(p.x()) < 0.6 && p.y() > -0.6 && p.y() < 0.6;
    EXPECT_EQ(filled[i], bar || prong ? 1 : 0) << "cell centre " << p.transpose();
  }
  // The window clips: only columns 10..19 and rows 0..9.
  fovea::fillPolygon(grid, u, {10, 0}, {19, 9}, spans);
  for (const fovea::CellSpan& s : spans) {
    EXPECT_GE(s.first, 10);
    EXPECT_LE(s.row, 9);
  }
  fovea::fillPolygon(grid, {{0.0, 0.0}, {0.5, 0.5}}, {0, 0}, {19, 19}, spans);
  EXPECT_TRUE(spans.empty());
}
