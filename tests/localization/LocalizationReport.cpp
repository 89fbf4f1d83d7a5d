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
  std::optional<double> recovery;  // s
  TrackingFigures global;
  std::optional<double> globalConvergence;  // s
};

constexpr double kDuration = 60.0;  // s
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

std::string seconds(const std::optional<double>& t) {
  char buffer[32];
  if (!t) return "never";
  std::snprintf(buffer, sizeof buffer, "%.2f s", *t);
  return buffer;
}

}  // namespace

int main() {
  std::printf("fig2 scenario, 2011 field, walking a loop with a head sweep; %.0f s runs, figures after 10 s\n", kDuration);
  std::printf("%-6s %-9s | %-13s %-13s %-9s %-12s | %-13s %-12s\n", "seed", "maturing", "posRMSE [m]", "headRMSE [rad]", "lost [%]",
              "kidnap rec.", "global posRMSE", "global conv.");
  for (const std::uint64_t seed : kSeeds) {
    for (const bool maturing : {true, false}) {
      const Figures f = measure(maturing, seed);
      std::printf("%-6llu %-9s | %-13.3f %-14.3f %-9.1f %-12s | %-14.3f %-12s\n", static_cast<unsigned long long>(seed),
                  maturing ? "on" : "off", f.tracking.positionRmse, f.tracking.headingRmse, 100.0 * f.tracking.lostShare,
                  seconds(f.recovery).c_str(), f.global.positionRmse, seconds(f.globalConvergence).c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
