#include "CandidatePool.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "MirrorCheck.h"
#include "fovea/math/Angle.h"
#include "representations/platform/FieldFeatures.h"

namespace self_locator {

namespace {

constexpr int kGenerationAttempts = 8;

Eigen::Vector2d sampleMeasurement(const Observation& o, Random& random) {
  const double d = std::max(0.0, o.distance + random.gauss(o.distanceSigma));
  const double bearing = o.bearing + random.gauss(o.bearingSigma);
  return {d * std::cos(bearing), d * std::sin(bearing)};
}

Eigen::Vector2d samplePoint(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, Random& random) {
  const Eigen::LLT<Eigen::Matrix2d> llt(covariance);
  if (llt.info() != Eigen::Success) return mean;
  return mean + llt.matrixL() * Eigen::Vector2d(random.gauss(1.0), random.gauss(1.0));
}

/// The pose from which `seen` (robot frame) lies at `known` (field frame) with heading theta.
fovea::Pose2 poseFrom(const Eigen::Vector2d& known, const Eigen::Vector2d& seen, double theta) {
  return fovea::Pose2(known - fovea::Pose2(0.0, 0.0, theta).rotation() * seen, fovea::normalizeAngle(theta));
}

double direction(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

}  // namespace

void CandidatePool::mature(const SensorModel& sensor, const SelfLocatorParameters& params) {
  const double gate = params.consistencyGate * params.consistencyGate;
  const double allowed = params.inconsistentShare * static_cast<double>(sensor.observationCount());
  std::erase_if(candidates_, [&](Candidate& c) {
    int inconsistent = 0;
    bool contradicted = false;
    std::uint64_t confirmed = 0;
    sensor.forEachMatch(c.pose, [&](int id, double error, bool identified) {
      if (id < 0 || !(error <= gate)) {
        ++inconsistent;
        // A post or pole is never taken for another: one that contradicts is enough, while line
        // features have false percepts (short far segments crossing where no lines meet).
        contradicted = contradicted || identified;
      } else {
        confirmed |= landmarkBit(id);
      }
    });
    if (contradicted || static_cast<double>(inconsistent) > allowed) return true;
    c.landmarks |= confirmed;
    return false;
  });
}

void CandidatePool::generate(const SensorModel& sensor, const FieldDimensions& field, double now, Random& random,
                             const SelfLocatorParameters& params, const std::optional<fovea::Pose2>& near) {
  if (!params.maturing) candidates_.clear();
  const bool mirror = params.symmetryFromEstimate && near && halvesLookAlike(field);
  for (int k = 0; k < params.candidatesPerCycle; ++k) {
    for (int attempt = 0; attempt < kGenerationAttempts; ++attempt) {
      if (auto c = generateOne(sensor, field, now, random, params)) {
        if (mirror) {
          // The halves look alike: of a pose and its mirror image (a half turn about the centre
          // mark) the observations cannot choose; the one nearer the estimate, which goes back to
          // the known start placement, is taken.
          const fovea::Pose2 m = mirrored(c->pose);
          const auto distance = [&](const fovea::Pose2& p) {
            return (p.translation() - near->translation()).norm() +
                   std::abs(fovea::angleDifference(p.theta, near->theta));
          };
          if (distance(m) < distance(c->pose)) c->pose = m;
        }
        if (static_cast<int>(candidates_.size()) >= params.candidatePoolSize) candidates_.erase(candidates_.begin());
        candidates_.push_back(*c);
        break;
      }
    }
  }
}

namespace {

std::optional<fovea::Pose2> fromLandmarks(const SensorModel& sensor, Random& random,
                                          const SelfLocatorParameters& params) {
  // From two different landmarks seen together the pose follows (the heading from the direction
  // between them, the position from the first); from one, a pose on the circle of its measured
  // distance with a random heading.
  const std::vector<Observation>& observations = sensor.observations();
  const std::size_t n = observations.size();
  const Observation& a = observations[random.uniformIndex(n)];
  const int idA = a.ids[random.uniformIndex(static_cast<std::size_t>(a.idCount))];
  const Eigen::Vector2d ma = sampleMeasurement(a, random);
  const Observation* b = nullptr;
  int idB = -1;
  if (n >= 2) {
    b = &observations[random.uniformIndex(n)];
    idB = b->ids[random.uniformIndex(static_cast<std::size_t>(b->idCount))];
    if (idB == idA) b = nullptr;
  }
  const Eigen::Vector2d la = sensor.landmark(idA);
  double theta = 0.0;
  if (b) {
    // Two landmarks fix the heading: the direction between them seen from the robot vs on the field.
    const Eigen::Vector2d seen = sampleMeasurement(*b, random) - ma;
    const Eigen::Vector2d known = sensor.landmark(idB) - la;
    const double spread = std::hypot(a.distanceSigma, b->distanceSigma);
    if (std::abs(seen.norm() - known.norm()) > params.consistencyGate * spread) return std::nullopt;  // misidentified
    theta = fovea::normalizeAngle(std::atan2(known.y(), known.x()) - std::atan2(seen.y(), seen.x()));
  } else {
    theta = random.uniformAngle();
  }
  return poseFrom(la, ma, theta);
}

/// The intersections seen this cycle (indices into SensorModel::points()).
std::vector<std::size_t> seenIntersections(const SensorModel& sensor) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < sensor.points().size(); ++i)
    if (sensor.points()[i].kind == PointObservation::Kind::intersection) out.push_back(i);
  return out;
}

/// A random model intersection of the type, -1 if the field has none.
int randomIntersection(const FieldFeatures& model, LineIntersection::Type type, Random& random) {
  std::vector<int> matching;
  for (std::size_t i = 0; i < model.intersections.size(); ++i)
    if (model.intersections[i].type == type) matching.push_back(static_cast<int>(i));
  if (matching.empty()) return -1;
  return matching[random.uniformIndex(matching.size())];
}

/// Heading that turns the seen orientation onto the model's (an X's four arms alike).
double headingFrom(const FieldIntersection& m, double seen, Random& random) {
  double theta = m.orientation - seen;
  if (m.type == LineIntersection::Type::X)
    theta += 0.5 * std::numbers::pi * static_cast<double>(random.uniformIndex(4));
  return theta;
}

/// One oriented intersection (L and T carry a full heading) identified as a random model
/// intersection of its type.
std::optional<fovea::Pose2> fromIntersection(const SensorModel& sensor, const std::vector<std::size_t>& seen,
                                             Random& random, const SelfLocatorParameters& params) {
  const PointObservation& p = sensor.points()[seen[random.uniformIndex(seen.size())]];
  const int id = randomIntersection(sensor.fieldModel(), p.type, random);
  if (id < 0) return std::nullopt;
  const FieldIntersection& m = sensor.fieldModel().intersections[static_cast<std::size_t>(id)];
  const double orientation = p.orientation + random.gauss(params.intersectionOrientationDeviation);
  return poseFrom(m.position, samplePoint(p.position, p.covariance, random), headingFrom(m, orientation, random));
}

/// Two intersections identified as a model pair of their types at the seen distance apart: the
/// heading from the direction between them, checked against the first one's orientation.
std::optional<fovea::Pose2> fromIntersectionPair(const SensorModel& sensor, const std::vector<std::size_t>& seen,
                                                 Random& random, const SelfLocatorParameters& params) {
  const std::size_t i = random.uniformIndex(seen.size());
  std::size_t j = random.uniformIndex(seen.size() - 1);
  if (j >= i) ++j;
  const PointObservation& a = sensor.points()[seen[i]];
  const PointObservation& b = sensor.points()[seen[j]];
  const FieldFeatures& model = sensor.fieldModel();
  const int ia = randomIntersection(model, a.type, random);
  const int ib = randomIntersection(model, b.type, random);
  if (ia < 0 || ib < 0 || ia == ib) return std::nullopt;
  const FieldIntersection& ma = model.intersections[static_cast<std::size_t>(ia)];
  const FieldIntersection& mb = model.intersections[static_cast<std::size_t>(ib)];
  const Eigen::Vector2d pa = samplePoint(a.position, a.covariance, random);
  const Eigen::Vector2d pb = samplePoint(b.position, b.covariance, random);
  const Eigen::Vector2d seenDelta = pb - pa;
  const Eigen::Vector2d knownDelta = mb.position - ma.position;
  const double spread = std::sqrt(a.covariance.trace() + b.covariance.trace());
  if (std::abs(seenDelta.norm() - knownDelta.norm()) > params.consistencyGate * spread) return std::nullopt;
  const double theta = direction(knownDelta) - direction(seenDelta);
  double turn = fovea::angleDifference(a.orientation + theta, ma.orientation);
  if (ma.type == LineIntersection::Type::X) turn = std::remainder(turn, 0.5 * std::numbers::pi);
  if (std::abs(turn) > params.consistencyGate * params.intersectionOrientationDeviation) return std::nullopt;
  return poseFrom(ma.position, pa, theta);
}

/// The centre circle with a segment through its centre (the halfway line): the position from
/// the circle, the heading from the line up to a half turn.
std::optional<fovea::Pose2> fromCircleAndLine(const SensorModel& sensor, const PointObservation& circle, Random& random,
                                              const SelfLocatorParameters& params) {
  const FieldFeatures& model = sensor.fieldModel();
  if (model.halfwayLine < 0) return std::nullopt;
  std::vector<const SegmentObservation*> through;
  const double gate = params.consistencyGate * std::sqrt(circle.covariance.trace());
  for (const SegmentObservation& s : sensor.segments()) {
    const Eigen::Vector2d d = (s.to - s.from).normalized();
    const Eigen::Vector2d w = circle.position - s.from;
    if (std::abs(d.x() * w.y() - d.y() * w.x()) < gate) through.push_back(&s);
  }
  if (through.empty()) return std::nullopt;
  const SegmentObservation& s = *through[random.uniformIndex(through.size())];
  const FieldLine& halfway = model.lines[static_cast<std::size_t>(model.halfwayLine)];
  const Eigen::Vector2d seenDir =
      samplePoint(s.to, s.toCovariance, random) - samplePoint(s.from, s.fromCovariance, random);
  const double theta = direction(halfway.to - halfway.from) - direction(seenDir) +
                       std::numbers::pi * static_cast<double>(random.uniformIndex(2));
  return poseFrom(model.circleCentre, samplePoint(circle.position, circle.covariance, random), theta);
}

}  // namespace

std::optional<Candidate> CandidatePool::generateOne(const SensorModel& sensor, const FieldDimensions& field, double now,
                                                    Random& random, const SelfLocatorParameters& params) const {
  // Each generator whose features were seen this cycle is as likely as any other.
  enum Generator { landmarks, intersection, intersectionPair, circleAndLine };
  const std::vector<std::size_t> intersections = seenIntersections(sensor);
  const PointObservation* circle = nullptr;
  for (const PointObservation& p : sensor.points())
    if (p.kind == PointObservation::Kind::circle) circle = &p;
  std::vector<Generator> available;
  if (!sensor.observations().empty()) available.push_back(landmarks);
  if (!intersections.empty()) available.push_back(intersection);
  if (intersections.size() >= 2) available.push_back(intersectionPair);
  if (circle && !sensor.segments().empty()) available.push_back(circleAndLine);
  if (available.empty()) return std::nullopt;
  std::optional<fovea::Pose2> pose;
  switch (available[random.uniformIndex(available.size())]) {
    case landmarks:
      pose = fromLandmarks(sensor, random, params);
      break;
    case intersection:
      pose = fromIntersection(sensor, intersections, random, params);
      break;
    case intersectionPair:
      pose = fromIntersectionPair(sensor, intersections, random, params);
      break;
    case circleAndLine:
      pose = fromCircleAndLine(sensor, *circle, random, params);
      break;
  }
  if (!pose || std::abs(pose->x) > field.carpetHalfLength() || std::abs(pose->y) > field.carpetHalfWidth())
    return std::nullopt;
  Candidate c;
  c.pose = *pose;
  c.born = now;
  return c;
}

void CandidatePool::dropOld(double now, double timeout) {
  std::erase_if(candidates_, [&](const Candidate& c) { return now - c.born > timeout || now < c.born; });
}

}  // namespace self_locator
