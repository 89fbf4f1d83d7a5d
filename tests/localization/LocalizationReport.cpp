// Localization figures in the fig2 scenario, walking with a head sweep, with particle maturing on
// and off side by side: build/bin/fovea-localization-report (run from the repository root).
// Fixed seeds; the same build prints the same numbers.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "LocalizationRig.h"

namespace {

struct Figures {
  TrackingFigures tracking;
  double moduleMean = 0.0;         // s per cycle, SelfLocator, from the pipeline's own statistics
  double moduleP99 = 0.0;          // s
  std::optional<double> recovery;  // s
  TrackingFigures global;
  std::optional<double> globalConvergence;  // s
};

constexpr double kDuration = 60.0;    // s
constexpr double kKidnapTime = 30.0;  // s
const std::vector<std::uint64_t> kSeeds = {1, 2, 3, 4, 5};

LocalizationRig::Setup setup(bool maturing, std::uint64_t seed, bool knownStart) {
  LocalizationRig::Setup s;
  s.worldSeed = seed;
  s.waypoints = LocalizationRig::fieldLoop();
  s.selfLocator["maturing"] = YAML::Node(maturing);
  s.selfLocator["seed"] = YAML::Node(static_cast<int>(seed));
  if (knownStart) s.selfLocator["startPose"] = YAML::Load("[-0.5, 0.0, 0.0]");
  return s;
}

Figures measure(bool maturing, std::uint64_t seed) {
  Figures f;
  {
    LocalizationRig rig(setup(maturing, seed, true));
    TrackingStatistics stats;
    rig.runUntil(kDuration, [&] { stats.add(rig.time(), rig.positionError(), rig.headingError()); });
    f.tracking = stats.figures();
    for (const auto& t : rig.pipeline().moduleTimings()) {
      if (t.name != "SelfLocator") continue;
      f.moduleMean = t.time.mean();
      f.moduleP99 = t.time.percentile(0.99);
    }
  }
  {
    LocalizationRig rig(setup(maturing, seed, true));
    RecoveryTimer timer(kKidnapTime);
    bool kidnapped = false;
    rig.runUntil(kDuration, [&] {
      if (!kidnapped && rig.time() >= kKidnapTime) {
        // Carried across the field and turned: odometry knows nothing of it.
        const fovea::Pose2 p = rig.world().robotPose(rig.robot());
        rig.world().setRobotPose(rig.robot(), fovea::Pose2(-p.x, -0.5 * p.y, fovea::normalizeAngle(p.theta + 2.0)));
        kidnapped = true;
      }
      if (kidnapped) timer.add(rig.time(), rig.positionError());
    });
    f.recovery = timer.recoveryTime();
  }
  {
    LocalizationRig rig(setup(maturing, seed, false));
    TrackingStatistics stats;
    RecoveryTimer timer(0.0);
    rig.runUntil(kDuration, [&] {
      stats.add(rig.time(), rig.positionError(), rig.headingError());
      timer.add(rig.time(), rig.positionError());
    });
    f.global = stats.figures();
    f.globalConvergence = timer.recoveryTime();
  }
  return f;
}

}  // namespace

int main() {
  std::printf("fig2 scenario, 2011 field, walking a loop with a head sweep; %.0f s runs, figures after 10 s;\n",
              kDuration);
  std::printf("kidnap at %.0f s (recovered: below 0.3 m for 1 s); global: unknown start, time to the same criterion\n",
              kKidnapTime);
  std::printf("%-5s %-8s | %-11s %-14s %-8s %-11s | %-14s %-11s | %-s\n", "seed", "maturing", "posRMSE [m]",
              "headRMSE [rad]", "lost [%]", "kidnap rec.", "global posRMSE", "global conv.",
              "SelfLocator mean/p99 [ms]");
  for (const bool maturing : {true, false}) {
    double position = 0.0, heading = 0.0, lost = 0.0, recovery = 0.0;
    int recovered = 0;
    for (const std::uint64_t seed : kSeeds) {
      const Figures f = measure(maturing, seed);
      std::printf("%-5llu %-8s | %-11.3f %-14.3f %-8.1f %-11s | %-14.3f %-11s | %.3f / %.3f\n",
                  static_cast<unsigned long long>(seed), maturing ? "on" : "off", f.tracking.positionRmse,
                  f.tracking.headingRmse, 100.0 * f.tracking.lostShare, seconds(f.recovery).c_str(),
                  f.global.positionRmse, seconds(f.globalConvergence).c_str(), 1e3 * f.moduleMean, 1e3 * f.moduleP99);
      std::fflush(stdout);
      position += f.tracking.positionRmse;
      heading += f.tracking.headingRmse;
      lost += f.tracking.lostShare;
      if (f.recovery) {
        recovery += *f.recovery;
        ++recovered;
      }
    }
    const double n = static_cast<double>(kSeeds.size());
    std::printf("mean  %-8s | %-11.3f %-14.3f %-8.1f %-11s | recovered %d of %zu kidnaps\n", maturing ? "on" : "off",
                position / n, heading / n, 100.0 * lost / n,
                seconds(recovered ? std::optional<double>(recovery / recovered) : std::nullopt).c_str(), recovered,
                kSeeds.size());
  }
  return 0;
}
