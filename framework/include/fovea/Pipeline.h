#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fovea/Blackboard.h"
#include "fovea/Config.h"
#include "fovea/Declaration.h"
#include "fovea/Statistics.h"

namespace fovea {

class ModuleBase;
class Registry;

/// What the platform (simulator, robot, log replay) writes into and reads from the blackboard,
/// and which representations only modules of a given area may require.
struct PlatformSpec {
  std::vector<Dependency> provides;  ///< written by the platform before every cycle
  std::vector<Dependency> reads;     ///< read by the platform after every cycle, if provided
  std::map<std::string, std::string> restrictedTo;  ///< representation -> the only area allowed
};

/// One robot's cognition: the modules selected by a configuration, in dependency order, over one
/// blackboard. Construction validates everything and throws ConfigError; nothing runs on a bad
/// configuration. Pipelines share no state, so several can live in one process.
class Pipeline {
 public:
  Pipeline(const PipelineConfig& config, const Registry& registry, const PlatformSpec& platform = {});
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  Blackboard& blackboard() { return blackboard_; }
  const Blackboard& blackboard() const { return blackboard_; }

  /// Runs every module once, in order. A module's exception is rethrown naming the module.
  void runCycle();

  /// Module names in execution order. Order rule: a module runs after the providers of all it
  /// REQUIRES; among modules ready at the same time, the one whose name sorts first runs first.
  const std::vector<std::string>& order() const { return order_; }
  /// The module that provides a representation, or "" (platform or nobody).
  std::string providerOf(const std::string& representation) const;

  /// Changes a parameter of one of this pipeline's modules between cycles, checked as a value in
  /// the configuration is (unknown module or parameter, type, range: the same messages, without
  /// a file location). Throws ConfigError and changes nothing if the value is refused. The module
  /// sees the new value from its next update(); what it derived in initialize() stays as it was,
  /// and a list<string> parameter that names the module's inputs cannot change.
  void setParameter(const std::string& module, const std::string& parameter, const YAML::Node& value);

  struct ModuleTiming {
    std::string name;
    DurationStatistics time;
  };
  const std::vector<ModuleTiming>& moduleTimings() const { return timings_; }
  const DurationStatistics& cycleTimes() const { return cycleTimes_; }
  std::uint64_t cycles() const { return cycles_; }
  std::uint64_t overruns() const { return overruns_; }
  double cycleTime() const { return cycleTime_; }

  /// Sleep so that cycles start every cycleTime seconds of wall-clock time.
  void setRealtime(bool on) { realtime_ = on; }
  /// Receives overrun warnings; default: standard error, at most 20 lines per pipeline.
  void setWarningHandler(std::function<void(const std::string&)> handler) { warn_ = std::move(handler); }

 private:
  struct Instance {
    std::shared_ptr<ModuleBase> module;
    const ModuleInfo* info = nullptr;
  };
  // Declared before the blackboard so that instances (and their libraries) outlive the entries
  // created with their type operations.
  std::vector<Instance> instances_;
  Blackboard blackboard_;
  std::vector<std::string> order_;
  std::map<std::string, std::string> providerOf_;
  std::vector<ModuleTiming> timings_;
  DurationStatistics cycleTimes_;
  std::uint64_t cycles_ = 0;
  std::uint64_t overruns_ = 0;
  double cycleTime_ = 0.033;
  bool realtime_ = false;
  std::int64_t nextStart_ = 0;
  int warnings_ = 0;
  std::function<void(const std::string&)> warn_;
};

}  // namespace fovea
