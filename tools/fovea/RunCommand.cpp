#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "Cli.h"
#include "Experiment.h"
#include "Figures.h"
#include "LiveView.h"
#include "MatchFigure.h"
#include "Progress.h"
#include "RunReport.h"
#include "SimulationRun.h"
#include "SimulatorPlatform.h"
#include "fovea/Log.h"
#include "fovea/Text.h"

namespace fovea::cli {

/// The metrics of a run: the JSON form of the EvaluationMetrics representation, if any module
/// provides it (the framework's own type operations print it; the run command knows no fields).
nlohmann::json metricsOf(const Pipeline& pipeline) {
  const Blackboard::Entry* entry = pipeline.blackboard().find("EvaluationMetrics");
  if (!entry || pipeline.providerOf("EvaluationMetrics").empty()) return nlohmann::json::object();
  std::stringstream text;
  entry->type->saveJson(entry->data.get(), text);
  return nlohmann::json::parse(text.str()).at("EvaluationMetrics");
}

std::vector<std::string> loggedRepresentations(const PipelineConfig& config, const Pipeline& pipeline, const PlatformSpec& platform) {
  std::vector<std::string> names;
  if (config.has("log")) {
    const Located& value = config.settings.at("log");
    if (!value.node.IsSequence()) throw ConfigError(value.where, "'log' must be a list of representation names");
    for (const auto& n : value.node) {
      const std::string name = n.as<std::string>();
      if (!pipeline.blackboard().find(name)) {
        throw ConfigError(locationOf(n, value.where.file), "cannot log '" + name + "': no such representation" +
                                                               didYouMean(name, pipeline.blackboard().names()));
      }
      names.push_back(name);
    }
  } else {
    for (const auto& d : platform.provides) names.push_back(d.name);
  }
  return names;
}

/// Resident set size of this process in bytes (Linux), 0 where unknown.
std::uint64_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  std::uint64_t resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

PlatformSpec platformFor(const PipelineConfig& config) {
  return scenarioOf(config).empty() ? PlatformSpec{} : simulatorPlatformSpec();
}

void addRunCommand(CLI::App& app) {
  struct Options {
    std::string config;
    std::uint64_t cycles = 0;
    std::uint64_t seed = 1;
    std::string out;
    std::string scenario;
    std::string field;
    std::string snapshots;
    std::uint64_t snapshotEvery = 30;
    std::string log;
    bool realtime = false;
    std::string view;
    ViewFlags viewFlags;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "Run a pipeline (on the simulator if it names a scenario) and write DIR/summary.json");
  cmd->add_option("config", o->config, "pipeline file (YAML), or an experiment name for its pipeline")->required();
  cmd->add_option("--cycles", o->cycles, "number of cycles (default: one simulated minute)");
  cmd->add_option("--seed", o->seed, "random seed of the simulation")->capture_default_str();
  cmd->add_option("--out", o->out, "directory for summary.json (and, in a match, match.csv and figures/roles.png)");
  cmd->add_option("--scenario", o->scenario, "scenario file, instead of the configuration's");
  cmd->add_option("--field", o->field, "field file, instead of the scenario's");
  cmd->add_option("--snapshots", o->snapshots, "directory for the figures of the first robot (docs/figures.md)");
  cmd->add_option("--snapshot-every", o->snapshotEvery, "cycles between snapshots")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--log", o->log, "record the configuration's `log:` representations (default: the platform's inputs) of the first robot");
  cmd->add_flag("--realtime", o->realtime, "pace cycles to the configured cycle time");
  cmd->add_option("--view", o->view,
                  "serve the live viewer (docs/viewer.md) on PORT (default 8600; 0 picks a free port)")
      ->expected(0, 1)
      ->type_name("[PORT]");
  addViewFlags(*cmd, o->viewFlags);
  cmd->callback([o, cmd] {
    const auto config = loadConfig(pipelineFile(o->config), pipelineSchema());
    auto registry = makeRegistry(&config);
    const std::uint64_t cycles = o->cycles ? o->cycles : static_cast<std::uint64_t>(std::lround(60.0 / config.cycleTime));

    std::unique_ptr<SimulationRun> simulation;
    std::unique_ptr<Pipeline> standalone;
    if (!scenarioOf(config, o->scenario).empty()) {
      simulation = std::make_unique<SimulationRun>(config, *registry, o->seed, o->scenario, o->field);
    } else {
      standalone = std::make_unique<Pipeline>(config, *registry, PlatformSpec{});
    }
    Pipeline& main = simulation ? simulation->pipeline(0) : *standalone;
    main.setRealtime(o->realtime);
    std::unique_ptr<RunFigures> figures;
    if (!o->snapshots.empty()) {
      figures = std::make_unique<RunFigures>(o->snapshots, 1.0 / (config.cycleTime * o->snapshotEvery),
                                             o->config + ", seed " + std::to_string(o->seed));
    }
    std::unique_ptr<LogWriter> log;
    std::vector<std::string> logged;
    if (!o->log.empty()) {
      logged = loggedRepresentations(config, main, simulation ? simulatorPlatformSpec() : PlatformSpec{});
      log = std::make_unique<LogWriter>(o->log);
    }
    std::unique_ptr<LiveView> view;
    std::vector<Pipeline*> pipelines{&main};
    if (cmd->count("--view")) {
      std::vector<std::string> names{simulation ? simulation->robotName(0) : std::string("robot")};
      for (std::size_t r = 1; simulation && r < simulation->robotCount(); ++r) {
        pipelines.push_back(&simulation->pipeline(r));
        names.push_back(simulation->robotName(r));
      }
      view = std::make_unique<LiveView>(serverOptions(o->viewFlags, o->view), names, std::cout, o->viewFlags.nice);
    }
    // Memory after a tenth of the run (maps, buffers and caches have reached their size) and at the
    // end: their difference is the growth a soak run checks.
    std::uint64_t rssWarm = 0;
    // On a terminal the overrun warnings go above the progress line, not glued to its end.
    ProgressLine progress(std::cerr, ProgressLine::standardErrorIsTerminal());
    if (progress.enabled()) {
      auto warn = [&progress](const std::string& message) {
        progress.above([&] { std::cerr << "warning: " << message << '\n'; });
      };
      if (simulation) {
        for (std::size_t r = 0; r < simulation->robotCount(); ++r) simulation->pipeline(r).setWarningHandler(warn);
      } else {
        standalone->setWarningHandler(warn);
      }
    }
    for (std::uint64_t i = 0; i < cycles; ++i) {
      if (i == cycles / 10) rssWarm = residentBytes();
      if (simulation) {
        simulation->runCycle();
        if (figures && i % o->snapshotEvery == 0) figures->snapshot(i, main);
      } else {
        standalone->runCycle();
      }
      if (log) log->write(i, main.blackboard(), logged, view ? view->takeLogEntries() : std::vector<LogEntry>{});
      if (view) view->afterCycle(i, pipelines);
      progress.update({i + 1, cycles, static_cast<double>(i + 1) * config.cycleTime, progress.elapsed()});
    }
    progress.finish();
    if (log) std::cout << "log: " << o->log << " (" << cycles << " cycles of " << join(logged, ", ") << ")\n";
    nlohmann::json summary = timingJson(main);
    summary["metrics"] = metricsOf(main);
    summary["memory"] = {{"rssAfterTenth", rssWarm}, {"rssEnd", residentBytes()}};
    if (simulation) summary["robot"] = simulation->robotName(0);
    printTimingTable(main, std::cout);
    std::cout << metricsReport(summary, main.providerOf("HeadMotionRequest"));
    if (!o->out.empty()) {
      std::filesystem::create_directories(o->out);
      const auto file = std::filesystem::path(o->out) / "summary.json";
      std::ofstream(file) << summary.dump(2) << "\n";
      std::cout << "summary: " << file.string() << "\n";
      if (simulation && simulation->gameController()) {
        const auto record = std::filesystem::path(o->out) / "gamecontroller";
        simulation->gameController()->writeRecords(record);
        std::cout << "GameController packets heard on loopback: " << record.string() << "/index.csv\n";
        std::ofstream timeline(std::filesystem::path(o->out) / "match.csv");
        for (const std::string& line : simulation->matchTimeline()) timeline << line << "\n";
        const MatchTimeline match = parseMatchTimeline(simulation->matchTimeline());
        if (!match.samples.empty()) {
          const auto plot = std::filesystem::path(o->out) / "figures" / "roles.png";
          std::filesystem::create_directories(plot.parent_path());
          const cv::Mat image =
              rolesFigure(match, "Roles over time: " + o->config + ", seed " + std::to_string(o->seed));
          if (!cv::imwrite(plot.string(), image)) throw std::runtime_error("cannot write " + plot.string());
          std::cout << "match timeline: " << (std::filesystem::path(o->out) / "match.csv").string() << ", roles plot "
                    << plot.string() << "\n";
        }
      }
    }
    if (figures) std::cout << figures->finish() << "\n";
  });
}

}  // namespace fovea::cli
