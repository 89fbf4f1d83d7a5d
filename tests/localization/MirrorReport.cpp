// The symmetry of the 2024 field resolved by the team (docs/localization.md, "Symmetry"): three
// own robots on configs/scenarios/localization-2024-mirror.yaml, each on the localization-2024
// pipeline with team communication, as `fovea run` drives them (SimulationRun). At kKidnapTime
// `self` is carried onto its mirrored pose (a half turn about the centre mark, odometry unaware);
// the report times how long its estimate takes to follow (within 0.3 m and 0.3 rad for 1 s) and
// counts every robot's flips (the estimate jumping to the mirror image of last cycle's), false
// when the estimate was right before and wrong after. With the teammates' ball check on and off,
// seeds 1-5: build/bin/fovea-mirror-report [--robot N] [SEEDS] (run from the repository root).
// `--robot N` carries the N-th cognition robot instead (0: self, 1: keeper, 2: supporter): with a
// teammate mirrored, what it sends is a bad ball for the others, which must not flip.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "LocalizationRig.h"
#include "SimulationRun.h"
#include "fovea/Config.h"
#include "fovea/testing/Harness.h"

namespace {

constexpr double kKidnapTime = 15.0;       // s
constexpr double kDuration = 30.0;         // s
constexpr double kRight = 0.5;             // m, an estimate within this of the truth is right
constexpr double kRecoveredHeading = 0.3;  // rad, besides RecoveryTimer's 0.3 m

struct Figures {
  std::optional<double> recovery;  // s after the kidnap
  int flips = 0;                   // estimates jumping to last cycle's mirror image, all robots
  int falseFlips = 0;              // of them, from a right estimate to a wrong one
  double trackingRmse = 0.0;       // m, every robot while not kidnapped
};

bool isFlip(const RobotPose& before, const RobotPose& after) {
  const Eigen::Vector2d b(before.x, before.y);
  const Eigen::Vector2d a(after.x, after.y);
  return (a - b).norm() > 1.0 && (a + b).norm() < 0.3 &&
         std::abs(fovea::angleDifference(after.theta, before.theta + std::numbers::pi)) < 0.3;
}

double error(const RobotPose& p, const fovea::Pose2& truth) { return std::hypot(p.x - truth.x, p.y - truth.y); }

Figures measure(bool teamBallCheck, std::uint64_t seed, std::size_t kidnapped) {
  fovea::ConfigSchema schema;
  schema.pathKeys = {"field", "scenario"};
  fovea::PipelineConfig config = fovea::loadConfig("configs/experiments/pipelines/localization-2024.yaml", schema);
  config.parameters["SelfLocator"]["teamBallCheck"] = fovea::Located{YAML::Node(teamBallCheck), {}};
  config.parameters["SelfLocator"]["seed"] = fovea::Located{YAML::Node(static_cast<int>(seed)), {}};
  fovea::cli::SimulationRun run(config, fovea::testing::plugins(), seed,
                                "configs/scenarios/localization-2024-mirror.yaml");
  Figures f;
  RecoveryTimer timer(kKidnapTime);
  std::vector<RobotPose> last(run.robotCount());
  double squares = 0.0;
  int samples = 0;
  bool done = false;
  while (run.world().time() < kDuration) {
    if (!done && run.world().time() >= kKidnapTime) {
      const fovea::Pose2 p = run.world().robotPose(run.worldIndex(kidnapped));
      run.world().setRobotPose(run.worldIndex(kidnapped),
                               fovea::Pose2(-p.x, -p.y, fovea::normalizeAngle(p.theta + std::numbers::pi)));
      done = true;
    }
    run.runCycle();
    for (std::size_t r = 0; r < run.robotCount(); ++r) {
      const RobotPose& pose = run.pipeline(r).blackboard().get<RobotPose>();
      const fovea::Pose2 truth = run.world().robotPose(run.worldIndex(r));
      const double e = error(pose, truth);
      if (run.world().time() > 1.0 && isFlip(last[r], pose)) {
        ++f.flips;
        f.falseFlips += error(last[r], truth) < kRight && e >= kRight ? 1 : 0;
      }
      last[r] = pose;
      if (r == kidnapped && done) {
        const bool headingRight = std::abs(fovea::angleDifference(pose.theta, truth.theta)) < kRecoveredHeading;
        timer.add(run.world().time(), headingRight ? e : kRight);
      } else if (run.world().time() >= 10.0) {
        squares += e * e;
        ++samples;
      }
    }
  }
  f.recovery = timer.recoveryTime();
  f.trackingRmse = samples > 0 ? std::sqrt(squares / samples) : 0.0;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::uint64_t> seeds;
  std::size_t kidnapped = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--robot" && i + 1 < argc) {
      kidnapped = std::strtoull(argv[++i], nullptr, 10);
      if (kidnapped > 2) {
        std::fprintf(stderr, "--robot must be 0 (self), 1 (keeper) or 2 (supporter)\n");
        return 2;
      }
    } else {
      seeds.push_back(std::strtoull(argv[i], nullptr, 10));
    }
  }
  if (seeds.empty()) seeds = {1, 2, 3, 4, 5};
  static const char* kNames[] = {"self", "keeper", "supporter"};
  std::printf("kidnap of '%s' onto its mirrored pose at %.0f s, runs of %.0f s\n", kNames[kidnapped], kKidnapTime,
              kDuration);
  std::printf("| team ball check | seed | recovery | flips / false | tracking RMSE (not kidnapped) [m] |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const bool check : {true, false}) {
    double sum = 0.0;
    int recovered = 0;
    int flips = 0;
    int falseFlips = 0;
    for (const std::uint64_t seed : seeds) {
      const Figures f = measure(check, seed, kidnapped);
      std::printf("| %s | %llu | %s | %d / %d | %.3f |\n", check ? "on" : "off", static_cast<unsigned long long>(seed),
                  seconds(f.recovery).c_str(), f.flips, f.falseFlips, f.trackingRmse);
      std::fflush(stdout);
      if (f.recovery) {
        sum += *f.recovery;
        ++recovered;
      }
      flips += f.flips;
      falseFlips += f.falseFlips;
    }
    std::printf("check %s: recovered %d of %zu, mean recovery %s, flips %d, false flips %d\n", check ? "on" : "off",
                recovered, seeds.size(), recovered > 0 ? seconds(sum / recovered).c_str() : "-", flips, falseFlips);
  }
  return 0;
}
