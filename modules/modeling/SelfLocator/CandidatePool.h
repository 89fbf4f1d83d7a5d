#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "Random.h"
#include "SelfLocatorParameters.h"
#include "SensorModel.h"
#include "fovea/math/Pose2.h"
#include "representations/platform/FieldDimensions.h"

namespace self_locator {

/// A pose generated from observations, maturing until it may replace a particle.
struct Candidate {
  fovea::Pose2 pose;
  /// Bit per landmark that observations of later cycles matched; the landmarks the candidate was
  /// made from do not count, however many they were.
  std::uint64_t landmarks = 0;
  double born = 0.0;  // s
};

/// Sensor resetting with maturing (see SelfLocator.cpp): the candidates generated from the
/// observations, checked against every later observation.
class CandidatePool {
 public:
  /// Adds each observation's best-matching landmark to every candidate; drops those that more
  /// than inconsistentShare of the observations contradict (beyond consistencyGate).
  void mature(const SensorModel& sensor, const SelfLocatorParameters& params);
  /// Generates candidatesPerCycle new candidates (each in up to a few attempts), dropping the
  /// oldest beyond candidatePoolSize. Without maturing only this cycle's candidates are kept.
  /// `near` (the current estimate) picks between a pose and its mirror image on a field whose
  /// two halves look alike.
  void generate(const SensorModel& sensor, const FieldDimensions& field, double now, Random& random,
                const SelfLocatorParameters& params, const std::optional<fovea::Pose2>& near);
  /// Drops the candidates older than candidateTimeout (and any from the future).
  void dropOld(double now, double timeout);

  std::vector<Candidate>& candidates() { return candidates_; }

 private:
  std::optional<Candidate> generateOne(const SensorModel& sensor, const FieldDimensions& field, double now,
                                       Random& random, const SelfLocatorParameters& params) const;

  std::vector<Candidate> candidates_;
};

}  // namespace self_locator
