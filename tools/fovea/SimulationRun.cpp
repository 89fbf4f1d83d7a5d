#include "SimulationRun.h"

#include "SimulatorPlatform.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/WalkRequest.h"

namespace fovea::cli {

std::filesystem::path scenarioOf(const PipelineConfig& config, const std::filesystem::path& override) {
  if (!override.empty()) return override;
  return config.has("scenario") ? config.path("scenario") : std::filesystem::path();
}

SimulationRun::SimulationRun(const PipelineConfig& config, const Registry& registry, std::uint64_t seed,
                             const std::filesystem::path& scenario, const std::filesystem::path& field)
    : cycleTime_(config.cycleTime) {
  const std::filesystem::path scenarioFile = scenarioOf(config, scenario);
  if (scenarioFile.empty()) throw ConfigError(config.file.string() + ": no 'scenario' to simulate");
  const std::filesystem::path fieldFile = !field.empty() ? field : (config.has("field") ? config.path("field") : std::filesystem::path());
  world_ = SimulatedWorld::fromFiles(scenarioFile, seed, fieldFile);
  robots_ = world_->cognitionRobots();
  if (robots_.empty()) throw ConfigError(scenarioFile.string() + ": no robot has controller 'cognition'");
  const PlatformSpec platform = simulatorPlatformSpec();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    // The robot's own parameters from the scenario win over the configuration's; the pipeline
    // checks them like any other (unknown module or parameter, type, range).
    PipelineConfig own = config;
    const ScenarioRobot& setup = world_->robotSetup(robots_[i]);
    const std::string file = world_->scenario().file.string();
    for (const auto& module : setup.parameters) {
      const std::string name = module.first.as<std::string>();
      if (!module.second.IsMap()) throw ConfigError(locationOf(module.second, file), "parameters of '" + name + "' must be a map");
      own.parameterModules[name] = locationOf(module.first, file);
      for (const auto& p : module.second) own.parameters[name][p.first.as<std::string>()] = {p.second, locationOf(p.first, file)};
    }
    pipelines_.push_back(std::make_unique<Pipeline>(own, registry, platform));
  }
}

void SimulationRun::runCycle() {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Pipeline& p = *pipelines_[i];
    world_->fillInputs(robots_[i], p.blackboard());
    p.runCycle();
    world_->applyRequests(robots_[i], p.blackboard().get<HeadJointRequest>(), p.blackboard().get<WalkRequest>());
  }
  world_->step(cycleTime_);
}

}  // namespace fovea::cli
