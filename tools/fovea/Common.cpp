#include <iomanip>
#include <ostream>

#include "Cli.h"
#include "fovea/Parameter.h"

namespace fovea::cli {

ConfigSchema pipelineSchema() {
  ConfigSchema schema;
  schema.pathKeys = {"field", "scenario"};
  schema.valueKeys = {"log"};
  return schema;
}

std::unique_ptr<Registry> makeRegistry(const PipelineConfig* config) {
  return std::make_unique<Registry>(Registry::defaultSearchPath(config ? config->pluginPath : std::vector<std::filesystem::path>{}));
}

nlohmann::json moduleJson(const ModuleInfo& info) {
  auto deps = [](const std::vector<Dependency>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& d : list) out.push_back({{"name", d.name}, {"type", std::string(d.type->name)}});
    return out;
  };
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : info.parameters) {
    nlohmann::json j{{"name", p.name}, {"type", p.type}, {"default", p.defaultValue}, {"doc", p.doc}, {"unit", p.unit}};
    if (p.min) j["min"] = *p.min;
    if (p.max) j["max"] = *p.max;
    params.push_back(j);
  }
  nlohmann::json named = nlohmann::json::array();
  for (const auto& n : info.requiresNamedBy) named.push_back({{"parameter", n.parameter}, {"type", std::string(n.type->name)}});
  return {{"name", info.name},         {"description", info.description}, {"area", info.area},
          {"requires", deps(info.requires_)}, {"requiresNamedBy", named},  {"uses", deps(info.uses)},
          {"provides", deps(info.provides)}, {"parameters", params}};
}

nlohmann::json timingJson(const Pipeline& pipeline) {
  nlohmann::json modules = nlohmann::json::object();
  for (const auto& t : pipeline.moduleTimings()) {
    modules[t.name] = {{"mean", t.time.mean()}, {"p99", t.time.percentile(0.99)}, {"max", t.time.max()}};
  }
  const auto& c = pipeline.cycleTimes();
  return {{"cycles", pipeline.cycles()},
          {"cycleTime", {{"mean", c.mean()}, {"p50", c.percentile(0.5)}, {"p99", c.percentile(0.99)}, {"max", c.max()}}},
          {"overruns", pipeline.overruns()},
          {"modules", modules}};
}

void printTimingTable(const Pipeline& pipeline, std::ostream& out) {
  const auto& c = pipeline.cycleTimes();
  out << "cycles: " << pipeline.cycles() << ", budget " << pipeline.cycleTime() * 1e3 << " ms, overruns: " << pipeline.overruns()
      << "\n";
  out << std::fixed << std::setprecision(3);
  out << "cycle time [ms]: mean " << c.mean() * 1e3 << "  p50 " << c.percentile(0.5) * 1e3 << "  p99 "
      << c.percentile(0.99) * 1e3 << "  max " << c.max() * 1e3 << "\n";
  out << std::left << std::setw(28) << "module" << std::right << std::setw(12) << "mean [ms]" << std::setw(12) << "p99 [ms]"
      << std::setw(12) << "max [ms]" << "\n";
  for (const auto& t : pipeline.moduleTimings()) {
    out << std::left << std::setw(28) << t.name << std::right << std::setw(12) << t.time.mean() * 1e3 << std::setw(12)
        << t.time.percentile(0.99) * 1e3 << std::setw(12) << t.time.max() * 1e3 << "\n";
  }
  out.unsetf(std::ios::fixed);
}

}  // namespace fovea::cli
