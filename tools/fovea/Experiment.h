// An experiment file (configs/experiments/*.yaml, schema in docs/experiments.md): a pipeline,
// variants overlaid on it, seeds, duration, the metrics to report and the paper's figures.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "Scenario.h"
#include "fovea/Config.h"

namespace fovea::cli {

/// A position given in the field frame, or relative to the first cognition robot's start pose.
struct ScenarioPoint {
  Eigen::Vector2d value = Eigen::Vector2d::Zero();
  bool ahead = false;  ///< `value` is in the frame of the robot's start pose
};

/// A variant's edit of one scenario obstacle (by index in the scenario's `obstacles`).
struct ObstacleEdit {
  std::size_t index = 0;
  std::optional<ScenarioPoint> position;
  std::optional<std::vector<std::pair<ScenarioPoint, double>>> waypoints;  ///< point, speed m/s
};

struct ExperimentVariant {
  std::string name;
  Location where;
  std::map<std::string, Located> providers;
  std::map<std::string, std::map<std::string, Located>> parameters;
  std::vector<ObstacleEdit> obstacles;
  std::filesystem::path scenarioFile;       ///< empty: the pipeline's scenario
  std::filesystem::path lightingFile;       ///< a scenario whose light and hall replace the scene's; empty: none
  YAML::Node label;                         ///< map copied into the variant's results
  std::map<std::string, double> reference;  ///< metric path -> the paper's value
};

struct Experiment {
  std::filesystem::path file;
  std::string name;  ///< the file's stem
  std::string description;
  std::string report;  ///< obstacle-accuracy, ghosts, gaze-coverage, timing
  std::filesystem::path pipeline;
  std::uint64_t seeds = 1;
  double duration = 0.0;  ///< s per run
  std::vector<std::string> metrics;
  std::vector<ExperimentVariant> variants;
};

/// Loads and checks an experiment file: unknown keys, types, ranges, metric names and report
/// kinds are ConfigErrors with file:line:col. Parameters and providers are checked when the
/// pipeline is built (the pipeline's parameter codec), before any run starts.
Experiment loadExperiment(const std::filesystem::path& file);

/// The directories searched for experiment names: <dir of fovea>/../share/fovea/configs/experiments,
/// then, in a build tree, the source tree's configs/experiments.
std::vector<std::filesystem::path> experimentDirectories();
/// An experiment file from a name (searched in experimentDirectories()) or a path to a file.
std::filesystem::path findExperiment(const std::string& nameOrFile);

/// A pipeline file for `fovea run` and `check`: the file if it exists, else the pipeline of the
/// experiment of that name (`fovea run gaze-coverage`).
std::filesystem::path pipelineFile(const std::string& fileOrExperiment);

/// The pipeline of one variant: the experiment's pipeline with the variant's providers and
/// parameters overlaid.
PipelineConfig variantConfig(const PipelineConfig& base, const ExperimentVariant& variant);
/// The scenario of one variant: its own scenario file or `base`, with the variant's obstacle edits.
Scenario variantScenario(const Scenario& base, const ExperimentVariant& variant);

/// The names the `metrics` list may hold (paths into EvaluationMetrics' JSON).
const std::vector<std::string>& knownMetrics();

}  // namespace fovea::cli
