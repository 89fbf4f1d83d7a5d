#pragma once

#include <vector>

#include <Eigen/Core>
#include <cereal/types/vector.hpp>

#include "fovea/Representation.h"

/// One connected region of occupied cells of the ObstacleMap.
struct Obstacle {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< m, field frame, cell centres weighted by probability
  Eigen::Vector2d min = Eigen::Vector2d::Zero();       ///< m, lower corner of the region's bounding box
  Eigen::Vector2d max = Eigen::Vector2d::Zero();       ///< m, upper corner of the region's bounding box
  /// m^2, probability-weighted scatter of the cell centres plus each cell's own spread (size^2 / 12).
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  int cellCount = 0;            ///< cells in the region
  double maxProbability = 0.0;  ///< highest p(occupied) in the region

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(centroid), CEREAL_NVP(min), CEREAL_NVP(max), CEREAL_NVP(covariance), CEREAL_NVP(cellCount),
       CEREAL_NVP(maxProbability));
  }
};

/// The obstacles of the fused map, for path planning and evaluation.
struct ObstacleList {
  std::vector<Obstacle> obstacles;  ///< ordered by the first cell of each region in row-major order
  double time = 0.0;                ///< s, FrameInfo time of the map they come from

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(obstacles), CEREAL_NVP(time));
  }
};
FOVEA_REPRESENTATION(ObstacleList, 1);
