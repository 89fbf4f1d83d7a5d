// fovea experiment gaze-coverage | timing: the active gaze control experiments (docs/gaze.md).
//   gaze-coverage  Table II: the robot walks a fixed trajectory around the field (TrajectoryWalker)
//                  while the ball lies at the centre, obstacles present; the full pipeline on rendered
//                  images with ActiveGazeControl, LookAtBall and ScanPattern as the HeadMotionRequest
//                  provider in turn; the Evaluator's metrics, mean and population std over seeds.
//   timing         Fig. 6: a simulated match, goalie then striker; per cycle the time of obstacle
//                  mapping (VisionObstacleMapper + ObstacleMapFusion), entropy map estimation
//                  (EntropyMapProvider + ActiveGazeControl) and their sum, as CSV and a gnuplot PNG.
// Per-cycle module times come from the pipeline's duration statistics: the change of
// mean * count over one cycle is that cycle's time of the module.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Cli.h"
#include "GazeFigures.h"
#include "SimulationRun.h"

namespace fovea::cli {

namespace {

constexpr const char* kCoverageConfig = "configs/experiments/gaze-coverage.yaml";
constexpr const char* kTimingConfig = "configs/experiments/gaze-timing.yaml";
const std::vector<std::string> kPolicies = {"ActiveGazeControl", "LookAtBall", "ScanPattern"};
/// Paper Table II, %: ball model validity, soccer field observed, robot's front observed.
const std::map<std::string, std::vector<double>> kPaper = {{"ActiveGazeControl", {79.96, 75.31, 100.00}},
                                                           {"LookAtBall", {97.01, 53.33, 45.02}}};
const std::vector<std::string> kMetrics = {"ballValidity",  "ballValidityRaw", "fieldObserved",
                                           "frontObserved", "frontObservable", "positionRmse"};

struct Spread {
  double mean = 0.0;
  double std = 0.0;
};

Spread spread(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) return s;
  for (const double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  for (const double v : values) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(values.size()));
  return s;
}

double metric(const nlohmann::json& metrics, const std::string& name) {
  if (name == "positionRmse") {
    return metrics.contains("localization") ? metrics["localization"].value("positionRmse", std::nan(""))
                                            : std::nan("");
  }
  return metrics.value(name, std::nan(""));
}

/// Sum of the given modules' total time, s (mean * count of their duration statistics).
double totalTime(const Pipeline& pipeline, const std::vector<std::string>& modules) {
  double total = 0.0;
  for (const auto& timing : pipeline.moduleTimings()) {
    for (const auto& m : modules)
      if (timing.name == m) total += timing.time.mean() * static_cast<double>(timing.time.count());
  }
  return total;
}

struct CoverageOptions {
  std::uint64_t seeds = 3;
  double duration = 120.0;  // s: the 10 s the Evaluator skips, then about one loop of the trajectory
  std::string out;
  bool json = false;
  std::string config = kCoverageConfig;
  double figureTime = 30.0;
  std::vector<std::string> policies = kPolicies;
};

void runCoverage(const CoverageOptions& o) {
  const auto base = loadConfig(o.config, pipelineSchema());
  auto registry = makeRegistry(&base);
  const auto cycles = static_cast<std::uint64_t>(std::lround(o.duration / base.cycleTime));
  nlohmann::json policies = nlohmann::json::object();
  std::map<std::string, std::map<std::string, Spread>> table;
  for (const std::string& policy : o.policies) {
    PipelineConfig config = base;
    config.providers["HeadMotionRequest"] = {YAML::Node(policy), {}};
    std::map<std::string, std::vector<double>> samples;
    for (std::uint64_t seed = 1; seed <= o.seeds; ++seed) {
      SimulationRun run(config, *registry, seed);
      for (std::uint64_t i = 0; i < cycles; ++i) {
        run.runCycle();
        if (!o.out.empty() && seed == 1 &&
            i == static_cast<std::uint64_t>(std::lround(o.figureTime / base.cycleTime))) {
          writeGazeFigures(run.pipeline(0), std::filesystem::path(o.out) / "figures", std::string("fig5_") + policy);
        }
      }
      const nlohmann::json metrics = metricsOf(run.pipeline(0));
      if (metrics.empty())
        throw InputError(o.config + ": no EvaluationMetrics provider; gaze-coverage needs the Evaluator");
      for (const auto& name : kMetrics) samples[name].push_back(metric(metrics, name));
      if (!o.json) {
        std::cerr << policy << " seed " << seed << ": " << metrics.dump() << "\n";
      }
    }
    nlohmann::json entry = nlohmann::json::object();
    for (const auto& name : kMetrics) {
      const Spread s = spread(samples[name]);
      table[policy][name] = s;
      entry[name] = {{"mean", s.mean}, {"std", s.std}};
    }
    policies[policy] = entry;
  }
  const nlohmann::json results = {
      {"mode", "image"}, {"seeds", o.seeds}, {"duration", o.duration}, {"config", o.config}, {"policies", policies}};
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    std::ofstream(std::filesystem::path(o.out) / "results.json") << results.dump(2) << "\n";
  }
  if (o.json) {
    std::cout << results.dump(2) << "\n";
    return;
  }
  std::cout << "Table II (gaze coverage), " << o.seeds << " seeds x " << o.duration
            << " s, full pipeline on rendered images\n";
  std::cout << "mean +- std over seeds; paper figures in brackets\n\n";
  const char* rows[] = {"ball model validity [%]",    "  raw (flagged valid) [%]",  "soccer field observed [%]",
                        "robot's front observed [%]", "  ceiling (unoccluded) [%]", "position RMSE [m]"};
  std::cout << std::left << std::setw(28) << "";
  for (const std::string& policy : o.policies) std::cout << std::setw(26) << policy;
  std::cout << "\n";
  for (std::size_t r = 0; r < kMetrics.size(); ++r) {
    std::cout << std::left << std::setw(28) << rows[r];
    for (const std::string& policy : o.policies) {
      const Spread s = table[policy][kMetrics[r]];
      std::ostringstream cell;
      cell << std::fixed << std::setprecision(kMetrics[r] == "positionRmse" ? 3 : 2) << s.mean << " +- " << s.std;
      const int paperIndex = r == 0 ? 0 : r == 2 ? 1 : r == 3 ? 2 : -1;
      const auto paper = kPaper.find(policy);
      if (paperIndex >= 0 && paper != kPaper.end())
        cell << " [" << std::setprecision(2) << paper->second[paperIndex] << "]";
      std::cout << std::setw(26) << cell.str();
    }
    std::cout << "\n";
  }
  if (!o.out.empty()) std::cout << "\nresults: " << (std::filesystem::path(o.out) / "results.json").string() << "\n";
}

struct TimingOptions {
  double duration = 240.0;
  double switchTime = 160.0;
  std::uint64_t seed = 1;
  std::string out = "timing";
  std::string config = kTimingConfig;
};

void runTiming(const TimingOptions& o) {
  PipelineConfig config = loadConfig(o.config, pipelineSchema());
  config.parameters["RoleProvider"]["initialRole"] = {YAML::Node("goalie"), {}};
  config.parameters["RoleProvider"]["laterRole"] = {YAML::Node("striker"), {}};
  config.parameters["RoleProvider"]["switchTime"] = {YAML::Node(o.switchTime), {}};
  auto registry = makeRegistry(&config);
  SimulationRun run(config, *registry, o.seed);
  Pipeline& pipeline = run.pipeline(0);
  const std::vector<std::string> mapping = {"VisionObstacleMapper", "ObstacleMapFusion"};
  const std::vector<std::string> entropy = {"EntropyMapProvider", "ActiveGazeControl"};
  for (const auto& m : {mapping, entropy})
    for (const auto& name : m)
      if (std::find(pipeline.order().begin(), pipeline.order().end(), name) == pipeline.order().end())
        throw InputError(o.config + ": the timing experiment needs module " + name + " in the pipeline");

  const std::filesystem::path dir(o.out);
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "timing.csv");
  csv << "time,cycle,role,mapping_ms,entropy_ms,sum_ms\n";
  const auto cycles = static_cast<std::uint64_t>(std::lround(o.duration / config.cycleTime));
  const auto figureBefore = static_cast<std::uint64_t>(std::lround(0.5 * o.switchTime / config.cycleTime));
  const auto figureAfter =
      static_cast<std::uint64_t>(std::lround(0.5 * (o.switchTime + o.duration) / config.cycleTime));
  std::map<std::string, std::vector<double>> sums;
  double previousMapping = 0.0, previousEntropy = 0.0;
  for (std::uint64_t i = 0; i < cycles; ++i) {
    const double time = run.world().time();
    run.runCycle();
    const double m = totalTime(pipeline, mapping);
    const double e = totalTime(pipeline, entropy);
    const double dm = (m - previousMapping) * 1e3;
    const double de = (e - previousEntropy) * 1e3;
    previousMapping = m;
    previousEntropy = e;
    const std::string role = time >= o.switchTime ? "striker" : "goalie";
    csv << std::fixed << std::setprecision(3) << time << ',' << i << ',' << role << ',' << std::setprecision(4) << dm
        << ',' << de << ',' << dm + de << '\n';
    sums[role + " mapping"].push_back(dm);
    sums[role + " entropy"].push_back(de);
    sums[role + " sum"].push_back(dm + de);
    if (i == figureBefore) writeGazeFigures(pipeline, dir / "figures", "fig5_goalie");
    if (i == figureAfter) writeGazeFigures(pipeline, dir / "figures", "fig5_striker");
  }
  csv.close();

  std::ofstream script(dir / "timing.gp");
  script << "set terminal pngcairo size 1000,500\n"
         << "set output '" << (dir / "timing.png").string() << "'\n"
         << "set datafile separator ','\n"
         << "set title 'Per-cycle time: obstacle mapping, entropy map estimation (goalie, striker from " << o.switchTime
         << " s)'\n"
         << "set xlabel 'time [s]'\nset ylabel 'time per cycle [ms]'\nset key top left\nset grid\n"
         << "set arrow from " << o.switchTime << ", graph 0 to " << o.switchTime
         << ", graph 1 nohead dashtype 2 lc rgb 'gray'\n"
         << "plot '" << (dir / "timing.csv").string()
         << "' every ::1 using 1:4 with lines lc rgb 'blue' title 'obstacle mapping', \\\n"
         << "     '' every ::1 using 1:5 with lines lc rgb 'red' title 'entropy map estimation', \\\n"
         << "     '' every ::1 using 1:6 with lines lc rgb 'dark-green' title 'sum'\n";
  script.close();
  const std::string command = "gnuplot '" + (dir / "timing.gp").string() + "'";
  const int status = std::system(command.c_str());

  std::cout << "timing, " << o.duration << " s (" << cycles << " cycles), goalie until " << o.switchTime
            << " s, then striker\n";
  std::cout << std::left << std::setw(20) << "" << std::setw(10) << "mean" << std::setw(10) << "p99" << std::setw(10)
            << "max"
            << "[ms per cycle]\n";
  for (auto& [name, values] : sums) {
    std::sort(values.begin(), values.end());
    const Spread s = spread(values);
    const double p99 =
        values.empty() ? 0.0 : values[static_cast<std::size_t>(0.99 * static_cast<double>(values.size() - 1))];
    std::cout << std::left << std::setw(20) << name << std::fixed << std::setprecision(3) << std::setw(10) << s.mean
              << std::setw(10) << p99 << std::setw(10) << (values.empty() ? 0.0 : values.back()) << "\n";
  }
  std::cout << "csv: " << (dir / "timing.csv").string() << "\n";
  if (status == 0) {
    std::cout << "plot: " << (dir / "timing.png").string() << "\n";
  } else {
    std::cout << "plot: gnuplot failed (status " << status << "); script " << (dir / "timing.gp").string() << "\n";
  }
}

}  // namespace

void addGazeExperiments(CLI::App& app) {
  // The `experiment` command is shared with ExperimentCommand.cpp: whichever registers first creates it.
  const auto existing = app.get_subcommands([](CLI::App* s) { return s->get_name() == "experiment"; });
  CLI::App* experiment = existing.empty()
                             ? app.add_subcommand("experiment", "Run one of the paper's experiments on the simulator")
                             : existing.front();
  experiment->require_subcommand(1);

  auto c = std::make_shared<CoverageOptions>();
  auto* coverage = experiment->add_subcommand(
      "gaze-coverage",
      "Table II: field and front coverage and ball validity of active gaze, look-at-ball and scan pattern");
  coverage->add_option("--seeds", c->seeds, "number of seeds (1..N)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  coverage->add_option("--duration", c->duration, "simulated seconds per run (the Evaluator skips the first 10 s)")
      ->capture_default_str()
      ->check(CLI::Range(11.0, 3600.0));
  coverage->add_option("--out", c->out, "directory for results.json and the Fig. 5 panels");
  coverage->add_flag("--json", c->json, "print results.json instead of the table");
  coverage->add_option("--config", c->config, "pipeline file")->capture_default_str();
  coverage->add_option("--policies", c->policies, "comma-separated HeadMotionRequest providers to compare")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::IsMember(kPolicies));
  coverage->callback([c] { runCoverage(*c); });

  auto t = std::make_shared<TimingOptions>();
  auto* timing = experiment->add_subcommand(
      "timing", "Fig. 6: per-cycle time of obstacle mapping and entropy map estimation in a match");
  timing->add_option("--duration", t->duration, "simulated seconds")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 3600.0));
  timing->add_option("--switch", t->switchTime, "time of the goalie -> striker switch, s")->capture_default_str();
  timing->add_option("--seed", t->seed, "random seed")->capture_default_str();
  timing->add_option("--out", t->out, "directory for timing.csv, timing.png and the Fig. 5 panels")
      ->capture_default_str();
  timing->add_option("--config", t->config, "pipeline file")->capture_default_str();
  timing->callback([t] { runTiming(*t); });
}

}  // namespace fovea::cli
