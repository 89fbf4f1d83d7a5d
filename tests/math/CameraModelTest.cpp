#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fovea/math/CameraModel.h"
#include "fovea/math/Rotation.h"

using fovea::CameraModel;
using fovea::Pose3;
constexpr double kPi = std::numbers::pi;

namespace {
// 90 deg horizontal field of view at 640 x 480: f = 320 px exactly.
CameraModel camera90() { return CameraModel(640, 480, kPi / 2); }
Pose3 cameraAt(double height, double pitch) { return {fovea::rotationY(pitch), Eigen::Vector3d(0.0, 0.0, height)}; }

double signedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double a = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % polygon.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}
}  // namespace

TEST(CameraModel, IntrinsicsFromFieldOfView) {
  const CameraModel c = camera90();
  EXPECT_NEAR(c.focalLength(), 320.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.cx(), 320.0);
  EXPECT_DOUBLE_EQ(c.cy(), 240.0);
  EXPECT_NEAR(c.verticalFov(), 2.0 * std::atan(0.75), 1e-12);
}

TEST(CameraModel, PixelRayRoundTrip) {
  const CameraModel c = camera90();
  const Eigen::Vector3d centre = c.pixelToRay({320.0, 240.0});
  EXPECT_TRUE(centre.isApprox(Eigen::Vector3d(1.0, 0.0, 0.0)));
  // The left image border is 45 deg to the left (+y), the top border 36.87 deg up.
  EXPECT_TRUE(c.pixelToRay({0.0, 240.0}).isApprox(Eigen::Vector3d(1.0, 1.0, 0.0)));
  EXPECT_TRUE(c.pixelToRay({320.0, 0.0}).isApprox(Eigen::Vector3d(1.0, 0.0, 0.75)));
  const Eigen::Vector2d pixel(123.25, 401.5);
  const auto back = c.rayToPixel(3.0 * c.pixelToRay(pixel));
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->x(), pixel.x(), 1e-9);
  EXPECT_NEAR(back->y(), pixel.y(), 1e-9);
  EXPECT_FALSE(c.rayToPixel(Eigen::Vector3d(-1.0, 0.0, 0.0)));
}

TEST(CameraModel, GroundPointOfCameraPitchedDown45Degrees) {
  const CameraModel c = camera90();
  const Pose3 pose = cameraAt(1.0, kPi / 4);
  const auto centre = c.groundPoint(pose, {320.0, 240.0});
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 1.0, 1e-12);
  EXPECT_NEAR(centre->y(), 0.0, 1e-12);
  // Bottom centre: depression 45 deg + atan(0.75), tan = (1 + 0.75) / (1 - 0.75) = 7.
  const auto bottom = c.groundPoint(pose, {320.0, 480.0});
  ASSERT_TRUE(bottom);
  EXPECT_NEAR(bottom->x(), 1.0 / 7.0, 1e-12);
  // A point left of the centre column lands left (+y) on the ground.
  EXPECT_GT(c.groundPoint(pose, {100.0, 300.0})->y(), 0.0);
  // Projection of the ground point returns the pixel.
  const auto pixel = c.project(pose, Eigen::Vector3d(bottom->x(), bottom->y(), 0.0));
  ASSERT_TRUE(pixel);
  EXPECT_NEAR(pixel->y(), 480.0, 1e-9);
  EXPECT_FALSE(c.groundPoint(cameraAt(1.0, 0.0), {320.0, 200.0}));
}

TEST(CameraModel, HorizonOfLevelAndPitchedCamera) {
  const CameraModel c = camera90();
  const auto level = c.horizon(cameraAt(0.5, 0.0));
  EXPECT_NEAR(*level.rowAt(0.0), 240.0, 1e-9);
  EXPECT_NEAR(*level.rowAt(640.0), 240.0, 1e-9);
  // Looking down by 0.3 rad lifts the horizon by f * tan(0.3) = 98.99 px.
  const auto pitched = c.horizon(cameraAt(0.5, 0.3));
  EXPECT_NEAR(*pitched.rowAt(320.0), 141.0124, 1e-4);
  EXPECT_TRUE(pitched.belowHorizon(320.0, 300.0));
  EXPECT_FALSE(pitched.belowHorizon(320.0, 100.0));
}

TEST(CameraModel, HorizonOfRolledCameraIsTiltedAndLiesOnGroundParallelRays) {
  const CameraModel c = camera90();
  // Rolled by +0.2 rad (left side up): the left of the image looks higher, so the horizon sits lower there.
  const Pose3 pose(fovea::rotationX(0.2), Eigen::Vector3d(0.0, 0.0, 0.5));
  const auto h = c.horizon(pose);
  EXPECT_NEAR(*h.rowAt(0.0) - *h.rowAt(640.0), 640.0 * std::tan(0.2), 1e-9);
  for (double u : {0.0, 200.0, 640.0}) {
    const Eigen::Vector3d ray = pose.rotation * c.pixelToRay({u, *h.rowAt(u)});
    EXPECT_NEAR(ray.z(), 0.0, 1e-12);
  }
}

TEST(CameraModel, FieldOfViewPolygonIsTheExactTrapezoidWhenInRange) {
  const CameraModel c = camera90();
  const auto polygon = c.fieldOfViewPolygon(cameraAt(1.0, kPi / 4), 20.0);
  ASSERT_EQ(polygon.size(), 4u);
  // Top corners: depression 45 - 36.87 deg, 7 m ahead, 5.657 m to the side; bottom: 1/7 m ahead, 0.808 m.
  EXPECT_NEAR(polygon[0].x(), 7.0, 1e-9);
  EXPECT_NEAR(polygon[0].y(), 4.0 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(polygon[1].x(), 1.0 / 7.0, 1e-9);
  EXPECT_NEAR(polygon[1].y(), 0.808122, 1e-6);
  EXPECT_NEAR(polygon[2].y(), -0.808122, 1e-6);
  EXPECT_NEAR(polygon[3].y(), -4.0 * std::sqrt(2.0), 1e-9);
  const double area = 0.5 * (8.0 * std::sqrt(2.0) + 2 * 0.808122) * (7.0 - 1.0 / 7.0);
  EXPECT_NEAR(signedArea(polygon), area, 1e-4);  // positive: counter-clockwise seen from above
}

TEST(CameraModel, FieldOfViewPolygonIsClippedAtMaxDistance) {
  const CameraModel c = camera90();
  const Pose3 pose = cameraAt(1.0, kPi / 4);
  const auto polygon = c.fieldOfViewPolygon(pose, 3.0);
  ASSERT_GT(polygon.size(), 4u);
  double farthest = 0.0;
  for (const auto& p : polygon) farthest = std::max(farthest, p.norm());
  EXPECT_NEAR(farthest, 3.0, 1e-9);
  EXPECT_GT(signedArea(polygon), 0.0);
  EXPECT_LT(signedArea(polygon), 0.5 * 3.0 * 3.0 * kPi);  // inside the half disc ahead
  // The near corners are within range and stay exact.
  EXPECT_NEAR(polygon[16].x(), 1.0 / 7.0, 1e-9);
  EXPECT_NEAR(polygon[16].y(), 0.808122, 1e-6);
  // A level camera sees the ground up to the horizon: the far side is clipped, the near side is real.
  const auto level = c.fieldOfViewPolygon(cameraAt(1.0, 0.0), 5.0);
  ASSERT_FALSE(level.empty());
  double nearest = 1e9;
  for (const auto& p : level) nearest = std::min(nearest, p.x());
  EXPECT_NEAR(nearest, 1.0 / 0.75, 1e-9);  // bottom border 36.87 deg down from 1 m height
  // Looking up, no ground is visible.
  EXPECT_TRUE(c.fieldOfViewPolygon(cameraAt(1.0, -1.2), 5.0).empty());
}

TEST(CameraModel, GroundSigmaFromAngularUncertainty) {
  const auto s = CameraModel::groundSigma(0.5, 1.0, 0.02, 0.04);
  EXPECT_NEAR(s.radial, 0.0520906, 1e-6);
  EXPECT_NEAR(s.lateral, 0.0400213, 1e-6);
  // Far away the tilt error can reach the horizon: no bound on the distance.
  EXPECT_TRUE(std::isinf(CameraModel::groundSigma(0.5, 30.0, 0.02, 0.04).radial));
}
