#pragma once

// The mirror kidnap with teammates (docs/localization.md, "Symmetry"), shared by
// fovea-mirror-report and the pipeline test: three own robots on
// configs/scenarios/localization-2024-mirror.yaml, each on the localization-2024 pipeline with team
// communication, as `fovea run` drives them (SimulationRun). At kMirrorKidnapTime one robot is
// carried onto its mirrored pose (a half turn about the centre mark, odometry unaware); its
// recovery is timed (within 0.3 m and 0.3 rad for 1 s) and every robot's flips (the estimate
// jumping to the mirror image of last cycle's) are counted, false when the estimate was right
// before and wrong after. Run from the repository root.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <vector>

#include "LocalizationRig.h"
#include "SimulationRun.h"
#include "fovea/Config.h"
#include "fovea/testing/Harness.h"

namespace mirror_run {

inline constexpr double kKidnapTime = 15.0;       // s
inline constexpr double kDuration = 30.0;         // s
inline constexpr double kRight = 0.5;             // m, an estimate within this of the truth is right
inline constexpr double kRecoveredHeading = 0.3;  // rad, besides RecoveryTimer's 0.3 m

struct Figures {
  std::optional<double> recovery;  // s after the kidnap
  int flips = 0;                   // estimates jumping to last cycle's mirror image, all robots
  int falseFlips = 0;              // of them, from a right estimate to a wrong one
  double trackingRmse = 0.0;       // m, every robot while not kidnapped
};

inline bool isFlip(const RobotPose& before, const RobotPose& after) {
  const Eigen::Vector2d b(before.x, before.y);
  const Eigen::Vector2d a(after.x, after.y);
  return (a - b).norm() > 1.0 && (a + b).norm() < 0.3 &&
         std::abs(fovea::angleDifference(after.theta, before.theta + std::numbers::pi)) < 0.3;
}

inline double error(const RobotPose& p, const fovea::Pose2& truth) { return std::hypot(p.x - truth.x, p.y - truth.y); }

inline Figures measure(bool teamBallCheck, std::uint64_t seed, std::size_t kidnapped) {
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

}  // namespace mirror_run
