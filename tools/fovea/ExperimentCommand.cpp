// fovea experiment: runs an experiment file (configs/experiments/*.yaml, docs/experiments.md) on
// SimulationRun, the loop `fovea run` uses. Each run (variant x seed) has its own world and
// pipeline; runs go side by side in threads (--jobs) and their results are combined in the file's
// order, so the figures do not depend on the number of jobs.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <iostream>
#include <mutex>
#include <thread>
#include <utility>

#include "Cli.h"
#include "Experiment.h"
#include "ExperimentReports.h"
#include "GazeFigures.h"
#include "Progress.h"
#include "SimulationRun.h"
#include "fovea/Text.h"

namespace fovea::cli {

namespace {

/// Sum of the given modules' total time, s (mean * count of their duration statistics).
double totalTime(const Pipeline& pipeline, const std::vector<std::string>& modules) {
  double total = 0.0;
  for (const auto& timing : pipeline.moduleTimings())
    for (const auto& m : modules)
      if (timing.name == m) total += timing.time.mean() * static_cast<double>(timing.time.count());
  return total;
}

double parameterOr(const PipelineConfig& config, const std::string& module, const std::string& name, double fallback) {
  const auto m = config.parameters.find(module);
  if (m == config.parameters.end()) return fallback;
  const auto p = m->second.find(name);
  return p == m->second.end() ? fallback : p->second.node.as<double>();
}

std::string providerOf(const PipelineConfig& config, const std::string& representation) {
  const auto it = config.providers.find(representation);
  return it == config.providers.end() || !it->second.node.IsScalar() ? std::string()
                                                                     : it->second.node.as<std::string>();
}

/// One run: the variant's pipeline on the variant's scenario with one seed.
/// `building` is held while the run is built: SimulationRun picks a free team-communication port
/// and TeamCommunication binds it then, so two runs built at once could pick the same one.
/// `cycleDone` is called after each cycle; `warn`, if set, takes the pipelines' overrun warnings.
RunResult runOne(const RunPlan& plan, const Registry& registry, const ExperimentOptions& o, std::mutex& building,
                 const std::function<void()>& cycleDone, const std::function<void(const std::string&)>& warn) {
  std::unique_lock<std::mutex> lock(building);
  SimulationRun run(plan.config, registry, plan.seed, plan.scenario);
  lock.unlock();
  if (warn) {
    for (std::size_t r = 0; r < run.robotCount(); ++r) run.pipeline(r).setWarningHandler(warn);
  }
  Pipeline& pipeline = run.pipeline(0);
  const double dt = plan.config.cycleTime;
  const auto cycles = static_cast<std::uint64_t>(std::lround(plan.duration / dt));
  RunResult result;
  const bool timing = plan.report == "timing";
  const std::vector<std::string> mapping = {"VisionObstacleMapper", "ObstacleMapFusion"};
  const std::vector<std::string> entropy = {"EntropyMapProvider", "ActiveGazeControl"};
  if (timing) {
    for (const auto& m : {mapping, entropy})
      for (const auto& name : m)
        if (std::find(pipeline.order().begin(), pipeline.order().end(), name) == pipeline.order().end())
          throw InputError(plan.config.file.string() + ": the timing experiment needs module " + name +
                           " in the pipeline");
  }
  const double switchTime = parameterOr(plan.config, "RoleProvider", "switchTime", 0.0);
  const auto figureCycle = static_cast<std::uint64_t>(std::lround(kFigureTime / dt));
  const auto figureBefore = static_cast<std::uint64_t>(std::lround(0.5 * switchTime / dt));
  const auto figureAfter = static_cast<std::uint64_t>(std::lround(0.5 * (switchTime + plan.duration) / dt));
  double previousMapping = 0.0, previousEntropy = 0.0;
  for (std::uint64_t i = 0; i < cycles; ++i) {
    const double time = run.world().time();
    run.runCycle();
    cycleDone();
    if (plan.report == "gaze-coverage" && !o.out.empty() && plan.first && i == figureCycle)
      writeGazeFigures(pipeline, std::filesystem::path(o.out) / "figures", "fig5_" + plan.variant);
    if (!timing) continue;
    const double m = totalTime(pipeline, mapping);
    const double e = totalTime(pipeline, entropy);
    result.cycles.push_back(
        {time, i, time >= switchTime ? "striker" : "goalie", (m - previousMapping) * 1e3, (e - previousEntropy) * 1e3});
    previousMapping = m;
    previousEntropy = e;
    const std::filesystem::path dir = o.out.empty() ? std::filesystem::path("timing") : std::filesystem::path(o.out);
    if (i == figureBefore) writeGazeFigures(pipeline, dir / "figures", "fig5_goalie");
    if (i == figureAfter) writeGazeFigures(pipeline, dir / "figures", "fig5_striker");
  }
  result.metrics = metricsOf(pipeline);
  if (result.metrics.empty())
    throw InputError(plan.config.file.string() + ": no EvaluationMetrics provider; the experiment needs the Evaluator");
  return result;
}

/// Cycles of one run.
std::uint64_t cyclesOf(const RunPlan& plan) {
  return static_cast<std::uint64_t>(std::lround(plan.duration / plan.config.cycleTime));
}

/// Runs every plan on `jobs` threads; results in the plans' order. Progress on a terminal.
std::vector<RunResult> runAll(const std::vector<RunPlan>& plans, const Registry& registry, const ExperimentOptions& o) {
  std::vector<RunResult> results(plans.size());
  std::vector<std::exception_ptr> errors(plans.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<std::uint64_t> cycles{0};
  std::atomic<double> simulated{0.0};
  std::mutex building;
  std::uint64_t totalCycles = 0;
  for (const RunPlan& plan : plans) totalCycles += cyclesOf(plan);
  ProgressLine progress(std::cerr, ProgressLine::standardErrorIsTerminal());
  auto report = [&](bool force) {
    progress.update({cycles.load(), totalCycles, simulated.load(), progress.elapsed(), done.load(), plans.size()},
                    force);
  };
  std::function<void(const std::string&)> warn;
  if (progress.enabled()) {
    warn = [&progress](const std::string& message) {
      progress.above([&] { std::cerr << "warning: " << message << '\n'; });
    };
  }
  auto worker = [&] {
    for (std::size_t i = next++; i < plans.size(); i = next++) {
      const double dt = plans[i].config.cycleTime;
      auto cycleDone = [&, dt] {
        ++cycles;
        simulated.fetch_add(dt);
        if (progress.enabled()) report(false);
      };
      try {
        results[i] = runOne(plans[i], registry, o, building, cycleDone, warn);
      } catch (...) {
        errors[i] = std::current_exception();
      }
      ++done;
      report(true);
    }
  };
  const std::size_t jobs = std::max<std::size_t>(1, std::min<std::size_t>(o.jobs, plans.size()));
  report(true);
  std::vector<std::thread> threads;
  for (std::size_t j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  progress.finish();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return results;
}

void runExperiment(const std::string& nameOrFile, const ExperimentOptions& o) {
  Experiment experiment = loadExperiment(findExperiment(nameOrFile));
  if (o.seeds) experiment.seeds = o.seeds;
  if (o.duration > 0.0) experiment.duration = o.duration;
  if (!o.variants.empty()) {
    std::vector<ExperimentVariant> chosen;
    std::vector<std::string> names;
    for (const auto& v : experiment.variants) names.push_back(v.name);
    for (const std::string& name : o.variants) {
      const auto it = std::find_if(experiment.variants.begin(), experiment.variants.end(),
                                   [&](const auto& v) { return v.name == name; });
      if (it == experiment.variants.end())
        throw CLI::ValidationError(
            "--variants", "no variant '" + name + "' in " + experiment.file.string() + didYouMean(name, names));
      chosen.push_back(*it);
    }
    // Moved, not copied: copy-assigning a YAML::Node (the labels) rebinds the node it shares with
    // the file's variant, so every label would become another variant's.
    experiment.variants = std::move(chosen);
  }
  if ((experiment.report == "ghosts" || experiment.report == "timing") && experiment.seeds != 1)
    throw InputError("the " + experiment.report + " experiment runs one seed (--seed picks it)");
  const PipelineConfig base =
      loadConfig(o.pipeline.empty() ? experiment.pipeline : std::filesystem::path(o.pipeline), pipelineSchema());
  auto registry = makeRegistry(&base);
  const Scenario scenario = loadScenario(scenarioOf(base));
  std::vector<RunPlan> plans;
  for (const ExperimentVariant& v : experiment.variants) {
    PipelineConfig config = variantConfig(base, v);
    if (!o.pose.empty())
      config.providers["RobotPose"] = Located{YAML::Node(o.pose == "known" ? "GroundTruthPose" : "SelfLocator"), {}};
    for (const auto& [module, values] : o.parameters)
      for (const auto& [name, value] : values) config.parameters[module][name] = Located{YAML::Node(value), {}};
    const Scenario edited = variantScenario(scenario, v);
    for (std::uint64_t k = 0; k < experiment.seeds; ++k)
      plans.push_back({v.name, config, edited, o.seed + k, experiment.duration, experiment.report, k == 0});
  }
  const std::vector<RunResult> results = runAll(plans, *registry, o);
  ExperimentOutcome outcome{experiment, plans, results, poseLabel(providerOf(plans.front().config, "RobotPose"))};
  writeReport(outcome, o);
}

}  // namespace

std::string poseLabel(const std::string& provider) {
  if (provider == "GroundTruthPose") return "ground truth (GroundTruthPose)";
  if (provider == "SelfLocator") return "localized (SelfLocator)";
  return provider.empty() ? std::string("none") : provider;
}

void addExperimentCommand(CLI::App& app) {
  auto* experiment = app.add_subcommand("experiment", "Run an experiment file on the simulator (docs/experiments.md)");
  experiment->require_subcommand(1);

  auto* list = experiment->add_subcommand("list", "List the experiments fovea finds, with their descriptions");
  list->callback([] { listExperiments(std::cout); });

  auto addOptions = [](CLI::App* cmd, ExperimentOptions& o) {
    cmd->add_option("--seeds", o.seeds, "runs per variant, seeds --seed .. --seed + N - 1 (default: the file's)")
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--seed", o.seed, "first seed")->capture_default_str();
    cmd->add_option("--duration", o.duration, "simulated seconds per run (default: the file's)")
        ->check(CLI::Range(0.1, 36000.0));
    cmd->add_option("--out", o.out, "directory for the results (results.json; ghosts.json; timing.csv and plot)");
    cmd->add_flag("--json", o.json, "print the results as JSON instead of the table");
    cmd->add_option("--jobs", o.jobs, "runs side by side (default: the number of cores)")
        ->capture_default_str()
        ->check(CLI::Range(1, 256));
    cmd->add_option("--variants,--policies", o.variants, "comma-separated variants to run (default: all)")
        ->delimiter(',');
    cmd->add_option(
           "--pose", o.pose,
           "RobotPose from SelfLocator (localized) or the ground truth (known, GroundTruthPose) for every variant")
        ->check(CLI::IsMember({"localized", "known"}));
    cmd->add_option("--pipeline,--config", o.pipeline, "pipeline file instead of the experiment's");
  };
  auto r = std::make_shared<ExperimentOptions>();
  auto r_name = std::make_shared<std::string>();
  auto* run =
      experiment->add_subcommand("run", "Run an experiment: a name from `fovea experiment list` or an experiment file");
  run->add_option("experiment", *r_name, "name or file")->required();
  addOptions(run, *r);
  run->callback([r, r_name] { runExperiment(*r_name, *r); });

  // The paper's experiments by name, as before: `fovea experiment gaze-coverage ...`.
  for (const char* name : {"obstacle-accuracy", "ghosts", "gaze-coverage", "timing", "navigation"}) {
    auto o = std::make_shared<ExperimentOptions>();
    auto* cmd = experiment->add_subcommand(name, std::string("Shorthand for `fovea experiment run ") + name + "`");
    addOptions(cmd, *o);
    if (std::string(name) == "timing") {
      cmd->add_option("--switch", o->switchTime, "time of the goalie -> striker switch, s");
    }
    cmd->callback([o, name] {
      if (o->switchTime >= 0.0) o->parameters["RoleProvider"]["switchTime"] = o->switchTime;
      runExperiment(name, *o);
    });
  }
}

}  // namespace fovea::cli
