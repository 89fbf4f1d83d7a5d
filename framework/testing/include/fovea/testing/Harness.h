#pragma once

// Test support for modules and pipelines, installed with the SDK (target fovea::testing): a test
// builds a real Pipeline from plugins, plays the platform by writing the inputs into the
// blackboard, runs cycles and reads the outputs. Nothing here knows a representation.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fovea/Blackboard.h"
#include "fovea/Config.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"

namespace fovea::testing {

/// The `providers:` section: representation -> the module that provides it.
using Providers = std::map<std::string, std::string>;
/// The `parameters:` section: module -> parameter -> value.
using Parameters = std::map<std::string, std::map<std::string, YAML::Node>>;

/// The plugins found on a search path, loaded once per process and search path. The default is
/// the program's own plugin directory (`<bin>/../lib/fovea/plugins`) and FOVEA_PLUGIN_PATH.
const Registry& plugins(const std::vector<std::filesystem::path>& searchPath = Registry::defaultSearchPath());

/// A configuration as a pipeline file with these sections would give; `file` names it in errors.
PipelineConfig makeConfig(const Providers& providers, const Parameters& parameters = {},
                          const std::string& file = "test");

/// What the test writes into the blackboard in place of the platform (simulator, robot, replay).
class Platform {
 public:
  Platform() = default;
  /// Starts from a platform's own description, e.g. the simulator's; implicit, so that such a
  /// description stands wherever a Platform is expected.
  Platform(PlatformSpec spec) : spec_(std::move(spec)) {}

  template <class T>
  Platform& provide(std::string name = std::string(RepresentationTraits<T>::name)) {
    return provide(std::move(name), typeOps<T>());
  }
  Platform& provide(std::string name, const TypeOps& type);
  template <class T>
  Platform& read(std::string name = std::string(RepresentationTraits<T>::name)) {
    spec_.reads.push_back({std::move(name), &typeOps<T>()});
    return *this;
  }
  /// Only modules of `area` may require `representation` (as the simulator restricts GroundTruth).
  Platform& restrictTo(std::string representation, std::string area);
  /// Provides T and names the member that PipelineHarness::cycle(time) sets, e.g. `&FrameInfo::time`.
  template <class T>
  Platform& clock(double T::*member, std::string name = std::string(RepresentationTraits<T>::name)) {
    provide(name, typeOps<T>());
    clock_ = [member, name](Blackboard& blackboard, double time) { blackboard.get<T>(name).*member = time; };
    return *this;
  }

  const PlatformSpec& spec() const { return spec_; }
  const std::function<void(Blackboard&, double)>& clock() const { return clock_; }

 private:
  PlatformSpec spec_;
  std::function<void(Blackboard&, double)> clock_;
};

/// One pipeline under test. Building it validates the configuration as `fovea check` does and
/// throws ConfigError; the platform's entries exist (default-constructed) before the first cycle.
class PipelineHarness {
 public:
  explicit PipelineHarness(const PipelineConfig& config, const Platform& platform = {},
                           const Registry& registry = plugins());
  /// The pipeline of a configuration file and its overlays.
  static PipelineHarness fromFile(const std::filesystem::path& file, const Platform& platform = {},
                                  const ConfigSchema& schema = {}, const Registry& registry = plugins());
  /// The pipeline of YAML text, read as the file `name` would be: errors say `name:line:column`.
  /// Relative paths in the text (extends, scenario) are not supported.
  static PipelineHarness fromYaml(const std::string& yaml, const Platform& platform = {},
                                  const Registry& registry = plugins(), const std::string& name = "inline.yaml");

  Pipeline& pipeline() { return *pipeline_; }
  const Pipeline& pipeline() const { return *pipeline_; }
  Blackboard& blackboard() { return pipeline_->blackboard(); }
  const Blackboard& blackboard() const { return pipeline_->blackboard(); }
  /// The entry of that name, to write an input or read an output.
  template <class T>
  T& get(std::string_view name = RepresentationTraits<T>::name) {
    return blackboard().get<T>(name);
  }
  template <class T>
  const T& get(std::string_view name = RepresentationTraits<T>::name) const {
    return blackboard().get<T>(name);
  }

  /// Runs one cycle on the blackboard as it is.
  void cycle() { pipeline_->runCycle(); }
  /// Sets the platform's clock (Platform::clock) to `time` s, then runs one cycle.
  void cycle(double time);

 private:
  std::unique_ptr<Pipeline> pipeline_;
  std::function<void(Blackboard&, double)> clock_;
};

/// One module on its own: it provides everything it declares, and the platform (the test) writes
/// everything it REQUIRES. What it only USES stays unprovided unless `platform` provides it.
class ModuleHarness : public PipelineHarness {
 public:
  explicit ModuleHarness(const std::string& module, const std::map<std::string, YAML::Node>& parameters = {},
                         Platform platform = {}, const Registry& registry = plugins());
};

/// The message of the ConfigError that `build` throws, or "" if it throws none.
std::string configError(const std::function<void()>& build);
/// The message of the ConfigError that loading and building `file` throws, or "".
std::string configError(const std::filesystem::path& file, const Platform& platform = {},
                        const ConfigSchema& schema = {}, const Registry& registry = plugins());

}  // namespace fovea::testing
