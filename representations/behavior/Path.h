#pragma once

#include <Eigen/Core>
#include <cereal/types/vector.hpp>
#include <cstdint>
#include <vector>

#include "fovea/Representation.h"
#include "fovea/math/Pose2.h"
#include "fovea/math/Serialization.h"

/// A collision-free path from the robot to its NavigationTarget on the fused obstacle map,
/// from PathPlanner.
struct Path {
  bool valid = false;  ///< false: no target, or no path found this cycle nor a still-free old one
  /// m, field frame: the robot's position first, then the corners, then the target position.
  std::vector<Eigen::Vector2d> waypoints;
  /// The pose planned to: the NavigationTarget's, or, where that lies in an obstacle or cannot be
  /// reached, the nearest reachable position with the target's heading.
  fovea::Pose2 target;
  bool targetReachable = false;  ///< true if `target` is the requested pose itself
  /// true if the robot stands in an obstacle's blocked zone or a walker's predicted lane and the
  /// first segment steps out of it: to be walked at once, in any direction, not turned to first.
  bool stepOut = false;
  double length = 0.0;  ///< m along the waypoints
  /// m: the length weighted by the planner's per-cell cost (unknown cells and obstacle
  /// proximity cost more than free space), >= length.
  double cost = 0.0;
  double time = 0.0;             ///< s, FrameInfo time of the plan (older when a budget-exceeded cycle kept it)
  std::uint64_t expansions = 0;  ///< cells the search expanded this cycle (its cost; see maxExpansions)

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(valid), CEREAL_NVP(waypoints), CEREAL_NVP(target), CEREAL_NVP(targetReachable), CEREAL_NVP(stepOut),
       CEREAL_NVP(length), CEREAL_NVP(cost), CEREAL_NVP(time), CEREAL_NVP(expansions));
  }
};
FOVEA_REPRESENTATION(Path, 2);
