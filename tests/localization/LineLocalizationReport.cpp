// Line-based localization on the 2024 field (configs/scenarios/localization-2024.yaml, docs/localization.md):
// tracking, a kidnap across the field, a kidnap onto the mirrored pose, and sensor resets counted
// against the ground truth, with maturing on and off: build/bin/fovea-line-localization-report
// (run from the repository root). Fixed seeds; the same build prints the same numbers.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "LocalizationRig.h"

namespace {

constexpr double kDuration = 60.0;    // s
constexpr double kKidnapTime = 30.0;  // s
// A reset sample farther than this from the true pose is a reset onto a wrong pose.
constexpr double kWrongPosition = 0.5;     // m
constexpr double kWrongHeading = 0.5;      // rad
constexpr double kRecoveredHeading = 0.3;  // rad, besides RecoveryTimer's 0.3 m
const std::vector<std::uint64_t> kSeeds = {1, 2, 3, 4, 5};

enum class Kidnap { none, across, mirrored };

struct Figures {
  TrackingFigures tracking;
  std::optional<double> recovery;  // s, kidnapped runs
  int resets = 0;                  // samples put into the set by sensor resetting
  int falseResets = 0;             // of them, onto a wrong pose
  double moduleMean = 0.0;         // s per cycle, SelfLocator
};

LocalizationRig::Setup setup(bool maturing, std::uint64_t seed) {
  LocalizationRig::Setup s;
  s.scenario = "configs/scenarios/localization-2024.yaml";
  s.worldSeed = seed;
  // The experiment's figure eight through the centre mark.
  s.waypoints = {{0.0, 0.0}, {3.0, 2.0}, {3.0, -2.0}, {0.0, 0.0}, {-3.0, 2.0}, {-3.0, -2.0}};
  s.selfLocator["maturing"] = YAML::Node(maturing);
  s.selfLocator["seed"] = YAML::Node(static_cast<int>(seed));
  s.selfLocator["startPose"] = YAML::Load("[-3.0, -2.0, 0.588]");
  s.selfLocator["startDeviation"] = YAML::Load("[0.1, 0.1, 0.1]");
  s.tilt = 0.4;
  return s;
}

Figures measure(bool maturing, std::uint64_t seed, Kidnap kidnap) {
  Figures f;
  LocalizationRig rig(setup(maturing, seed));
  TrackingStatistics stats;
  RecoveryTimer timer(kKidnapTime);
  bool kidnapped = false;
  rig.runUntil(kDuration, [&] {
    const fovea::Pose2 truth = rig.truth();
    for (const Eigen::Vector3d& r : rig.pose().resets) {
      ++f.resets;
      const bool wrong = std::hypot(r.x() - truth.x, r.y() - truth.y) > kWrongPosition ||
                         std::abs(fovea::angleDifference(r.z(), truth.theta)) > kWrongHeading;
      f.falseResets += wrong ? 1 : 0;
    }
    if (kidnap != Kidnap::none && !kidnapped && rig.time() >= kKidnapTime) {
      const fovea::Pose2 p = rig.world().robotPose(rig.robot());
      // Carried away, odometry unaware: across the field and turned, or onto the pose that looks
      // exactly alike on a white-goal field (a half turn about the centre mark).
      const fovea::Pose2 to = kidnap == Kidnap::across
                                  ? fovea::Pose2(-p.x, -0.5 * p.y, fovea::normalizeAngle(p.theta + 2.0))
                                  : fovea::Pose2(-p.x, -p.y, fovea::normalizeAngle(p.theta + std::numbers::pi));
      rig.world().setRobotPose(rig.robot(), to);
      kidnapped = true;
      return;
    }
    // Recovered means the heading too: on the figure eight through the centre mark the mirrored
    // pose passes within centimetres of the true position, facing the other way.
    if (kidnapped) timer.add(rig.time(), rig.headingError() < kRecoveredHeading ? rig.positionError() : kWrongPosition);
    if (kidnap == Kidnap::none) stats.add(rig.time(), rig.positionError(), rig.headingError());
  });
  f.tracking = stats.figures();
  f.recovery = timer.recoveryTime();
  for (const auto& t : rig.pipeline().moduleTimings())
    if (t.name == "SelfLocator") f.moduleMean = t.time.mean();
  return f;
}

}  // namespace

int main() {
  std::printf(
      "localization-2024 scenario, 9 x 6 m white-goal field, figure eight with a head sweep; %.0f s runs, figures "
      "after 10 s;\n",
      kDuration);
  std::printf(
      "kidnaps at %.0f s (recovered: below 0.3 m and 0.3 rad for 1 s); resets: samples injected, false: > %.1f m or > "
      "%.1f rad off "
      "the truth\n",
      kKidnapTime, kWrongPosition, kWrongHeading);
  std::printf("%-5s %-8s | %-11s %-14s %-8s %-7s %-7s | %-12s %-7s %-7s | %-12s %-7s %-7s | %s\n", "seed", "maturing",
              "posRMSE [m]", "headRMSE [rad]", "lost [%]", "resets", "false", "across rec.", "resets", "false",
              "mirror rec.", "resets", "false", "SelfLocator [ms]");
  for (const bool maturing : {true, false}) {
    int resets[3] = {0, 0, 0};
    int falseResets[3] = {0, 0, 0};
    double position = 0.0, heading = 0.0, across = 0.0, mirrored = 0.0;
    int acrossRecovered = 0, mirroredRecovered = 0;
    for (const std::uint64_t seed : kSeeds) {
      const Figures t = measure(maturing, seed, Kidnap::none);
      const Figures a = measure(maturing, seed, Kidnap::across);
      const Figures m = measure(maturing, seed, Kidnap::mirrored);
      std::printf("%-5llu %-8s | %-11.3f %-14.3f %-8.1f %-7d %-7d | %-12s %-7d %-7d | %-12s %-7d %-7d | %.3f\n",
                  static_cast<unsigned long long>(seed), maturing ? "on" : "off", t.tracking.positionRmse,
                  t.tracking.headingRmse, 100.0 * t.tracking.lostShare, t.resets, t.falseResets,
                  seconds(a.recovery).c_str(), a.resets, a.falseResets, seconds(m.recovery).c_str(), m.resets,
                  m.falseResets, 1e3 * t.moduleMean);
      std::fflush(stdout);
      position += t.tracking.positionRmse;
      heading += t.tracking.headingRmse;
      const Figures* runs[3] = {&t, &a, &m};
      for (int k = 0; k < 3; ++k) {
        resets[k] += runs[k]->resets;
        falseResets[k] += runs[k]->falseResets;
      }
      if (a.recovery) {
        across += *a.recovery;
        ++acrossRecovered;
      }
      if (m.recovery) {
        mirrored += *m.recovery;
        ++mirroredRecovered;
      }
    }
    const double n = static_cast<double>(kSeeds.size());
    std::printf(
        "total %-8s | %-11.3f %-14.3f %-8s %-7d %-7d | %-12s %-7d %-7d | %-12s %-7d %-7d | across recovered %d of %zu, "
        "mirror %d of %zu\n",
        maturing ? "on" : "off", position / n, heading / n, "", resets[0], falseResets[0],
        seconds(acrossRecovered ? std::optional<double>(across / acrossRecovered) : std::nullopt).c_str(), resets[1],
        falseResets[1],
        seconds(mirroredRecovered ? std::optional<double>(mirrored / mirroredRecovered) : std::nullopt).c_str(),
        resets[2], falseResets[2], acrossRecovered, kSeeds.size(), mirroredRecovered, kSeeds.size());
  }
  return 0;
}
