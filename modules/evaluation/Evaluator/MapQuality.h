// The Evaluator's map breakdown (docs/evaluation.md "map"): ObstacleList precision and recall per
// distance band and obstacle kind, the trail behind moving obstacles, and the cause of every false
// positive and miss.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

#include "Scoring.h"
#include "representations/evaluation/EvaluationMetrics.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/GroundTruth.h"

struct MapQualitySettings {
  double nearRadius = 0.6;       ///< m: a reported and a true obstacle this close are related (split, merge, misplaced)
  double seenWindow = 4.0;       ///< s: an obstacle's foot seen this recently counts as seen
  double trailWindow = 3.0;      ///< s of path kept behind a moving obstacle
  double occupied = 0.7;         ///< p above which a map cell is occupied
  double borderMargin = 0.1;     ///< m: closer than this (plus the radius) to the view's edge is at the image border
  double farDistance = 3.0;      ///< m from the robot: beyond is a far stamp
  double movingDistance = 0.05;  ///< m in the last second: the obstacle moves
};

/// The result of the one-to-one matching, per reported and per true obstacle: the index of the
/// partner, or kUnmatched.
struct Matching {
  static constexpr std::size_t kUnmatched = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> reportedTo;
  std::vector<std::size_t> trueTo;
};

class MapQuality {
 public:
  /// Every cycle, the warm-up included: the objects' paths and when their feet were last in view
  /// (inside the true camera's ground field of view `view`) and unoccluded.
  void observe(const std::vector<TrueObject>& objects, const GroundTruth& truth,
               const std::vector<Eigen::Vector2d>& view, double now);
  /// A scored cycle. `map` may be null (no ObstacleMap provider: no trail). With `sample`, this
  /// cycle's errors go into out.errors.
  void score(const std::vector<Obstacle>& reported, const std::vector<TrueObject>& objects, const Matching& matching,
             const GroundTruth& truth, const FieldDimensions& field, const ObstacleMap* map, double now, bool sample,
             MapMetrics& out);

  const MapQualitySettings& settings() const { return settings_; }
  MapQualitySettings& settings() { return settings_; }

 private:
  struct Seen {
    double inView = -std::numeric_limits<double>::infinity();   ///< s, foot inside the view
    double visible = -std::numeric_limits<double>::infinity();  ///< s, foot inside the view and unoccluded
    double found = -std::numeric_limits<double>::infinity();    ///< s, matched by a reported obstacle
  };
  struct PathPoint {
    double time;
    Eigen::Vector2d position;
  };
  const char* falsePositiveCause(const Obstacle& o, const std::vector<TrueObject>& objects, const Matching& matching,
                                 const FieldDimensions& field, const Eigen::Vector2d& robot, double now) const;
  const char* missCause(std::size_t t, const std::vector<Obstacle>& reported, const std::vector<TrueObject>& objects,
                        const Matching& matching, double now) const;
  double trail(std::size_t t, const std::vector<TrueObject>& objects, const ObstacleMap& map) const;
  bool onTrail(const Eigen::Vector2d& p, const std::vector<TrueObject>& objects) const;
  bool moving(std::size_t t) const;
  double toViewEdge(const Eigen::Vector2d& p) const;

  MapQualitySettings settings_;
  std::vector<Seen> seen_;                    ///< per true object, in trueObjects' order
  std::vector<std::deque<PathPoint>> paths_;  ///< per true object; moving ones only
  std::vector<Eigen::Vector2d> view_;
  std::vector<GroundTruthObject> occluders_;
  double trailSum_ = 0.0;
};
