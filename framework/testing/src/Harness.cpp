#include "fovea/testing/Harness.h"

#include <fstream>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "fovea/testing/Program.h"

namespace fovea::testing {

const Registry& plugins(const std::vector<std::filesystem::path>& searchPath) {
  // Loading every plugin takes a noticeable part of a sanitized test: once per process is enough,
  // and registries live until exit so that no pipeline outlives the libraries' first loader.
  static std::mutex mutex;
  static std::map<std::vector<std::filesystem::path>, std::unique_ptr<Registry>> loaded;
  const std::lock_guard lock(mutex);
  auto& registry = loaded[searchPath];
  if (!registry) registry = std::make_unique<Registry>(searchPath);
  return *registry;
}

PipelineConfig makeConfig(const Providers& providers, const Parameters& parameters, const std::string& file) {
  PipelineConfig config;
  config.file = file;
  for (const auto& [representation, module] : providers)
    config.providers[representation] = {YAML::Node(module), {file}};
  for (const auto& [module, values] : parameters) {
    for (const auto& [name, value] : values) config.parameters[module][name] = {value, {file}};
  }
  return config;
}

Platform& Platform::provide(std::string name, const TypeOps& type) {
  for (const Dependency& d : spec_.provides) {
    if (d.name == name) return *this;
  }
  spec_.provides.push_back({std::move(name), &type});
  return *this;
}

Platform& Platform::restrictTo(std::string representation, std::string area) {
  spec_.restrictedTo[std::move(representation)] = std::move(area);
  return *this;
}

PipelineHarness::PipelineHarness(const PipelineConfig& config, const Platform& platform, const Registry& registry)
    : pipeline_(std::make_unique<Pipeline>(config, registry, platform.spec())), clock_(platform.clock()) {}

PipelineHarness PipelineHarness::fromFile(const std::filesystem::path& file, const Platform& platform,
                                          const ConfigSchema& schema, const Registry& registry) {
  return PipelineHarness(loadConfig(file, schema), platform, registry);
}

PipelineHarness PipelineHarness::fromYaml(const std::string& yaml, const Platform& platform, const Registry& registry,
                                          const std::string& name) {
  // Through a file, so that the text meets the same loader, checks and locations as a user's file.
  const TemporaryDirectory directory("fovea-yaml");
  std::ofstream(directory / name) << yaml;
  try {
    return fromFile(directory / name, platform, {}, registry);
  } catch (const ConfigError& e) {
    std::string message = e.what();
    const std::string prefix = (directory / "").string();
    for (auto at = message.find(prefix); at != std::string::npos; at = message.find(prefix))
      message.erase(at, prefix.size());
    throw ConfigError(message);
  }
}

void PipelineHarness::cycle(double time) {
  if (!clock_) throw std::logic_error("PipelineHarness::cycle(time): the platform has no clock (Platform::clock)");
  clock_(blackboard(), time);
  pipeline_->runCycle();
}

namespace {

PipelineHarness harnessOf(const std::string& module, const std::map<std::string, YAML::Node>& parameters,
                          Platform platform, const Registry& registry) {
  const ModuleInfo* info = registry.find(module);
  if (!info) throw ConfigError("ModuleHarness: no plugin provides a module named '" + module + "'");
  Providers providers;
  for (const Dependency& d : info->provides) providers[d.name] = module;
  for (const Dependency& d : info->requires_) platform.provide(d.name, *d.type);
  const Parameters values = parameters.empty() ? Parameters{} : Parameters{{module, parameters}};
  return PipelineHarness(makeConfig(providers, values), platform, registry);
}

}  // namespace

ModuleHarness::ModuleHarness(const std::string& module, const std::map<std::string, YAML::Node>& parameters,
                             Platform platform, const Registry& registry)
    : PipelineHarness(harnessOf(module, parameters, std::move(platform), registry)) {}

std::string configError(const std::function<void()>& build) {
  try {
    build();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string configError(const std::filesystem::path& file, const Platform& platform, const ConfigSchema& schema,
                        const Registry& registry) {
  return configError([&] { PipelineHarness::fromFile(file, platform, schema, registry); });
}

}  // namespace fovea::testing
