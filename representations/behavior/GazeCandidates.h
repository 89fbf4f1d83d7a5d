#pragma once

#include <vector>

#include <Eigen/Core>
#include <cereal/types/vector.hpp>

#include "fovea/Representation.h"

/// One candidate gaze point: where the optical axis would meet the ground (paper VI.4).
struct GazeCandidate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame
  Eigen::Vector2d relative = Eigen::Vector2d::Zero();  ///< m, robot frame (x forward, y left)
  double entropy = 0.0;  ///< bits, H(c_i) of the fused entropy map at the cell
  double weight = 0.0;   ///< w(c_i) = w_space * w_head, equation (5), in [0, 1]
  double score = 0.0;    ///< w(c_i) * H(c_i), the order of equation (6), bits

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(position), CEREAL_NVP(relative), CEREAL_NVP(entropy), CEREAL_NVP(weight), CEREAL_NVP(score));
  }
};

/// The best K gaze candidates of the cycle, best first, no two of them closer than the suppression
/// distance, and the best cell of each pan sector that has none of them (EntropyMapProvider).
struct GazeCandidates {
  std::vector<GazeCandidate> candidates;  ///< best first
  double time = 0.0;  ///< s, FrameInfo time of the update

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(candidates), CEREAL_NVP(time));
  }
};
FOVEA_REPRESENTATION(GazeCandidates, 1);
