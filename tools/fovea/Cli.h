#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "fovea/Config.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"

namespace fovea::cli {

/// Exit codes of the fovea program.
enum ExitCode : int {
  kOk = 0,
  kInvalidInput = 1,  ///< bad configuration, scenario, log or packet: one line on standard error
  kUsage = 2,         ///< bad command line
  kRuntimeFailure = 3,  ///< a module failed while running
};

/// Raised for invalid input outside configuration files (logs, packets); exit code 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The keys a pipeline file may have beyond the framework's own.
ConfigSchema pipelineSchema();

/// The registry for a configuration: the default search path plus the config's pluginPath.
std::unique_ptr<Registry> makeRegistry(const PipelineConfig* config = nullptr);

/// The platform a configuration runs on: the simulator if it names a scenario, else none.
PlatformSpec platformFor(const PipelineConfig& config);

nlohmann::json moduleJson(const ModuleInfo& info);
nlohmann::json timingJson(const Pipeline& pipeline);
void printTimingTable(const Pipeline& pipeline, std::ostream& out);

/// The JSON form of the pipeline's EvaluationMetrics, or {} when no module provides it.
nlohmann::json metricsOf(const Pipeline& pipeline);
/// The names a run records with --log: the configuration's `log:` list, else the platform's inputs.
std::vector<std::string> loggedRepresentations(const PipelineConfig& config, const Pipeline& pipeline, const PlatformSpec& platform);
std::uint64_t residentBytes();

void addModulesCommand(CLI::App& app);
void addReplayCommand(CLI::App& app);
/// `fovea view LOG`: a log in the live viewer.
void addViewCommand(CLI::App& app);
void addCheckCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addInspectCommand(CLI::App& app);
/// `experiment list`, `experiment run NAME|FILE` and the paper's experiments by name.
void addExperimentCommand(CLI::App& app);
/// `fovea perceive IMAGE...`: the perception chain on image files.
void addPerceiveCommand(CLI::App& app);

}  // namespace fovea::cli
