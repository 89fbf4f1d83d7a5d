#include "SensorModel.h"

#include <algorithm>
#include <cmath>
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
  landmarks_.clear();
  for (const FieldGoal& g : field.goals) {
    landmarks_.push_back(g.leftPost);
    landmarks_.push_back(g.rightPost);
  }
  for (const FieldPole& p : field.poles) landmarks_.push_back(p.position);
  if (landmarks_.size() > static_cast<std::size_t>(kMaxLandmarks)) landmarks_.resize(kMaxLandmarks);
}

void SensorModel::collect(const LandmarkPercept& percept, const FieldDimensions& field,
                          const SelfLocatorParameters& params) {
  observations_.clear();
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

std::pair<double, double> SensorModel::likelihood(const fovea::Pose2& pose, const FieldDimensions& field,
                                                  double outlierLikelihood) const {
  double product = 1.0;
  for (const Observation& o : observations_) {
    product *= outlierLikelihood + (1.0 - outlierLikelihood) * std::exp(-0.5 * bestMatch(pose, o).second);
  }
  // The robot stands on the carpet: a sample beyond it explains nothing.
  if (std::abs(pose.x) > field.carpetHalfLength() || std::abs(pose.y) > field.carpetHalfWidth()) {
    product *= std::pow(outlierLikelihood, static_cast<double>(observations_.size()));
  }
  return {product, std::pow(product, 1.0 / static_cast<double>(observations_.size()))};
}

}  // namespace self_locator
