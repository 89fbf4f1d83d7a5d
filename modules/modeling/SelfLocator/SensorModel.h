#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "SelfLocatorParameters.h"
#include "fovea/math/Pose2.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/platform/FieldDimensions.h"

namespace self_locator {

constexpr int kMaxCandidateIds = 4;  // a white post of unknown side may be any of four
constexpr int kMaxLandmarks = 32;    // landmark sets are bit masks

/// One post or pole seen this cycle, with the field landmarks it may be.
struct Observation {
  std::array<int, kMaxCandidateIds> ids{};
  int idCount = 0;
  double bearing = 0.0;   // rad
  double distance = 0.0;  // m
  double bearingSigma = 0.0;
  double distanceSigma = 0.0;
};

/// The sensor model (see SelfLocator.cpp): the field's landmarks, this cycle's observations
/// identified against them, and the likelihood of a pose given the observations.
class SensorModel {
 public:
  /// Landmark ids: the goals' left and right posts in field order, then the poles.
  void setField(const FieldDimensions& field);
  /// Replaces the observations with those of `percept`, merged and with their deviations.
  void collect(const LandmarkPercept& percept, const FieldDimensions& field, const SelfLocatorParameters& params);

  const std::vector<Observation>& observations() const { return observations_; }
  const Eigen::Vector2d& landmark(int id) const { return landmarks_[static_cast<std::size_t>(id)]; }

  /// Squared Mahalanobis distance of the observation from what `pose` predicts for landmark `id`.
  double squaredError(const fovea::Pose2& pose, const Observation& o, int id) const;
  /// The best-matching landmark of the observation for `pose` and its squared error.
  std::pair<int, double> bestMatch(const fovea::Pose2& pose, const Observation& o) const;
  /// Likelihood of all observations, and their geometric mean (comparable across counts).
  std::pair<double, double> likelihood(const fovea::Pose2& pose, const FieldDimensions& field,
                                       double outlierLikelihood) const;

 private:
  void add(Observation& o, const LandmarkObservation& seen, const SelfLocatorParameters& params);

  std::vector<Eigen::Vector2d> landmarks_;  // m, field frame
  std::vector<Observation> observations_;
};

}  // namespace self_locator
