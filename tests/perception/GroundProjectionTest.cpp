#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "SimulatedWorld.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/GroundProjection.h"
#include "fovea/math/Rotation.h"
#include "representations/platform/RobotDescription.h"

namespace {

fovea::Pose3 cameraPose(double pan, double tilt) {
  RobotDescription robot;
  robot.head.neckOffset = {0.0, 0.0, 0.5};
  robot.head.cameraOffset = {0.03, 0.0, 0.05};
  return fovea::SimulatedWorld::cameraPose(robot, fovea::Pose2(), 0.0, 0.0, pan, tilt);
}

TEST(GroundProjection, ImageAndGroundRoundTrip) {
  const fovea::CameraModel camera(640, 480, 1.1345);
  const fovea::Pose3 pose = cameraPose(0.3, 0.4);
  for (const Eigen::Vector2d& ground : {Eigen::Vector2d(1.0, 0.3), Eigen::Vector2d(2.0, 0.8), Eigen::Vector2d(1.5, 0.0)}) {
    for (const double height : {0.0, 0.0325}) {
      const auto pixel = fovea::groundToImage(camera, pose, ground, height);
      ASSERT_TRUE(pixel);
      const auto back = fovea::imageToGround(camera, pose, *pixel, height);
      ASSERT_TRUE(back);
      EXPECT_LT((*back - ground).norm(), 1e-9);
    }
  }
  // Above the horizon, at the camera's height or with NaN there is no ground point.
  EXPECT_FALSE(fovea::imageToGround(camera, cameraPose(0.0, 0.0), {320.0, 100.0}));
  EXPECT_FALSE(fovea::imageToGround(camera, pose, {320.0, 400.0}, 1.0));
  EXPECT_FALSE(fovea::imageToGround(camera, pose, {std::nan(""), 400.0}));
}

struct Moments {
  double radial = 0.0;   // m, standard deviation along the bearing
  double lateral = 0.0;  // m, across it
};

// Monte Carlo: perturb the camera's elevation (about its own y axis) and azimuth (about the
// vertical) by normal angles and project the same pixel again.
Moments monteCarlo(const fovea::CameraModel& camera, const fovea::Pose3& pose, const Eigen::Vector2d& ground, double sigmaTilt,
                   double sigmaPan) {
  const auto pixel = fovea::groundToImage(camera, pose, ground);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> tilt(0.0, sigmaTilt), pan(0.0, sigmaPan);
  const Eigen::Vector2d foot = pose.translation.head<2>();
  const Eigen::Vector2d along = (ground - foot).normalized();
  const Eigen::Vector2d across(-along.y(), along.x());
  std::vector<double> r, l;
  for (int i = 0; i < 20000; ++i) {
    fovea::Pose3 p = pose;
    p.rotation = fovea::rotationZ(pan(rng)) * pose.rotation * fovea::rotationY(tilt(rng));
    const auto g = fovea::imageToGround(camera, p, *pixel);
    if (!g) continue;
    r.push_back((*g - ground).dot(along));
    l.push_back((*g - ground).dot(across));
  }
  auto sd = [](const std::vector<double>& x) {
    double m = 0.0, s = 0.0;
    for (double v : x) m += v;
    m /= x.size();
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / (x.size() - 1));
  };
  return {sd(r), sd(l)};
}

TEST(GroundProjection, CovarianceMatchesMonteCarloOfTheAngles) {
  const fovea::CameraModel camera(640, 480, 1.1345);
  for (const double pan : {0.0, 0.6}) {
    for (const double d : {1.0, 2.0, 3.0}) {
      const fovea::Pose3 pose = cameraPose(pan, std::atan2(0.55, d));
      const Eigen::Vector2d foot = pose.translation.head<2>();
      const Eigen::Vector2d ground = foot + d * Eigen::Vector2d(std::cos(pan + 0.1), std::sin(pan + 0.1));
      const Eigen::Matrix2d c = fovea::groundPointCovariance(pose, ground, 0.02, 0.04);
      const Moments mc = monteCarlo(camera, pose, ground, 0.02, 0.04);
      const Eigen::Vector2d along = (ground - foot).normalized();
      const Eigen::Vector2d across(-along.y(), along.x());
      const double radial = std::sqrt(along.dot(c * along));
      const double lateral = std::sqrt(across.dot(c * across));
      EXPECT_NEAR(along.dot(c * across), 0.0, 1e-12) << "axes aligned with the bearing";
      // The closed form takes the far side of the skewed radial error: a little above the
      // sampled standard deviation, never far from it up to 3 m.
      EXPECT_GT(radial, 0.95 * mc.radial) << d;
      EXPECT_LT(radial, 1.25 * mc.radial) << d;
      EXPECT_NEAR(lateral, mc.lateral, 0.06 * mc.lateral) << d;
    }
  }
}

TEST(GroundProjection, FarPointsAreConservativeAndTheHorizonIsCapped) {
  const fovea::CameraModel camera(640, 480, 1.1345);
  const fovea::Pose3 pose = cameraPose(0.0, 0.1);
  const Eigen::Vector2d ground(6.0, 0.0);
  const Eigen::Matrix2d c = fovea::groundPointCovariance(pose, ground, 0.02, 0.04);
  const Moments mc = monteCarlo(camera, pose, ground, 0.02, 0.04);
  const double h = pose.translation.z();
  const double d = 6.0 - pose.translation.x();
  EXPECT_GT(std::sqrt(c(0, 0)), mc.radial * 0.9);
  EXPECT_GT(std::sqrt(c(0, 0)), 1.2 * (h * h + d * d) / h * 0.02) << "the linearisation underestimates far away";
  // A tilt error as large as the depression angle would lift the ray over the horizon.
  const Eigen::Matrix2d capped = fovea::groundPointCovariance(pose, {40.0, 0.0}, 0.02, 0.04);
  EXPECT_TRUE(capped.allFinite());
  EXPECT_DOUBLE_EQ(capped(0, 0), fovea::kMaxGroundSigma * fovea::kMaxGroundSigma);
  const Eigen::Matrix2d bad = fovea::groundPointCovariance(pose, {std::nan(""), 0.0}, 0.02, 0.04);
  EXPECT_TRUE(bad.allFinite());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(fovea::groundPointCovariance(pose, pose.translation.head<2>(), 0.02, 0.04))
                .eigenvalues()
                .minCoeff(),
            0.0);
}

TEST(GroundProjection, ApparentDiameterShrinksWithRange) {
  const fovea::CameraModel camera(640, 480, 1.1345);
  const fovea::Pose3 pose = cameraPose(0.0, 0.3);
  const auto near = fovea::groundToImage(camera, pose, {1.0, 0.0}, 0.0325);
  const auto far = fovea::groundToImage(camera, pose, {3.0, 0.0}, 0.0325);
  const double range = (Eigen::Vector3d(1.0, 0.0, 0.0325) - pose.translation).norm();
  EXPECT_NEAR(fovea::apparentDiameter(camera, pose, *near, 0.065, 0.0325), camera.focalLength() * 0.065 / range, 1e-9);
  EXPECT_GT(fovea::apparentDiameter(camera, pose, *near, 0.065, 0.0325), 2.5 * fovea::apparentDiameter(camera, pose, *far, 0.065, 0.0325));
  EXPECT_EQ(fovea::apparentDiameter(camera, pose, {320.0, 0.0}, 0.065, 0.0325), 0.0);
}

}  // namespace
