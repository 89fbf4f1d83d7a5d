// The Evaluator's recall for obstacles outside the robot's own view (EvaluationMetrics::unseen,
// docs/evaluation.md "unseen"): what a map gains from teammates' reports.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "representations/evaluation/EvaluationMetrics.h"
#include "representations/platform/GroundTruth.h"

/// Follows, per true opponent robot and obstacle pole, when the own camera last saw its foot, and
/// scores the map's matches of those not seen within the window.
class UnseenRecall {
 public:
  /// Once per cycle, before the warm-up too (the history counts): marks the objects whose foot
  /// point facing the camera lies inside the true field-of-view polygon, unoccluded by the other
  /// objects (the coverage rule of Evaluator.cpp).
  void observe(const GroundTruth& truth, const std::vector<Eigen::Vector2d>& fieldOfView, double now);

  /// After the map was scored: `matched[k]` says whether the k-th object of trueObjects() (other
  /// robots first, then obstacles, as GroundTruth lists them) had a reported obstacle this cycle.
  /// Teammates are left out: TeammateObstacleMapper lays them from their own messages.
  void score(const GroundTruth& truth, const std::vector<std::uint8_t>& matched, double now, double window,
             UnseenMetrics& out);

 private:
  std::vector<double> lastSeen_;  ///< s, per robot then obstacle of GroundTruth; -inf: never
  std::vector<GroundTruthObject> occluders_;
  std::uint64_t unseen_ = 0;
  std::uint64_t matched_ = 0;
};
