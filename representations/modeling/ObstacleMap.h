#pragma once

#include <cstdint>
#include <vector>

#include <cereal/types/vector.hpp>

#include "fovea/Representation.h"
#include "fovea/math/Grid.h"

/// The fused occupancy grid: every obstacle layer combined into one probability per cell
/// (combination rule: ObstacleMapFusion, docs/mapping.md).
struct ObstacleMap {
  fovea::GridGeometry geometry;         ///< the layers' common geometry, field frame
  std::vector<float> probability;       ///< p(occupied) per cell, row-major, dimensionless; 0.5 where unknown
  std::vector<std::uint8_t> known;      ///< 1 where at least one layer knows the cell, else 0
  double time = 0.0;                    ///< s, FrameInfo time of the fusion

  double probabilityAt(const fovea::CellIndex& cell) const {
    return geometry.contains(cell) ? probability[geometry.index(cell)] : 0.5;
  }

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(geometry), CEREAL_NVP(probability), CEREAL_NVP(known), CEREAL_NVP(time));
  }
};
FOVEA_REPRESENTATION(ObstacleMap, 1);
