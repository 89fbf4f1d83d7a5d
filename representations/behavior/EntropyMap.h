#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <cereal/types/string.hpp>
#include <cereal/types/vector.hpp>

#include "fovea/Representation.h"
#include "fovea/math/Grid.h"

/// Shannon entropy of a binary occupancy estimate, equation (2) of the paper, bits: 1 at p = 0.5,
/// 0 at p = 0 and p = 1 (the limit p log p -> 0).
inline double shannonEntropy(double p) {
  if (!(p > 0.0) || !(p < 1.0)) return 0.0;
  return -(p * std::log2(p) + (1.0 - p) * std::log2(1.0 - p));
}

/// A Gaussian blob of information merged into the entropy map (Fig. 5 (b) static and (c)
/// dynamic knowledge): value(c) = weight * exp(-d^2 / 2) for the Mahalanobis distance d of the
/// cell centre, laid on the cells within EntropyMap::stampSigmas.
struct EntropySource {
  enum class Kind : std::uint8_t {
    landmark = 0,  ///< a goal post, pole, line intersection or the centre circle (static knowledge, localization)
    ball = 1,      ///< the ball estimate (dynamic knowledge)
  };
  Kind kind = Kind::landmark;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();          ///< m, field frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< m^2
  double weight = 0.0;  ///< bits at the mean, role factor and uncertainty weight included

  template <class Archive>
  void serialize(Archive& ar) {
    auto k = static_cast<std::uint8_t>(kind);
    ar(cereal::make_nvp("kind", k), CEREAL_NVP(mean), CEREAL_NVP(covariance), CEREAL_NVP(weight));
    kind = k == 1 ? Kind::ball : Kind::landmark;
  }
};

/// The fused entropy grid (EntropyMapProvider, docs/gaze.md): per cell
///   H = occupancyFactor * H_occ(p) + sum over sources of their value at the cell
///       + the front gain of cells in the robot's front that were out of view (docs/gaze.md),
/// in bits, on the ObstacleMap's geometry (field frame). The sources are kept so that the
/// static and dynamic panels of Fig. 5 can be drawn without storing them per cell.
struct EntropyMap {
  fovea::GridGeometry geometry;  ///< the ObstacleMap's geometry, field frame
  std::vector<float> entropy;    ///< fused entropy per cell, row-major, bits
  std::vector<EntropySource> sources;  ///< the landmark (posts, poles, line features) and ball blobs merged this cycle
  double occupancyFactor = 1.0;  ///< role factor applied to the occupancy entropy, dimensionless
  double stampSigmas = 3.0;      ///< Mahalanobis radius up to which a source is laid on the map
  std::string role;              ///< the role whose factors were applied
  double time = 0.0;             ///< s, FrameInfo time of the update

  double entropyAt(const fovea::CellIndex& cell) const {
    return geometry.contains(cell) ? entropy[geometry.index(cell)] : 0.0;
  }

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(geometry), CEREAL_NVP(entropy), CEREAL_NVP(sources), CEREAL_NVP(occupancyFactor), CEREAL_NVP(stampSigmas),
       CEREAL_NVP(role), CEREAL_NVP(time));
  }
};
FOVEA_REPRESENTATION(EntropyMap, 1);
