#pragma once

#include <Eigen/Core>
#include <cereal/types/vector.hpp>
#include <vector>

#include "fovea/Representation.h"
#include "fovea/math/Serialization.h"

/// One obstacle of the ObstacleList followed over successive maps, with the velocity its
/// positions give.
struct TrackedObstacle {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame, filtered centroid
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s, field frame
  double radius = 0.0;                                 ///< m, half the longer side of the region's bounding box
  double age = 0.0;                                    ///< s since the track began
  int updates = 0;                                     ///< ObstacleList entries associated with it
  /// s since an ObstacleList entry last joined the track: 0 while the map has it; above 0 the
  /// track is held (coasting if it moves) for a region the map no longer lists.
  double unseen = 0.0;

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(position), CEREAL_NVP(velocity), CEREAL_NVP(radius), CEREAL_NVP(age), CEREAL_NVP(updates),
       CEREAL_NVP(unseen));
  }
};

/// The ObstacleList's obstacles with velocities, from ObstacleTracker: what the planner predicts
/// a walking robot's way from.
struct TrackedObstacles {
  /// Every track seen within ObstacleTracker's timeout (nearTimeout for a moving one lost near
  /// the robot; as long as the map holds occupied evidence at its place for a standing one lost
  /// near the robot); one the latest list did not have is predicted along its velocity to the
  /// list's time.
  std::vector<TrackedObstacle> obstacles;
  double time = 0.0;  ///< s, FrameInfo time of that list

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(obstacles), CEREAL_NVP(time));
  }
};
FOVEA_REPRESENTATION(TrackedObstacles, 2);
