#pragma once

#include <cereal/details/traits.hpp>
#include <cereal/types/map.hpp>
#include <cereal/types/string.hpp>
#include <cereal/types/vector.hpp>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "fovea/Representation.h"

/// Distribution of error samples (population statistics, so that several runs' figures pool
/// exactly: variance = sum n_i (std_i^2 + mean_i^2) / N - mean^2).
struct ErrorStatistics {
  double std = 0.0;         ///< m, standard deviation (divided by count, not count - 1)
  double mean = 0.0;        ///< m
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

/// Matches within one slice of the map score (a distance band or an obstacle kind), pooled over
/// the evaluated cycles like MapMetrics' totals.
struct MatchCounts {
  std::uint64_t reported = 0;  ///< reported obstacles attributed to the slice
  std::uint64_t truths = 0;    ///< true obstacles in the slice
  std::uint64_t matched = 0;   ///< of the reported ones, those matched (equal to the matched true ones for bands)
  std::uint64_t found = 0;     ///< of the true ones, those matched
  double precision = 1.0;      ///< matched / reported (1 when nothing was reported)
  double recall = 1.0;         ///< found / truths (1 when there was nothing to find)

  void finish() {
    precision = reported ? static_cast<double>(matched) / static_cast<double>(reported) : 1.0;
    recall = truths ? static_cast<double>(found) / static_cast<double>(truths) : 1.0;
  }
  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(precision), CEREAL_NVP(recall), CEREAL_NVP(reported), CEREAL_NVP(truths), CEREAL_NVP(matched),
       CEREAL_NVP(found));
  }
};

/// A map from names to values whose JSON is an object with one member per name (cereal's default
/// for std::map is a list of key/value pairs).
template <class T>
struct NamedTable {
  std::map<std::string, T> entries;

  T& operator[](const std::string& name) { return entries[name]; }
  template <class Archive>
  void save(Archive& ar) const {
    if constexpr (cereal::traits::is_text_archive<Archive>::value) {
      for (const auto& [name, value] : entries) ar(cereal::make_nvp(name, value));
    } else {
      ar(entries);
    }
  }
  template <class Archive>
  void load(Archive& ar) {
    static_assert(!cereal::traits::is_text_archive<Archive>::value, "NamedTable loads from binary archives only");
    ar(entries);
  }
};

/// How far behind a moving true obstacle (robot or pole) the fused map keeps occupied cells: per
/// cycle and moving obstacle, the largest distance along its recent path from the back of its body
/// to an occupied cell that its body covered (docs/evaluation.md "trail").
struct TrailMetrics {
  std::uint64_t samples = 0;  ///< (cycle, moving obstacle) pairs
  double mean = 0.0;          ///< m
  double max = 0.0;           ///< m

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(samples), CEREAL_NVP(mean), CEREAL_NVP(max));
  }
};

/// One false positive or miss at a sample time, for the cause figure.
struct MapError {
  double time = 0.0;  ///< s
  double x = 0.0;     ///< m, field frame: the reported centroid (false positive) or the true obstacle (miss)
  double y = 0.0;     ///< m
  bool miss = false;  ///< a true obstacle not found; else a reported obstacle matching nothing
  std::string cause;  ///< docs/evaluation.md "causes"

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(time), CEREAL_NVP(x), CEREAL_NVP(y), CEREAL_NVP(miss), CEREAL_NVP(cause));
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
  /// By distance from the true robot ("0-1", "1-2", "2-3", "3+" m): reported obstacles by their
  /// centroid's distance, true ones by theirs.
  NamedTable<MatchCounts> bands;
  /// By kind ("robot", "pole", "post"): a reported obstacle belongs to the kind of the true one it
  /// matched, an unmatched one to the kind of the nearest true one.
  NamedTable<MatchCounts> kinds;
  TrailMetrics trail;                        ///< with an ObstacleMap provider and a moving obstacle
  NamedTable<std::uint64_t> falsePositives;  ///< unmatched reported obstacles per cause, over all cycles
  NamedTable<std::uint64_t> misses;          ///< unmatched true obstacles per cause, over all cycles
  std::vector<MapError> errors;              ///< every false positive and miss at the sample times

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(precision), CEREAL_NVP(recall), CEREAL_NVP(positionError), CEREAL_NVP(bands), CEREAL_NVP(kinds),
       CEREAL_NVP(trail), CEREAL_NVP(falsePositives), CEREAL_NVP(misses), CEREAL_NVP(errors));
  }
};

/// Recall of ObstacleList for the true opponent robots and obstacle poles the robot's own camera
/// has not seen within the last `window` seconds (their foot, facing the camera, outside the true
/// field of view or occluded): what the map knows only from memory or from teammates' reports.
/// Teammates and the field's posts are left out (their own layers map them without the camera).
struct UnseenMetrics {
  double recall = 0.0;        ///< of those objects, the share matched by a reported obstacle, pooled over cycles
  std::uint64_t objects = 0;  ///< object-cycles counted (the recall's denominator)
  double window = 0.0;        ///< s

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(recall), CEREAL_NVP(objects), CEREAL_NVP(window));
  }
};

/// How the vision layer forgets (the ghost experiment, docs/experiments.md): a target obstacle
/// moves through the view, then the head turns away at a set time. A ghost is a cell that stayed
/// occupied (p above the threshold) after the target left it although the camera saw it again;
/// the reset time is how long a cell known when the head turned away takes to become unknown.
struct GhostMetrics {
  std::uint64_t ghostCells = 0;     ///< cells that became ghosts while in view
  double lifetimeMean = 0.0;        ///< s, from the target leaving a ghost until it was free (or the head turned away)
  double lifetimeMax = 0.0;         ///< s
  std::uint64_t stillOccupied = 0;  ///< ghosts still occupied when the head turned away
  std::uint64_t knownCells = 0;     ///< cells known when the head turned away
  double resetMean = 0.0;           ///< s, from a known cell's last observation until it was unknown
  double resetMax = 0.0;            ///< s
  std::uint64_t neverReset = 0;     ///< of the known cells, those still known now

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(ghostCells), CEREAL_NVP(lifetimeMean), CEREAL_NVP(lifetimeMax), CEREAL_NVP(stillOccupied),
       CEREAL_NVP(knownCells), CEREAL_NVP(resetMean), CEREAL_NVP(resetMax), CEREAL_NVP(neverReset));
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
    static_assert(!cereal::traits::is_text_archive<Archive>::value,
                  "ObstacleErrorTable loads from binary archives only");
    ar(models);
  }
};

/// How the robot walked to the ball (docs/evaluation.md "navigation"), from the first cycle on
/// (not after the warm-up), except pathObserved.
struct NavigationMetrics {
  std::uint64_t collisions = 0;  ///< contact events: an object's circle beginning to overlap the robot's
  /// Of the collisions, those begun by a moving object closing in faster than the robot did: a
  /// walker walking into the robot.
  std::uint64_t collisionsWalkedInto = 0;
  /// Of the others (the robot closing in faster), those where the planned Path led into the
  /// object: its first segment heading towards the object's true centre (the map did not have it
  /// where it was). The rest happened off the path's heading (following, or the path too close).
  std::uint64_t collisionsPathInto = 0;
  double collisionSeconds = 0.0;  ///< s with at least one contact
  bool ballReached = false;       ///< the robot came within reach of the ball (Evaluator ballReach)
  double timeToBall = 0.0;        ///< s from the first cycle to the first ball contact (when ballReached)
  double pathLength = 0.0;        ///< m walked by the true robot until the ball contact (or until now)
  /// m, the shortest collision-free way from the start to ball contact on the true map of the
  /// first cycle (moving obstacles where they stood then); negative: no way.
  double shortestPath = 0.0;
  double pathLengthRatio = 0.0;  ///< pathLength / shortestPath at the ball contact (0 before)
  double pathObserved = 0.0;     ///< %, mean share of the planned path's corridor seen within the last 2 s
  std::uint64_t pathCycles = 0;  ///< scored cycles with a valid Path (pathObserved's)

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(collisions), CEREAL_NVP(collisionsWalkedInto), CEREAL_NVP(collisionsPathInto),
       CEREAL_NVP(collisionSeconds), CEREAL_NVP(ballReached), CEREAL_NVP(timeToBall), CEREAL_NVP(pathLength),
       CEREAL_NVP(shortestPath), CEREAL_NVP(pathLengthRatio), CEREAL_NVP(pathObserved), CEREAL_NVP(pathCycles));
  }
};

/// A match's figures for the scored robot (docs/match.md): with a GameController (GameState
/// provided) and the navigation metrics. collisions, collisionSeconds and pathObserved are the
/// navigation metrics' own, over the whole run.
struct PlayMetrics {
  std::uint64_t collisions = 0;   ///< contact events with true robots and obstacles
  double collisionSeconds = 0.0;  ///< s with at least one contact
  /// s from the first playing cycle to the first cycle the true ball touched the robot's foot
  /// (within the Evaluator's playContact beyond its cylinder); negative: not yet (JSON null).
  double firstBallContact = -1.0;
  int goals = 0;                ///< the own team's score as the GameController announced it at the end
  int goalsAgainst = 0;         ///< the opponent's
  double pathObserved = 0.0;    ///< %, as navigation.pathObserved
  double playingSeconds = 0.0;  ///< s the GameController's state was playing

  template <class Archive>
  void save(Archive& ar) const {
    ar(CEREAL_NVP(collisions), CEREAL_NVP(collisionSeconds));
    if constexpr (cereal::traits::is_text_archive<Archive>::value) {
      if (firstBallContact >= 0.0)
        ar(CEREAL_NVP(firstBallContact));
      else
        ar(cereal::make_nvp("firstBallContact", nullptr));
    } else {
      ar(firstBallContact);
    }
    ar(CEREAL_NVP(goals), CEREAL_NVP(goalsAgainst), CEREAL_NVP(pathObserved), CEREAL_NVP(playingSeconds));
  }
  template <class Archive>
  void load(Archive& ar) {
    ar(collisions, collisionSeconds, firstBallContact, goals, goalsAgainst, pathObserved, playingSeconds);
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
  UnseenMetrics unseen;               ///< with `map`: recall outside the own view
  ObstacleErrorTable obstacleErrors;  ///< Table I samples per model
  GhostMetrics ghosts;                ///< with the Evaluator's ghostTarget set
  NavigationMetrics navigation;       ///< with a Path provider
  PlayMetrics play;                   ///< with navigation and a GameState provider
  bool hasBall = false;               ///< BallModel had a provider: ballValidity* are meaningful
  bool hasLocalization = false;       ///< RobotPose had a provider
  bool hasMap = false;                ///< ObstacleList had a provider
  bool hasGhosts = false;             ///< the ghost metric ran (ghostTarget set, VisionObstacleLayer provided)
  bool hasNavigation = false;         ///< Path and RobotDescription had providers
  bool hasPlay = false;               ///< and GameState had a provider

  template <class Archive>
  void save(Archive& ar) const {
    if constexpr (cereal::traits::is_text_archive<Archive>::value) {
      ar(CEREAL_NVP(cycles));
      if (hasBall) ar(CEREAL_NVP(ballValidity), CEREAL_NVP(ballValidityRaw));
      ar(CEREAL_NVP(fieldObserved), CEREAL_NVP(frontObserved), CEREAL_NVP(frontObservable));
      if (hasLocalization) ar(CEREAL_NVP(localization));
      if (hasMap) ar(CEREAL_NVP(map), CEREAL_NVP(unseen));
      if (!obstacleErrors.models.empty()) ar(CEREAL_NVP(obstacleErrors));
      if (hasGhosts) ar(CEREAL_NVP(ghosts));
      if (hasNavigation) ar(CEREAL_NVP(navigation));
      if (hasPlay) ar(CEREAL_NVP(play));
    } else {
      ar(cycles, ballValidity, ballValidityRaw, fieldObserved, frontObserved, frontObservable, localization, map,
         unseen, obstacleErrors, ghosts, hasBall, hasLocalization, hasMap, hasGhosts);
      ar(navigation, hasNavigation);
      ar(play, hasPlay);
    }
  }
  /// Binary only: the JSON form leaves out what was not computed and cannot be read back.
  template <class Archive>
  void load(Archive& ar) {
    static_assert(!cereal::traits::is_text_archive<Archive>::value,
                  "EvaluationMetrics loads from binary archives only");
    ar(cycles, ballValidity, ballValidityRaw, fieldObserved, frontObserved, frontObservable, localization, map, unseen,
       obstacleErrors, ghosts, hasBall, hasLocalization, hasMap, hasGhosts);
    ar(navigation, hasNavigation);
    ar(play, hasPlay);
  }
};
FOVEA_REPRESENTATION(EvaluationMetrics, 6);
