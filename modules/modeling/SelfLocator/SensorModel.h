#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "SelfLocatorParameters.h"
#include "fovea/math/Pose2.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/LinePercept.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FieldFeatures.h"

namespace self_locator {

constexpr int kMaxCandidateIds = 4;  // a white post of unknown side may be any of four
constexpr int kMaxLandmarks = 64;    // landmark sets are bit masks

/// Bit of a landmark id in a landmark set (ids beyond the mask share its last bit).
inline std::uint64_t landmarkBit(int id) { return std::uint64_t{1} << std::min(id, kMaxLandmarks - 1); }

/// One post or pole seen this cycle, with the field landmarks it may be.
struct Observation {
  std::array<int, kMaxCandidateIds> ids{};
  int idCount = 0;
  double bearing = 0.0;   // rad
  double distance = 0.0;  // m
  double bearingSigma = 0.0;
  double distanceSigma = 0.0;
};

/// A line segment seen this cycle: ends in the robot frame, their covariance widened by
/// minLineDeviation.
struct SegmentObservation {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  Eigen::Matrix2d fromCovariance = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d toCovariance = Eigen::Matrix2d::Identity();
};

/// An intersection, the centre circle or a mark seen this cycle (robot frame, widened covariance).
struct PointObservation {
  enum class Kind : std::uint8_t { intersection, circle, mark };
  Kind kind = Kind::mark;
  LineIntersection::Type type = LineIntersection::Type::L;  ///< intersections only
  double orientation = 0.0;                                 ///< rad, intersections only
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
};

/// The sensor model (see SelfLocator.cpp): the field's landmarks and markings, this cycle's
/// observations identified against them, and the likelihood of a pose given the observations.
class SensorModel {
 public:
  /// Landmark ids: the goals' left and right posts in field order, the poles, then the line
  /// model's intersections, the centre circle, the marks and the lines.
  void setField(const FieldDimensions& field);
  /// Replaces the observations with those of `percept` and `lines`, merged and with their deviations.
  void collect(const LandmarkPercept& percept, const LinePercept& lines, const FieldDimensions& field,
               const SelfLocatorParameters& params);

  const std::vector<Observation>& observations() const { return observations_; }
  const std::vector<SegmentObservation>& segments() const { return segments_; }
  const std::vector<PointObservation>& points() const { return points_; }
  /// Observations of every kind this cycle.
  std::size_t observationCount() const { return observations_.size() + segments_.size() + points_.size(); }
  bool empty() const { return observationCount() == 0; }

  const Eigen::Vector2d& landmark(int id) const { return landmarks_[static_cast<std::size_t>(id)]; }
  const FieldFeatures& fieldModel() const { return model_; }
  int intersectionId(std::size_t i) const { return intersectionBase_ + static_cast<int>(i); }
  int circleId() const { return circleBase_; }
  int lineId(std::size_t i) const { return lineBase_ + static_cast<int>(i); }

  /// Squared Mahalanobis distance of the observation from what `pose` predicts for landmark `id`.
  double squaredError(const fovea::Pose2& pose, const Observation& o, int id) const;
  /// The best-matching landmark of the observation for `pose` and its squared error.
  std::pair<int, double> bestMatch(const fovea::Pose2& pose, const Observation& o) const;
  std::pair<int, double> bestMatch(const fovea::Pose2& pose, const SegmentObservation& s) const;
  /// -1 and +inf when nothing of the kind (and type) exists on the field.
  std::pair<int, double> bestMatch(const fovea::Pose2& pose, const PointObservation& p) const;
  /// Calls f(landmark id, squared error, identified) with the best match of every observation;
  /// identified: a post or pole, which tells the field's halves apart (line features do not).
  template <class F>
  void forEachMatch(const fovea::Pose2& pose, F&& f) const {
    for (const Observation& o : observations_) {
      const auto [id, e] = bestMatch(pose, o);
      f(id, e, true);
    }
    for (const SegmentObservation& s : segments_) {
      const auto [id, e] = bestMatch(pose, s);
      f(id, e, false);
    }
    for (const PointObservation& p : points_) {
      const auto [id, e] = bestMatch(pose, p);
      f(id, e, false);
    }
  }
  /// Likelihood of all observations, and how well the pose explains them: the smaller of the
  /// geometric means of the posts and poles and of the line features (comparable across counts;
  /// taken apart so that many line features, which a mirrored pose explains as well, cannot
  /// outvote a post of the wrong colour). On a field whose halves look alike the posts tell the
  /// mirror apart no better than the lines: there it is the geometric mean over all observations.
  std::pair<double, double> likelihood(const fovea::Pose2& pose, const FieldDimensions& field,
                                       double outlierLikelihood) const;

 private:
  void add(Observation& o, const LandmarkObservation& seen, const SelfLocatorParameters& params);
  void collectLines(const LinePercept& lines, const SelfLocatorParameters& params);

  std::vector<Eigen::Vector2d> landmarks_;  // m, field frame (posts and poles)
  FieldFeatures model_;
  int intersectionBase_ = 0;
  int circleBase_ = 0;
  int markBase_ = 0;
  int lineBase_ = 0;
  bool fieldSet_ = false;
  bool halvesLookAlike_ = false;
  double orientationSigma_ = 0.2;  // rad
  std::vector<Observation> observations_;
  std::vector<SegmentObservation> segments_;
  std::vector<PointObservation> points_;
};

}  // namespace self_locator
