// The reports of `fovea experiment`: one table and JSON layout per report kind (the paper's
// Table I, the ghost figures, Table II, Fig. 6), from the runs' EvaluationMetrics.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "Experiment.h"
#include "fovea/Config.h"

namespace fovea::cli {

/// s: when gaze-coverage draws its Fig. 5 panels (seed 1 of each variant, with --out).
constexpr double kFigureTime = 30.0;

/// Mean and standard deviation (of the population: the seeds run are all there are) of a figure
/// over runs, as every report prints them.
struct Spread {
  double mean = 0.0;
  double std = 0.0;
};
Spread spread(const std::vector<double>& values);

struct ExperimentOptions {
  std::uint64_t seeds = 0;  ///< 0: the file's
  std::uint64_t seed = 1;
  double duration = 0.0;  ///< s, 0: the file's
  std::string out;
  bool json = false;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::string> variants;
  std::string pose;      ///< empty: the pipeline's RobotPose provider
  std::string pipeline;  ///< empty: the experiment's
  double switchTime = -1.0;
  std::map<std::string, std::map<std::string, double>> parameters;  ///< command-line overrides
};

struct RunPlan {
  std::string variant;
  PipelineConfig config;
  Scenario scenario;
  std::uint64_t seed = 1;
  double duration = 0.0;
  std::string report;
  bool first = false;  ///< the variant's first seed
};

/// One cycle of the timing report, ms.
struct CycleTime {
  double time;
  std::uint64_t cycle;
  std::string role;
  double mapping;
  double entropy;
};

struct RunResult {
  nlohmann::json metrics;         ///< EvaluationMetrics at the end of the run
  std::vector<CycleTime> cycles;  ///< timing only
};

struct ExperimentOutcome {
  const Experiment& experiment;
  const std::vector<RunPlan>& plans;
  const std::vector<RunResult>& results;
  std::string pose;  ///< where RobotPose came from, labelled ("ground truth (GroundTruthPose)")
};

/// "ground truth (GroundTruthPose)", "localized (SelfLocator)", else the provider's name.
std::string poseLabel(const std::string& provider);
void writeReport(const ExperimentOutcome& outcome, const ExperimentOptions& options);
/// Writes `results` to `out`/`file` (creating `out`); nothing when `out` is empty.
void save(const std::string& out, const std::string& file, const nlohmann::json& results);
void listExperiments(std::ostream& out);

}  // namespace fovea::cli
