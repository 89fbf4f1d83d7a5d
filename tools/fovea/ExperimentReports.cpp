#include "ExperimentReports.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>

#include "Cli.h"
#include "MapQualityReport.h"
#include "NavigationReport.h"

namespace fovea::cli {

Spread spread(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) return s;
  for (const double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  for (const double v : values) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(values.size()));
  return s;
}

void save(const std::string& out, const std::string& file, const nlohmann::json& results) {
  if (out.empty()) return;
  std::filesystem::create_directories(out);
  std::ofstream(std::filesystem::path(out) / file) << results.dump(2) << "\n";
}

namespace {

/// A metric of a run by its path ("localization.positionRmse"); NaN when the run lacks it.
double metric(const nlohmann::json& metrics, const std::string& path) {
  const nlohmann::json* node = &metrics;
  std::istringstream parts(path);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!node->is_object() || !node->contains(part)) return std::nan("");
    node = &(*node)[part];
  }
  return node->is_number() ? node->get<double>() : std::nan("");
}

/// The YAML scalar as JSON: integer, number, boolean or string.
nlohmann::json scalarJson(const YAML::Node& n) {
  long long i = 0;
  double d = 0.0;
  bool b = false;
  const std::string& text = n.Scalar();
  if (text.find_first_of(".eE") == std::string::npos && YAML::convert<long long>::decode(n, i)) return i;
  if (YAML::convert<double>::decode(n, d)) return d;
  if (YAML::convert<bool>::decode(n, b)) return b;
  return text;
}

nlohmann::json labelJson(const YAML::Node& label) {
  nlohmann::json j = nlohmann::json::object();
  if (label && label.IsMap())
    for (const auto& kv : label) j[kv.first.as<std::string>()] = scalarJson(kv.second);
  return j;
}

/// Pooled population statistics of several runs' ErrorStatistics (exact, see EvaluationMetrics.h).
struct Pool {
  double sum = 0.0;
  double sumSquares = 0.0;
  std::uint64_t count = 0;
  void add(const nlohmann::json& s) {
    const auto n = static_cast<double>(s.at("count").get<std::uint64_t>());
    const double mean = s.at("mean").get<double>();
    const double std = s.at("std").get<double>();
    sum += n * mean;
    sumSquares += n * (std * std + mean * mean);
    count += s.at("count").get<std::uint64_t>();
  }
  nlohmann::json json() const {
    const double mean = count ? sum / static_cast<double>(count) : 0.0;
    const double variance = count ? std::max(0.0, sumSquares / static_cast<double>(count) - mean * mean) : 0.0;
    return {{"std", std::sqrt(variance)}, {"mean", mean}, {"count", count}};
  }
};

std::string millimetres(double metres) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << metres * 1e3;
  return s.str();
}

/// The runs of each variant, in the file's order: [first, end) into plans and results.
std::vector<std::pair<std::size_t, std::size_t>> variantRuns(const ExperimentOutcome& r) {
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  for (std::size_t i = 0; i < r.plans.size(); ++i) {
    if (r.plans[i].first) ranges.push_back({i, i});
    ranges.back().second = i + 1;
  }
  return ranges;
}

void obstacleAccuracy(const ExperimentOutcome& r, const ExperimentOptions& o) {
  const Experiment& e = r.experiment;
  nlohmann::json experiments = nlohmann::json::array();
  std::vector<double> poseRmse;
  std::vector<const ExperimentVariant*> variants;
  for (const auto& [first, end] : variantRuns(r)) {
    Pool grid, sector;
    double squares = 0.0;
    std::uint64_t cycles = 0;
    for (std::size_t i = first; i < end; ++i) {
      const nlohmann::json& m = r.results[i].metrics;
      const double rmse =
          std::isnan(metric(m, "localization.positionRmse")) ? 0.0 : metric(m, "localization.positionRmse");
      squares += rmse * rmse * static_cast<double>(m.value("cycles", 0ULL));
      cycles += m.value("cycles", 0ULL);
      if (m.contains("obstacleErrors") && m["obstacleErrors"].contains("grid")) grid.add(m["obstacleErrors"]["grid"]);
      if (m.contains("obstacleErrors") && m["obstacleErrors"].contains("sector"))
        sector.add(m["obstacleErrors"]["sector"]);
    }
    const ExperimentVariant& v = *std::find_if(e.variants.begin(), e.variants.end(),
                                               [&](const auto& x) { return x.name == r.plans[first].variant; });
    variants.push_back(&v);
    nlohmann::json entry = labelJson(v.label);
    entry["grid"] = grid.json();
    entry["sector"] = sector.json();
    experiments.push_back(entry);
    poseRmse.push_back(cycles ? std::sqrt(squares / static_cast<double>(cycles)) : 0.0);
  }
  const nlohmann::json results = {
      {"mode", "image"}, {"seeds", e.seeds}, {"pose", r.pose}, {"experiments", experiments}};
  if (o.json) {
    std::cout << results.dump(2) << "\n";
  } else {
    std::cout << "Table I: obstacle position error, single pole ahead, sampled every 500 ms; mode image, pose "
              << r.pose << ", " << e.seeds << " seed(s) x " << e.duration << " s per distance\n";
    // Scene variants (obstacle-accuracy-calibrated-scenes) label their rows "1 m scene".
    int labelWidth = 10;
    for (const auto& x : experiments)
      if (x.contains("scene"))
        labelWidth = std::max(labelWidth, static_cast<int>(x["scene"].get<std::string>().size()) + 7);
    std::cout << std::left << std::setw(labelWidth) << "distance" << std::setw(8) << "model" << std::right
              << std::setw(12) << "std [mm]" << std::setw(12) << "mean [mm]" << std::setw(8) << "count" << std::setw(16)
              << "paper std [mm]" << std::setw(16) << "pose RMSE [mm]"
              << "\n";
    for (std::size_t k = 0; k < experiments.size(); ++k) {
      for (const char* model : {"sector", "grid"}) {
        const auto& s = experiments[k][model];
        const auto paper = variants[k]->reference.find(std::string("obstacleErrors.") + model + ".std");
        std::ostringstream d;
        if (experiments[k].contains("distance")) {
          d << experiments[k]["distance"].get<double>() << " m";
          if (experiments[k].contains("scene")) d << " " << experiments[k]["scene"].get<std::string>();
        } else {
          d << variants[k]->name;
        }
        std::cout << std::left << std::setw(labelWidth) << d.str() << std::setw(8) << model << std::right
                  << std::setw(12) << millimetres(s["std"]) << std::setw(12) << millimetres(s["mean"]) << std::setw(8)
                  << s["count"].get<std::uint64_t>() << std::setw(16)
                  << (paper != variants[k]->reference.end() ? millimetres(paper->second) : std::string("-"))
                  << std::setw(16) << millimetres(poseRmse[k]) << "\n";
      }
    }
  }
  if (!o.out.empty()) {
    save(o.out, "results.json", results);
    if (!o.json) std::cout << "results: " << (std::filesystem::path(o.out) / "results.json").string() << "\n";
  }
}

void ghosts(const ExperimentOutcome& r, const ExperimentOptions& o) {
  nlohmann::json results = {{"seed", r.plans.front().seed}, {"pose", r.pose}, {"variants", nlohmann::json::object()}};
  for (std::size_t i = 0; i < r.plans.size(); ++i) {
    const ExperimentVariant& v = *std::find_if(r.experiment.variants.begin(), r.experiment.variants.end(),
                                               [&](const auto& x) { return x.name == r.plans[i].variant; });
    const nlohmann::json& m = r.results[i].metrics;
    if (!m.contains("ghosts"))
      throw InputError(r.experiment.file.string() + ": no ghost metric (set Evaluator.ghostTarget)");
    const nlohmann::json& g = m["ghosts"];
    nlohmann::json entry = labelJson(v.label);
    entry["ghostCells"] = g["ghostCells"];
    entry["ghostLifetime"] = {{"mean", g["lifetimeMean"]}, {"max", g["lifetimeMax"]}};
    entry["stillOccupied"] = g["stillOccupied"];
    entry["knownCells"] = g["knownCells"];
    entry["resetTime"] = {{"mean", g["resetMean"]}, {"max", g["resetMax"]}};
    entry["neverReset"] = g["neverReset"];
    results["variants"][v.name] = entry;
  }
  if (o.json) {
    std::cout << results.dump(2) << "\n";
  } else {
    std::cout << "Vision layer dynamics: " << r.experiment.description << "; pose " << r.pose << ", seed "
              << r.plans.front().seed << "\n";
    std::cout << std::left << std::setw(16) << "variant" << std::right << std::setw(8) << "ghosts" << std::setw(12)
              << "mean [s]" << std::setw(10) << "max [s]" << std::setw(8) << "stuck" << std::setw(8) << "known"
              << std::setw(16) << "reset mean [s]" << std::setw(12) << "reset max" << std::setw(8) << "never"
              << "\n";
    for (const RunPlan& p : r.plans) {
      const auto& g = results["variants"][p.variant];
      std::cout << std::left << std::setw(16) << p.variant << std::right << std::fixed << std::setprecision(2)
                << std::setw(8) << g["ghostCells"].get<std::uint64_t>() << std::setw(12)
                << g["ghostLifetime"]["mean"].get<double>() << std::setw(10) << g["ghostLifetime"]["max"].get<double>()
                << std::setw(8) << g["stillOccupied"].get<std::uint64_t>() << std::setw(8)
                << g["knownCells"].get<std::uint64_t>() << std::setw(16) << g["resetTime"]["mean"].get<double>()
                << std::setw(12) << g["resetTime"]["max"].get<double>() << std::setw(8)
                << g["neverReset"].get<std::uint64_t>() << "\n";
    }
    std::cout
        << "ghosts: cells occupied (p > 0.7) after the pole left them while they were seen again; mean/max: how long\n"
           "they stayed occupied (cells still occupied when the head turned away count with the time until then);\n"
           "stuck: those still occupied then. reset: time from a known cell's last observation to unknown; never:\n"
           "cells still known at the end.\n";
  }
  save(o.out, "ghosts.json", results);
}

const char* rowName(const std::string& metric) {
  static const std::map<std::string, const char*> rows = {
      {"ballValidity", "ball model validity [%]"},       {"ballValidityRaw", "  raw (flagged valid) [%]"},
      {"fieldObserved", "soccer field observed [%]"},    {"frontObserved", "robot's front observed [%]"},
      {"frontObservable", "  ceiling (unoccluded) [%]"}, {"localization.positionRmse", "position RMSE [m]"}};
  const auto it = rows.find(metric);
  return it == rows.end() ? metric.c_str() : it->second;
}

/// The results.json key of a metric (gaze-coverage keeps the short names it always had).
std::string metricKey(const std::string& metric) {
  return metric == "localization.positionRmse" ? "positionRmse" : metric;
}

void gazeCoverage(const ExperimentOutcome& r, const ExperimentOptions& o) {
  const Experiment& e = r.experiment;
  nlohmann::json policies = nlohmann::json::object();
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, Spread>> table;
  for (const auto& [first, end] : variantRuns(r)) {
    const std::string& policy = r.plans[first].variant;
    order.push_back(policy);
    std::map<std::string, std::vector<double>> samples;
    for (std::size_t i = first; i < end; ++i) {
      for (const auto& name : e.metrics) samples[name].push_back(metric(r.results[i].metrics, name));
      if (!o.json) std::cerr << policy << " seed " << r.plans[i].seed << ": " << r.results[i].metrics.dump() << "\n";
    }
    nlohmann::json entry = nlohmann::json::object();
    for (const auto& name : e.metrics) {
      const Spread s = spread(samples[name]);
      table[policy][name] = s;
      entry[metricKey(name)] = {{"mean", s.mean}, {"std", s.std}};
    }
    policies[policy] = entry;
  }
  const nlohmann::json results = {{"mode", "image"},        {"seeds", e.seeds},
                                  {"duration", e.duration}, {"config", r.plans.front().config.file.string()},
                                  {"pose", r.pose},         {"policies", policies}};
  save(o.out, "results.json", results);
  if (o.json) {
    std::cout << results.dump(2) << "\n";
    return;
  }
  std::cout << "Table II (gaze coverage), " << e.seeds << " seeds x " << e.duration
            << " s, full pipeline on rendered images\n";
  std::cout << "mean +- std over seeds; paper figures in brackets\n\n";
  std::cout << std::left << std::setw(28) << "";
  for (const std::string& policy : order) std::cout << std::setw(26) << policy;
  std::cout << "\n";
  for (const std::string& name : e.metrics) {
    std::cout << std::left << std::setw(28) << rowName(name);
    for (const std::string& policy : order) {
      const Spread s = table[policy][name];
      std::ostringstream cell;
      cell << std::fixed << std::setprecision(name == "localization.positionRmse" ? 3 : 2) << s.mean << " +- " << s.std;
      const ExperimentVariant& v =
          *std::find_if(e.variants.begin(), e.variants.end(), [&](const auto& x) { return x.name == policy; });
      if (const auto paper = v.reference.find(name); paper != v.reference.end())
        cell << " [" << std::setprecision(2) << paper->second << "]";
      std::cout << std::setw(26) << cell.str();
    }
    std::cout << "\n";
  }
  if (!o.out.empty()) std::cout << "\nresults: " << (std::filesystem::path(o.out) / "results.json").string() << "\n";
}

void timing(const ExperimentOutcome& r, const ExperimentOptions& o) {
  const RunPlan& plan = r.plans.front();
  const std::vector<CycleTime>& rows = r.results.front().cycles;
  const auto switchNode =
      plan.config.parameters.count("RoleProvider") && plan.config.parameters.at("RoleProvider").count("switchTime")
          ? plan.config.parameters.at("RoleProvider").at("switchTime").node.as<double>()
          : 0.0;
  const std::filesystem::path dir = o.out.empty() ? std::filesystem::path("timing") : std::filesystem::path(o.out);
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "timing.csv");
  csv << "time,cycle,role,mapping_ms,entropy_ms,sum_ms\n";
  std::map<std::string, std::vector<double>> sums;
  for (const CycleTime& c : rows) {
    csv << std::fixed << std::setprecision(3) << c.time << ',' << c.cycle << ',' << c.role << ','
        << std::setprecision(4) << c.mapping << ',' << c.entropy << ',' << c.mapping + c.entropy << '\n';
    sums[c.role + " mapping"].push_back(c.mapping);
    sums[c.role + " entropy"].push_back(c.entropy);
    sums[c.role + " sum"].push_back(c.mapping + c.entropy);
  }
  csv.close();
  std::ofstream script(dir / "timing.gp");
  script << "set terminal pngcairo size 1000,500\n"
         << "set output '" << (dir / "timing.png").string() << "'\n"
         << "set datafile separator ','\n"
         << "set title 'Per-cycle time: obstacle mapping, entropy map estimation (goalie, striker from " << switchNode
         << " s)'\n"
         << "set xlabel 'time [s]'\nset ylabel 'time per cycle [ms]'\nset key top left\nset grid\n"
         << "set arrow from " << switchNode << ", graph 0 to " << switchNode
         << ", graph 1 nohead dashtype 2 lc rgb 'gray'\n"
         << "plot '" << (dir / "timing.csv").string()
         << "' every ::1 using 1:4 with lines lc rgb 'blue' title 'obstacle mapping', \\\n"
         << "     '' every ::1 using 1:5 with lines lc rgb 'red' title 'entropy map estimation', \\\n"
         << "     '' every ::1 using 1:6 with lines lc rgb 'dark-green' title 'sum'\n";
  script.close();
  const std::string command = "gnuplot '" + (dir / "timing.gp").string() + "'";
  const int status = std::system(command.c_str());
  std::cout << "timing, " << plan.duration << " s (" << rows.size() << " cycles), goalie until " << switchNode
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

void writeReport(const ExperimentOutcome& outcome, const ExperimentOptions& options) {
  const std::string& report = outcome.experiment.report;
  if (report == "obstacle-accuracy") obstacleAccuracy(outcome, options);
  if (report == "ghosts") ghosts(outcome, options);
  if (report == "gaze-coverage") gazeCoverage(outcome, options);
  if (report == "timing") timing(outcome, options);
  if (report == "map-quality") mapQualityReport(outcome, options);
  if (report == "navigation") navigationReport(outcome, options);
}

void listExperiments(std::ostream& out) {
  std::set<std::string> seen;
  for (const std::filesystem::path& dir : experimentDirectories()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
      if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      if (!seen.insert(file.stem().string()).second) continue;
      const Experiment e = loadExperiment(file);
      out << std::left << std::setw(20) << e.name << e.description << "\n";
    }
  }
}

}  // namespace fovea::cli
