#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <cereal/details/traits.hpp>
#include <cereal/types/map.hpp>
#include <cereal/types/string.hpp>

#include "fovea/Representation.h"

/// Distribution of error samples (population statistics, so that several runs' figures pool
/// exactly: variance = sum n_i (std_i^2 + mean_i^2) / N - mean^2).
struct ErrorStatistics {
  double std = 0.0;   ///< m, standard deviation (divided by count, not count - 1)
  double mean = 0.0;  ///< m
  std::uint64_t count = 0;  ///< samples

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(std), CEREAL_NVP(mean), CEREAL_NVP(count));
  }
};

/// Self-localization error against the true pose.
struct LocalizationMetrics {
  double positionRmse = 0.0;  ///< m
  double headingRmse = 0.0;   ///< rad, of the wrapped heading difference
  /// Share of the evaluated cycles whose position error exceeded the lost threshold (0.5 m), as a
  /// fraction 0-1, not a percentage: REFERENCE names only the validity and coverage metrics in %.
  double lostShare = 0.0;

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(positionRmse), CEREAL_NVP(headingRmse), CEREAL_NVP(lostShare));
  }
};

/// Obstacle-level accuracy of ObstacleList against the true robots and obstacles (time-averaged
/// over the evaluated cycles, as the pooled counts below define).
struct MapMetrics {
  /// Reported obstacles within the match radius of a true one / all reported, over all cycles
  /// (1 when nothing was reported).
  double precision = 0.0;
  /// True obstacles with a reported one within the match radius / all true ones, over all cycles.
  double recall = 0.0;
  double positionError = 0.0;  ///< m, mean distance of the matched pairs

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(precision), CEREAL_NVP(recall), CEREAL_NVP(positionError));
  }
};

/// Per-model obstacle position errors (Table I), keyed by model name ("grid", "sector"). Its
/// JSON is an object with one member per model, not cereal's default list of key/value pairs.
struct ObstacleErrorTable {
  std::map<std::string, ErrorStatistics> models;

  template <class Archive>
  void save(Archive& ar) const {
    if constexpr (cereal::traits::is_text_archive<Archive>::value) {
      for (const auto& [name, statistics] : models) ar(cereal::make_nvp(name, statistics));
    } else {
      ar(models);
    }
  }
  template <class Archive>
  void load(Archive& ar) {
    static_assert(!cereal::traits::is_text_archive<Archive>::value, "ObstacleErrorTable loads from binary archives only");
    ar(models);
  }
};

/// What the Evaluator measured against GroundTruth, over the cycles after the warm-up
/// (definitions in docs/evaluation.md and REFERENCE.md "Evaluation metrics"). Its JSON is the
/// `metrics` object of summary.json: a metric appears only if the model it scores had a provider
/// (the `has*` flags, which are not written to JSON, say which); percentages are 0-100.
struct EvaluationMetrics {
  std::uint64_t cycles = 0;      ///< evaluated cycles (after the warm-up)
  double ballValidity = 0.0;     ///< %, cycles with BallModel valid and within 0.5 m of the true ball
  double ballValidityRaw = 0.0;  ///< %, cycles with BallModel valid
  double fieldObserved = 0.0;    ///< %, mean share of field cells seen (true FOV, unoccluded) in the last 10 s
  double frontObserved = 0.0;    ///< %, mean share of the cells in front of the robot seen in the last 3 s
  /// %, mean share of those front cells in the camera's line of sight (unoccluded, whatever the
  /// head angles) at least once in the last 3 s: the most frontObserved can be, as occluders allow.
  double frontObservable = 0.0;
  LocalizationMetrics localization;
  MapMetrics map;
  ObstacleErrorTable obstacleErrors;  ///< Table I samples per model
  bool hasBall = false;          ///< BallModel had a provider: ballValidity* are meaningful
  bool hasLocalization = false;  ///< RobotPose had a provider
  bool hasMap = false;           ///< ObstacleList had a provider

  template <class Archive>
  void save(Archive& ar) const {
    if constexpr (cereal::traits::is_text_archive<Archive>::value) {
      ar(CEREAL_NVP(cycles));
      if (hasBall) ar(CEREAL_NVP(ballValidity), CEREAL_NVP(ballValidityRaw));
      ar(CEREAL_NVP(fieldObserved), CEREAL_NVP(frontObserved), CEREAL_NVP(frontObservable));
      if (hasLocalization) ar(CEREAL_NVP(localization));
      if (hasMap) ar(CEREAL_NVP(map));
      if (!obstacleErrors.models.empty()) ar(CEREAL_NVP(obstacleErrors));
    } else {
      ar(cycles, ballValidity, ballValidityRaw, fieldObserved, frontObserved, frontObservable, localization, map,
         obstacleErrors, hasBall, hasLocalization, hasMap);
    }
  }
  /// Binary only: the JSON form leaves out what was not computed and cannot be read back.
  template <class Archive>
  void load(Archive& ar) {
    static_assert(!cereal::traits::is_text_archive<Archive>::value, "EvaluationMetrics loads from binary archives only");
    ar(cycles, ballValidity, ballValidityRaw, fieldObserved, frontObserved, frontObservable, localization, map,
       obstacleErrors, hasBall, hasLocalization, hasMap);
  }
};
FOVEA_REPRESENTATION(EvaluationMetrics, 2);
