#include "ClusterEstimate.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "fovea/math/Angle.h"

namespace self_locator {

void estimateClusterPose(const std::vector<Particle>& particles, double recency, const SelfLocatorParameters& params,
                         RobotPose& pose) {
  // The ancestry holding the most weight; ids are few after resampling, so a sort is cheap.
  std::vector<std::pair<std::uint64_t, double>> totals;
  totals.reserve(particles.size());
  for (const Particle& p : particles) totals.emplace_back(p.ancestry, p.weight);
  std::sort(totals.begin(), totals.end());
  std::uint64_t best = totals.front().first;
  double bestWeight = 0.0;
  for (std::size_t i = 0; i < totals.size();) {
    double w = 0.0;
    std::size_t j = i;
    for (; j < totals.size() && totals[j].first == totals[i].first; ++j) w += totals[j].second;
    if (w > bestWeight) {
      bestWeight = w;
      best = totals[i].first;
    }
    i = j;
  }

  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double sinSum = 0.0;
  double cosSum = 0.0;
  for (const Particle& p : particles) {
    if (p.ancestry != best) continue;
    mean += p.weight * p.pose.translation();
    sinSum += p.weight * std::sin(p.pose.theta);
    cosSum += p.weight * std::cos(p.pose.theta);
  }
  if (!(bestWeight > 0.0)) return;
  mean /= bestWeight;
  const double theta = std::atan2(sinSum, cosSum);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Particle& p : particles) {
    if (p.ancestry != best) continue;
    const Eigen::Vector3d e(p.pose.x - mean.x(), p.pose.y - mean.y(), fovea::angleDifference(p.pose.theta, theta));
    covariance += p.weight * e * e.transpose();
  }
  covariance /= bestWeight;
  // A cluster of copies of one sample has no spread; keep the covariance positive definite.
  covariance += Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();

  pose.x = mean.x();
  pose.y = mean.y();
  pose.theta = fovea::normalizeAngle(theta);
  pose.covariance = covariance;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance.topLeftCorner<2, 2>());
  pose.positionEigenvalues = eigen.eigenvalues().reverse();
  pose.positionEigenvectors.col(0) = eigen.eigenvectors().col(1);
  pose.positionEigenvectors.col(1) = eigen.eigenvectors().col(0);
  pose.validity = std::clamp(bestWeight, 0.0, 1.0) * recency;
  pose.valid = pose.validity >= params.minValidity &&
               std::sqrt(pose.positionEigenvalues.x()) <= params.maxPositionDeviation &&
               std::sqrt(covariance(2, 2)) <= params.maxHeadingDeviation;
}

}  // namespace self_locator
