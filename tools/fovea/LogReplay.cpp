#include "LogReplay.h"

#include "Cli.h"
#include "SimulatorPlatform.h"

namespace fovea::cli {

LogReplay::LogReplay(const std::filesystem::path& log, const std::filesystem::path& config) : file_(log) {
  try {
    reader_ = std::make_unique<LogReader>(log);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  if (!reader_->next(frame_)) {
    throw InputError(reader_->problem().empty() ? log.string() + ": the log has no frames" : reader_->problem());
  }
  if (!config.empty()) {
    config_ = loadConfig(config, pipelineSchema());
  } else {
    config_.file = log;
  }
  registry_ = makeRegistry(&config_);
  for (const auto& [rep, module] : config_.providers)
    if (module.node.Scalar() != "off") computed_.insert(rep);

  const PlatformSpec simulator = simulatorPlatformSpec();
  PlatformSpec platform;
  platform.restrictedTo = simulator.restrictedTo;
  for (const auto& e : frame_.entries) {
    if (parameterChangeOf(e)) continue;
    recorded_.push_back(e.name);
    if (computed_.count(e.name)) continue;
    const TypeOps* type = nullptr;
    for (const auto& d : simulator.provides)
      if (d.type->name == e.type) type = d.type;
    if (!type) type = registry_->findType(e.type);
    if (!type)
      throw InputError(log.string() + ": no loaded module knows the type '" + e.type + "' of '" + e.name + "'");
    platform.provides.push_back({e.name, type});
    fed_.push_back(e.name);
  }
  pipeline_ = std::make_unique<Pipeline>(config_, *registry_, platform);
}

void LogReplay::runFrame() {
  const std::string at = file_.string() + ": cycle " + std::to_string(frame_.cycle) + ": ";
  for (const auto& e : frame_.entries) {
    std::optional<ParameterChange> change;
    try {
      change = parameterChangeOf(e);
    } catch (const std::runtime_error& error) {
      throw InputError(at + error.what());
    }
    if (change) {
      try {
        pipeline_->setParameter(change->module, change->parameter, YAML::Load(change->value));
      } catch (const std::exception& error) {
        throw InputError(at + "recorded parameter change: " + error.what());
      }
      continue;
    }
    if (computed_.count(e.name)) continue;
    Blackboard::Entry* target = pipeline_->blackboard().find(e.name);
    if (!target) {
      throw InputError(file_.string() + ": frame of cycle " + std::to_string(frame_.cycle) + " has '" + e.name +
                       "', the first frame had not");
    }
    try {
      restore(e, *target);
    } catch (const std::runtime_error& error) {
      throw InputError(at + error.what());
    }
  }
  pipeline_->runCycle();
}

bool LogReplay::next() { return reader_->next(frame_); }

std::vector<LogEntry> LogReplay::changes() const {
  std::vector<LogEntry> out;
  for (const auto& e : frame_.entries)
    if (e.name == kParameterChange) out.push_back(e);
  return out;
}

}  // namespace fovea::cli
