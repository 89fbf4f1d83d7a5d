#pragma once

#include <vector>

#include <Eigen/Core>
#include <cereal/types/vector.hpp>

#include "fovea/Representation.h"

/// One angular sector of the robot-centric obstacle model.
struct ObstacleSector {
  /// m, robot frame: where the nearest obstacle of this sector is now (moved with odometry since
  /// it was seen, so it may have drifted to the sector's edge); meaningful while seenCount > 0.
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  int seenCount = 0;       ///< observations, capped, minus one per ageing interval; 0: empty
  double lastSeen = 0.0;   ///< s, FrameInfo time of the last observation

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(position), CEREAL_NVP(seenCount), CEREAL_NVP(lastSeen));
  }
};

/// An obstacle the sector model reports.
struct SectorObstacle {
  Eigen::Vector2d relative = Eigen::Vector2d::Zero();  ///< m, robot frame (x forward, y left)
  Eigen::Vector2d field = Eigen::Vector2d::Zero();     ///< m, field frame via RobotPose (see fieldValid)
  int seenCount = 0;

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(relative), CEREAL_NVP(field), CEREAL_NVP(seenCount));
  }
};

/// The robot-centric polar obstacle model (the Table I baseline, after B-Human's sector models):
/// sector k covers bearings [-pi + k * sectorWidth, -pi + (k + 1) * sectorWidth) in the robot frame
/// and holds the nearest obstacle seen in it.
struct SectorObstacleModel {
  double sectorWidth = 0.10471975511965977;  ///< rad (6 deg)
  double maxDistance = 2.7;                  ///< m, obstacles farther away are not modelled
  std::vector<ObstacleSector> sectors;
  std::vector<SectorObstacle> obstacles;  ///< sectors whose seen count reaches the report threshold
  bool fieldValid = false;  ///< obstacles[].field holds field positions (a valid RobotPose had a provider)
  double time = 0.0;        ///< s, FrameInfo time of the update

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(sectorWidth), CEREAL_NVP(maxDistance), CEREAL_NVP(sectors), CEREAL_NVP(obstacles), CEREAL_NVP(fieldValid),
       CEREAL_NVP(time));
  }
};
FOVEA_REPRESENTATION(SectorObstacleModel, 1);
