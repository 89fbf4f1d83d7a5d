#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "GameControllerBroadcaster.h"
#include "Scenario.h"
#include "SimulatedWorld.h"
#include "fovea/Config.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"

namespace fovea::cli {

/// The platform loop on the embedded simulator: one pipeline per robot of the scenario whose
/// controller is cognition, all from the same configuration. Per cycle: the scenario's
/// GameController (if any) broadcasts, the world writes each robot's inputs, its pipeline runs,
/// its head, walk and kick requests go back to the world, the world advances by the configured
/// cycle time, and the GameController hears of the goals of that step.
class SimulationRun {
 public:
  /// `scenario` and `field`, if not empty, override the configuration's.
  SimulationRun(const PipelineConfig& config, const Registry& registry, std::uint64_t seed,
                const std::filesystem::path& scenario = {}, const std::filesystem::path& field = {});
  /// On a scenario already loaded (an experiment's variant edits it); the configuration's
  /// `field:` still overrides the scenario's.
  SimulationRun(const PipelineConfig& config, const Registry& registry, std::uint64_t seed, const Scenario& scenario);

  void runCycle();

  SimulatedWorld& world() { return *world_; }
  /// The scenario's GameController, or null when the scenario has no `gameController:`.
  const GameControllerBroadcaster* gameController() const { return gameController_.get(); }
  /// With a GameController: once per simulated second, the time, the GameController's state, the
  /// score and every cognition robot's RobotRole ("-" without one), as CSV lines with a header.
  const std::vector<std::string>& matchTimeline() const { return timeline_; }
  std::size_t robotCount() const { return pipelines_.size(); }
  Pipeline& pipeline(std::size_t i) { return *pipelines_.at(i); }
  std::size_t worldIndex(std::size_t i) const { return robots_.at(i); }
  const std::string& robotName(std::size_t i) const { return world_->robotSetup(robots_.at(i)).name; }

 private:
  void build(const PipelineConfig& config, const Registry& registry);

  std::unique_ptr<SimulatedWorld> world_;
  std::vector<std::size_t> robots_;  ///< world indices of the cognition robots
  std::vector<std::unique_ptr<Pipeline>> pipelines_;
  std::unique_ptr<GameControllerBroadcaster> gameController_;
  std::vector<std::string> timeline_;
  std::size_t goalsSeen_ = 0;  ///< of the world's goals, those told to the GameController
  double cycleTime_;
};

/// The scenario a configuration runs, or empty when it runs without a platform.
std::filesystem::path scenarioOf(const PipelineConfig& config, const std::filesystem::path& override = {});

}  // namespace fovea::cli
