#include "SensorModel.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "fovea/math/Angle.h"

namespace self_locator {

namespace {

bool contains(const std::vector<std::string>& sequence, const std::vector<std::string>& part) {
  if (part.empty() || part.size() > sequence.size()) return false;
  return std::search(sequence.begin(), sequence.end(), part.begin(), part.end()) != sequence.end();
}

void addId(Observation& o, int id) {
  if (o.idCount < kMaxCandidateIds) o.ids[o.idCount++] = id;
}

}  // namespace

void SensorModel::setField(const FieldDimensions& field) {
  if (fieldSet_) return;  // the field file does not change during a run
  fieldSet_ = true;
  landmarks_.clear();
  for (const FieldGoal& g : field.goals) {
    landmarks_.push_back(g.leftPost);
    landmarks_.push_back(g.rightPost);
  }
  for (const FieldPole& p : field.poles) landmarks_.push_back(p.position);
  model_ = fieldFeatures(field);
  halvesLookAlike_ = halvesLookAlike(field);
  intersectionBase_ = static_cast<int>(landmarks_.size());
  circleBase_ = intersectionBase_ + static_cast<int>(model_.intersections.size());
  markBase_ = circleBase_ + 1;
  lineBase_ = markBase_ + static_cast<int>(model_.marks.size());
}

void SensorModel::collect(const LandmarkPercept& percept, const LinePercept& lines, const FieldDimensions& field,
                          const SelfLocatorParameters& params) {
  observations_.clear();
  collectLines(lines, params);
  for (const GoalPostPercept& post : percept.goalPosts) {
    Observation o;
    for (std::size_t g = 0; g < field.goals.size() && 2 * g + 1 < landmarks_.size(); ++g) {
      if (field.goals[g].colour != post.colour) continue;
      const int left = static_cast<int>(2 * g);
      if (post.side != GoalPostPercept::Side::right) addId(o, left);
      if (post.side != GoalPostPercept::Side::left) addId(o, left + 1);
    }
    add(o, post.observation, params);
  }
  const std::size_t firstPole = 2 * field.goals.size();
  for (const PolePercept& pole : percept.poles) {
    Observation o;
    for (std::size_t p = 0; p < field.poles.size() && firstPole + p < landmarks_.size(); ++p) {
      if (pole.bands == field.poles[p].bands ||
          (pole.bands.size() >= 2 && contains(field.poles[p].bands, pole.bands))) {
        addId(o, static_cast<int>(firstPole + p));
      }
    }
    add(o, pole.observation, params);
  }
}

void SensorModel::collectLines(const LinePercept& lines, const SelfLocatorParameters& params) {
  segments_.clear();
  points_.clear();
  orientationSigma_ = params.intersectionOrientationDeviation;
  // The projection's covariance models the camera's angular noise only; the floor covers the
  // fit's own error and the line's width.
  const Eigen::Matrix2d floor = params.minLineDeviation * params.minLineDeviation * Eigen::Matrix2d::Identity();
  const auto finite = [](const Eigen::Vector2d& p, const Eigen::Matrix2d& c) { return p.allFinite() && c.allFinite(); };
  for (const LineSegment& s : lines.segments) {
    if (!finite(s.from, s.fromCovariance) || !finite(s.to, s.toCovariance)) continue;
    if ((s.to - s.from).norm() < params.minSegmentLength) continue;
    segments_.push_back({s.from, s.to, s.fromCovariance + floor, s.toCovariance + floor});
  }
  if (!model_.lines.empty()) {
    for (const LineIntersection& x : lines.intersections) {
      if (!finite(x.position, x.covariance) || !std::isfinite(x.orientation)) continue;
      points_.push_back(
          {PointObservation::Kind::intersection, x.type, x.orientation, x.position, x.covariance + floor});
    }
  }
  if (lines.circle.seen && model_.circleRadius > 0.0 && finite(lines.circle.centre, lines.circle.covariance)) {
    points_.push_back({PointObservation::Kind::circle, LineIntersection::Type::L, 0.0, lines.circle.centre,
                       lines.circle.covariance + floor});
  }
  if (!model_.marks.empty()) {
    for (const MarkObservation& m : lines.penaltyMarks) {
      if (!finite(m.position, m.covariance)) continue;
      points_.push_back(
          {PointObservation::Kind::mark, LineIntersection::Type::L, 0.0, m.position, m.covariance + floor});
    }
  }
}

void SensorModel::add(Observation& o, const LandmarkObservation& seen, const SelfLocatorParameters& params) {
  if (o.idCount == 0) return;
  if (!std::isfinite(seen.bearing) || !std::isfinite(seen.distance) || !(seen.distance > 0.0) ||
      !seen.covariance.allFinite())
    return;
  const Eigen::Vector2d radial(std::cos(seen.bearing), std::sin(seen.bearing));
  const Eigen::Vector2d lateral(-radial.y(), radial.x());
  const double radialVariance = std::max(0.0, radial.dot(seen.covariance * radial));
  const double lateralVariance = std::max(0.0, lateral.dot(seen.covariance * lateral));
  o.bearing = seen.bearing;
  o.distance = seen.distance;
  o.bearingSigma = std::max(params.minBearingDeviation, std::atan2(std::sqrt(lateralVariance), seen.distance));
  o.distanceSigma = std::max(params.minDistanceDeviation + params.relativeDistanceDeviation * seen.distance,
                             std::sqrt(radialVariance));
  // One landmark reported several times in one image (a pole split into a full and a partial
  // band sequence) is one observation: counting it twice would square its likelihood.
  for (Observation& other : observations_) {
    if (std::abs(fovea::angleDifference(other.bearing, o.bearing)) > params.mergeBearing) continue;
    Observation common = o;
    common.idCount = 0;
    for (int i = 0; i < o.idCount; ++i)
      for (int j = 0; j < other.idCount; ++j)
        if (o.ids[i] == other.ids[j]) addId(common, o.ids[i]);
    if (common.idCount == 0) continue;
    if (other.distanceSigma < o.distanceSigma) {
      common.bearing = other.bearing;
      common.distance = other.distance;
      common.bearingSigma = other.bearingSigma;
      common.distanceSigma = other.distanceSigma;
    }
    other = common;
    return;
  }
  observations_.push_back(o);
}

double SensorModel::squaredError(const fovea::Pose2& pose, const Observation& o, int id) const {
  const Eigen::Vector2d d = landmarks_[static_cast<std::size_t>(id)] - pose.translation();
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const Eigen::Vector2d rel(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const double eb = fovea::angleDifference(o.bearing, std::atan2(rel.y(), rel.x())) / o.bearingSigma;
  const double ed = (o.distance - rel.norm()) / o.distanceSigma;
  return eb * eb + ed * ed;
}

std::pair<int, double> SensorModel::bestMatch(const fovea::Pose2& pose, const Observation& o) const {
  std::pair<int, double> best{o.ids[0], squaredError(pose, o, o.ids[0])};
  for (int k = 1; k < o.idCount; ++k) {
    const double e = squaredError(pose, o, o.ids[k]);
    if (e < best.second) best = {o.ids[k], e};
  }
  return best;
}

namespace {

/// The inverse of robot-frame covariance `c` in the field frame (r: the pose's rotation).
Eigen::Matrix2d fieldInformation(const Eigen::Matrix2d& r, const Eigen::Matrix2d& c) {
  const Eigen::Matrix2d field = r * c * r.transpose();
  return field.inverse();
}

/// Squared error of one seen segment end (field frame `p`, robot-frame covariance `c`) against a
/// model line: its offset across the line, and how far it lies beyond the line's ends.
double endError(const Eigen::Matrix2d& rt, const Eigen::Vector2d& p, const Eigen::Matrix2d& c, const FieldLine& line) {
  const Eigen::Vector2d d = line.to - line.from;
  const double length = d.norm();
  const Eigen::Vector2d u = d / length;
  const Eigen::Vector2d n(-u.y(), u.x());
  const Eigen::Vector2d w = p - line.from;
  const Eigen::Vector2d nr = rt * n;
  const Eigen::Vector2d ur = rt * u;
  const double across = n.dot(w);
  const double along = u.dot(w);
  const double beyond = std::max({0.0, -along, along - length});
  return across * across / nr.dot(c * nr) + beyond * beyond / ur.dot(c * ur);
}

double circleEndError(const Eigen::Matrix2d& rt, const Eigen::Vector2d& p, const Eigen::Matrix2d& c,
                      const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d w = p - centre;
  const double r = w.norm();
  const Eigen::Vector2d dir = r > 1e-9 ? Eigen::Vector2d(w / r) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d dr = rt * dir;
  const double e = r - radius;
  return e * e / dr.dot(c * dr);
}

}  // namespace

std::pair<int, double> SensorModel::bestMatch(const fovea::Pose2& pose, const SegmentObservation& s) const {
  const Eigen::Vector2d a = pose * s.from;
  const Eigen::Vector2d b = pose * s.to;
  const Eigen::Matrix2d rt = pose.rotation().transpose();
  std::pair<int, double> best{-1, std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < model_.lines.size(); ++i) {
    const double e =
        endError(rt, a, s.fromCovariance, model_.lines[i]) + endError(rt, b, s.toCovariance, model_.lines[i]);
    if (e < best.second) best = {lineId(i), e};
  }
  if (model_.circleRadius > 0.0) {
    // A short piece of the circle may be fitted as a straight segment.
    const double e = circleEndError(rt, a, s.fromCovariance, model_.circleCentre, model_.circleRadius) +
                     circleEndError(rt, b, s.toCovariance, model_.circleCentre, model_.circleRadius);
    if (e < best.second) best = {circleBase_, e};
  }
  return best;
}

std::pair<int, double> SensorModel::bestMatch(const fovea::Pose2& pose, const PointObservation& p) const {
  const Eigen::Vector2d seen = pose * p.position;
  const Eigen::Matrix2d information = fieldInformation(pose.rotation(), p.covariance);
  const auto mahalanobis = [&](const Eigen::Vector2d& d) { return d.dot(information * d); };
  std::pair<int, double> best{-1, std::numeric_limits<double>::infinity()};
  switch (p.kind) {
    case PointObservation::Kind::intersection:
      for (std::size_t i = 0; i < model_.intersections.size(); ++i) {
        const FieldIntersection& m = model_.intersections[i];
        if (m.type != p.type) continue;  // type-matched: an L is never taken for a T
        double dTheta = fovea::angleDifference(p.orientation + pose.theta, m.orientation);
        if (m.type == LineIntersection::Type::X) {
          // An X looks the same every quarter turn.
          dTheta = std::remainder(dTheta, 0.5 * std::numbers::pi);
        }
        const double e = mahalanobis(seen - m.position) + dTheta * dTheta / (orientationSigma_ * orientationSigma_);
        if (e < best.second) best = {intersectionId(i), e};
      }
      break;
    case PointObservation::Kind::circle:
      best = {circleBase_, mahalanobis(seen - model_.circleCentre)};
      break;
    case PointObservation::Kind::mark:
      for (std::size_t i = 0; i < model_.marks.size(); ++i) {
        const double e = mahalanobis(seen - model_.marks[i]);
        if (e < best.second) best = {markBase_ + static_cast<int>(i), e};
      }
      break;
  }
  return best;
}

std::pair<double, double> SensorModel::likelihood(const fovea::Pose2& pose, const FieldDimensions& field,
                                                  double outlierLikelihood) const {
  double products[2] = {1.0, 1.0};  // posts and poles, line features
  forEachMatch(pose, [&](int, double error, bool identified) {
    products[identified ? 0 : 1] *= outlierLikelihood + (1.0 - outlierLikelihood) * std::exp(-0.5 * error);
  });
  // The robot stands on the carpet: a sample beyond it explains nothing.
  if (std::abs(pose.x) > field.carpetHalfLength() || std::abs(pose.y) > field.carpetHalfWidth()) {
    for (double& p : products) p *= std::pow(outlierLikelihood, static_cast<double>(observationCount()));
  }
  const double product = products[0] * products[1];
  if (halvesLookAlike_) {
    // Posts of one colour at both ends tell the halves apart no better than the lines: one post
    // the pose cannot explain (a false detection, a far post's distance) is one observation among
    // the others, not a veto that lets the set look lost while every line fits.
    const std::size_t count = observationCount();
    return {product, count > 0 ? std::pow(product, 1.0 / static_cast<double>(count)) : 1.0};
  }
  const std::size_t counts[2] = {observations_.size(), segments_.size() + points_.size()};
  double support = 1.0;
  for (int k = 0; k < 2; ++k)
    if (counts[k] > 0) support = std::min(support, std::pow(products[k], 1.0 / static_cast<double>(counts[k])));
  return {product, support};
}

}  // namespace self_locator
