#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "Cli.h"

namespace fovea::cli {

namespace {

/// The metrics of a run: the JSON form of the EvaluationMetrics representation, if any module
/// provides it (the framework's own type operations print it; the run command knows no fields).
nlohmann::json metricsOf(const Pipeline& pipeline) {
  const Blackboard::Entry* entry = pipeline.blackboard().find("EvaluationMetrics");
  if (!entry || pipeline.providerOf("EvaluationMetrics").empty()) return nlohmann::json::object();
  std::stringstream text;
  entry->type->saveJson(entry->data.get(), text);
  return nlohmann::json::parse(text.str()).at("EvaluationMetrics");
}

void progress(std::uint64_t done, std::uint64_t total) {
  const int width = 40;
  const int filled = static_cast<int>(width * done / std::max<std::uint64_t>(total, 1));
  std::cout << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/" << total << std::flush;
  if (done == total) std::cout << "\n";
}

}  // namespace

PlatformSpec platformFor(const PipelineConfig&) { return {}; }

void addRunCommand(CLI::App& app) {
  struct Options {
    std::string config;
    std::uint64_t cycles = 0;
    std::uint64_t seed = 1;
    std::string out;
    bool realtime = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "Run a pipeline and write DIR/summary.json");
  cmd->add_option("config", o->config, "pipeline file (YAML)")->required();
  cmd->add_option("--cycles", o->cycles, "number of cycles (default: one simulated minute)");
  cmd->add_option("--seed", o->seed, "random seed of the simulation");
  cmd->add_option("--out", o->out, "directory for summary.json");
  cmd->add_flag("--realtime", o->realtime, "pace cycles to the configured cycle time");
  cmd->callback([o] {
    const auto config = loadConfig(o->config, pipelineSchema());
    auto registry = makeRegistry(&config);
    Pipeline pipeline(config, *registry, platformFor(config));
    pipeline.setRealtime(o->realtime);
    const std::uint64_t cycles = o->cycles ? o->cycles : static_cast<std::uint64_t>(std::lround(60.0 / config.cycleTime));
    const bool terminal = ::isatty(STDOUT_FILENO) != 0;
    for (std::uint64_t i = 0; i < cycles; ++i) {
      pipeline.runCycle();
      if (terminal && (i % 30 == 29 || i + 1 == cycles)) progress(i + 1, cycles);
    }
    nlohmann::json summary = timingJson(pipeline);
    summary["metrics"] = metricsOf(pipeline);
    printTimingTable(pipeline, std::cout);
    if (!o->out.empty()) {
      std::filesystem::create_directories(o->out);
      const auto file = std::filesystem::path(o->out) / "summary.json";
      std::ofstream(file) << summary.dump(2) << "\n";
      std::cout << "summary: " << file.string() << "\n";
    }
  });
}

}  // namespace fovea::cli
