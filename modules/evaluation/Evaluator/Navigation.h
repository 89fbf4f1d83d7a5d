// The navigation metrics of the Evaluator (docs/evaluation.md "navigation"): collisions of the
// robot's cylinder with the true robots and obstacles, the time to the first ball contact, the
// path walked against the shortest collision-free path on the true map, and how much of the
// planned path's corridor the camera saw lately.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "Scoring.h"
#include "fovea/math/Grid.h"
#include "representations/behavior/Path.h"
#include "representations/evaluation/EvaluationMetrics.h"
#include "representations/platform/GroundTruth.h"

/// The Evaluator's own definitions; none is shared with a cognition module.
struct NavigationSettings {
  /// m beyond the robot's cylinder at which the ball counts as reached: a foot's length in front
  /// of the body and the last step's length (assumption; chosen knowing that the striker stops
  /// about 0.1 m short of the ball, docs/experiments.md's fitted values).
  double ballReach = 0.15;
  double mapCellSize = 0.05;   ///< m, the true map's grid for the shortest path
  double corridorWidth = 0.2;  ///< m each side of the planned path
  double corridorAhead = 1.5;  ///< m along the path from the robot (the front metric's reach)
  double corridorNear = 0.2;   ///< m: corridor cells nearer the true robot are under it, left out
  double window = 2.0;         ///< s a corridor cell counts as seen
};

class Navigation {
 public:
  /// Every cycle from the first: collisions, ball contact and the distance walked. The first call
  /// fixes the start and computes the shortest path on the true map of that moment.
  /// Each contact is put down to its cause (NavigationMetrics): from the closing speeds of the
  /// robot and the object since the previous cycle, and `path` (none: not classified by path).
  void observe(const std::vector<TrueObject>& objects, const GroundTruth& truth, double robotRadius, double now,
               const fovea::GridGeometry& carpet, const NavigationSettings& settings, NavigationMetrics& out,
               const Path* path = nullptr);

  /// One scored cycle (after the warm-up): the share of the corridor along `path` whose coverage
  /// cells (`coverage`, `lastSeen` per cell in s) were seen within the window.
  void scorePath(const Path& path, const GroundTruth& truth, const fovea::GridGeometry& coverage,
                 const std::vector<double>& lastSeen, double now, const NavigationSettings& settings,
                 NavigationMetrics& out);

  /// m: the shortest collision-free way from `start` until the robot's centre is within `reach`
  /// of `ball`, on `carpet` with every object's circle grown by `robotRadius` blocked (Theta*,
  /// fovea::findGridPath). Negative when no way exists.
  static double shortestPath(const std::vector<TrueObject>& objects, const Eigen::Vector2d& start,
                             const Eigen::Vector2d& ball, double reach, double robotRadius,
                             const fovea::GridGeometry& carpet);

 private:
  void classify(const TrueObject& object, std::size_t index, const Eigen::Vector2d& position, double now,
                const Path* path, NavigationMetrics& out) const;

  bool started_ = false;
  double previousTime_ = 0.0;
  double startTime_ = 0.0;
  Eigen::Vector2d previousPosition_ = Eigen::Vector2d::Zero();
  std::vector<std::uint8_t> inContact_;           ///< per object of the previous cycle
  std::vector<Eigen::Vector2d> previousObjects_;  ///< m, per object: its position in the previous cycle
  std::uint64_t pathCycles_ = 0;
  double pathShareSum_ = 0.0;
  std::vector<std::uint8_t> marked_;  ///< per coverage cell: in this cycle's corridor
  std::vector<std::size_t> corridor_;
};
