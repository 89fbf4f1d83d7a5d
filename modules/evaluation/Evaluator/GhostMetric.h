// The Evaluator's ghost metric (EvaluationMetrics::ghosts, docs/experiments.md "ghosts").
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "representations/evaluation/EvaluationMetrics.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/platform/GroundTruth.h"

struct GhostSettings {
  double margin = 0.15;   ///< m beyond the target's radius that still counts as the target
  double occupied = 0.7;  ///< p above which a cell is occupied
  double awayAt = 0.0;    ///< s, when the head turns away from the target
};

/// Follows every cell of an occupancy layer while a target obstacle moves through the view
/// (ghosts: occupied after the target left, although seen again) and after the head turned away
/// (how long a known cell takes to become unknown).
class GhostMetric {
 public:
  /// Once per cycle at time `now`. The Evaluator runs before the mappers (it requires only
  /// platform inputs), so `layer` is the one of the previous cycle, at layer.time; `target` and
  /// `target` names the GroundTruth obstacle or robot (std::invalid_argument if there is none).
  void update(const OccupancyLayer& layer, const GroundTruth& truth, const std::string& target, double now,
              const GhostSettings& settings, GhostMetrics& out);

 private:
  struct Cell {
    double lastCovered = -1.0;  ///< s, last time the target stood on the cell; < 0: never
    double ghostFrom = -1.0;    ///< s, the target left while the cell stayed occupied; < 0: no open ghost
    double knownAt = -1.0;      ///< s, last observation when the head turned away; < 0: not known then
  };
  void follow(const OccupancyLayer& layer, const Eigen::Vector2d& target, double radius, const GhostSettings& settings);
  void turnAway(const OccupancyLayer& layer, double now);
  void closeGhost(double lifetime);

  std::vector<Cell> cells_;
  bool away_ = false;
  double followed_ = -1.0;  ///< s, the layer time last followed
  GhostMetrics figures_;
  double lifetimeSum_ = 0.0;
  double resetSum_ = 0.0;
  std::uint64_t resets_ = 0;
};
