#include "CandidatePool.h"

#include <algorithm>
#include <cmath>

#include "fovea/math/Angle.h"

namespace self_locator {

namespace {

constexpr int kGenerationAttempts = 8;

Eigen::Vector2d sampleMeasurement(const Observation& o, Random& random) {
  const double d = std::max(0.0, o.distance + random.gauss(o.distanceSigma));
  const double bearing = o.bearing + random.gauss(o.bearingSigma);
  return {d * std::cos(bearing), d * std::sin(bearing)};
}

}  // namespace

void CandidatePool::mature(const SensorModel& sensor, const SelfLocatorParameters& params) {
  std::erase_if(candidates_, [&](Candidate& c) {
    for (const Observation& o : sensor.observations()) {
      const auto [id, error] = sensor.bestMatch(c.pose, o);
      if (error > params.consistencyGate * params.consistencyGate) return true;
      c.landmarks |= 1u << id;
    }
    return false;
  });
}

void CandidatePool::generate(const SensorModel& sensor, const FieldDimensions& field, double now, Random& random,
                             const SelfLocatorParameters& params) {
  if (!params.maturing) candidates_.clear();
  for (int k = 0; k < params.candidatesPerCycle; ++k) {
    for (int attempt = 0; attempt < kGenerationAttempts; ++attempt) {
      if (auto c = generateOne(sensor, field, now, random, params)) {
        if (static_cast<int>(candidates_.size()) >= params.candidatePoolSize) candidates_.erase(candidates_.begin());
        candidates_.push_back(*c);
        break;
      }
    }
  }
}

std::optional<Candidate> CandidatePool::generateOne(const SensorModel& sensor, const FieldDimensions& field, double now,
                                                    Random& random, const SelfLocatorParameters& params) const {
  // From two different landmarks seen together the pose follows (the heading from the direction
  // between them, the position from the first); from one, a pose on the circle of its measured
  // distance with a random heading.
  const std::vector<Observation>& observations = sensor.observations();
  const std::size_t n = observations.size();
  const Observation& a = observations[random.uniformIndex(n)];
  const int idA = a.ids[random.uniformIndex(static_cast<std::size_t>(a.idCount))];
  const Eigen::Vector2d ma = sampleMeasurement(a, random);
  Candidate c;
  c.born = now;
  c.landmarks = 1u << idA;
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
    c.landmarks |= 1u << idB;
  } else {
    theta = random.uniformAngle();
  }
  c.pose = fovea::Pose2(la - fovea::Pose2(0.0, 0.0, theta).rotation() * ma, theta);
  if (std::abs(c.pose.x) > field.carpetHalfLength() || std::abs(c.pose.y) > field.carpetHalfWidth())
    return std::nullopt;
  return c;
}

void CandidatePool::dropOld(double now, double timeout) {
  std::erase_if(candidates_, [&](const Candidate& c) { return now - c.born > timeout || now < c.born; });
}

}  // namespace self_locator
