#include "RunReport.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>
#include <vector>

namespace fovea::cli {

namespace {

struct Row {
  std::string label;
  std::string value;
  std::string unit;
  std::string reference;  ///< the target or the paper's figure, "" where no document gives one
};

struct Section {
  std::string title;
  std::vector<Row> rows;
};

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

/// The metrics object with the paths the table has shown, so that the rest can be listed.
class Metrics {
 public:
  explicit Metrics(const nlohmann::json& metrics) : metrics_(metrics) {}

  /// The number at a dotted path, or null if absent or not a number.
  const nlohmann::json* number(const std::string& path) {
    const nlohmann::json* node = &metrics_;
    std::istringstream parts(path);
    for (std::string key; std::getline(parts, key, '.');) {
      if (!node->is_object() || !node->contains(key)) return nullptr;
      node = &(*node)[key];
    }
    if (!node->is_number()) return nullptr;
    shown_.insert(path);
    return node;
  }

  /// Every number the table did not show, with its dotted path.
  void rest(const nlohmann::json& node, const std::string& path, std::vector<Row>& rows) const {
    if (node.is_object()) {
      for (const auto& [key, value] : node.items()) rest(value, path.empty() ? key : path + "." + key, rows);
    } else if (!node.is_array() && !shown_.count(path)) {
      rows.push_back({path, node.is_number_float() ? fixed(node.get<double>(), 4) : node.dump(), "", ""});
    }
  }

 private:
  const nlohmann::json& metrics_;
  std::set<std::string> shown_;
};

/// A row for the metric at `path` if present: its value times `scale` with `decimals`.
void add(Section& section, Metrics& metrics, const std::string& path, const std::string& label, const std::string& unit,
         double scale, int decimals, const std::string& reference = "") {
  const nlohmann::json* value = metrics.number(path);
  if (!value) return;
  const std::string text =
      value->is_number_float() || scale != 1.0 ? fixed(value->get<double>() * scale, decimals) : value->dump();
  section.rows.push_back({label, text, unit, reference});
}

/// The paper's Table II figures (shared/paper.md, REFERENCE.md) and the targets docs/experiments.md
/// sets for active gaze in the Table II experiment, by head behaviour.
struct TableTwo {
  std::string ball;
  std::string field;
  std::string front;
};

TableTwo tableTwo(const std::string& headProvider) {
  if (headProvider == "ActiveGazeControl") {
    return {"Table II: paper 79.96 %, target >= 90 %", "Table II: paper 75.31 %, target >= 80 %",
            "Table II: paper 100.00 %, target >= 99 %"};
  }
  if (headProvider == "LookAtBall")
    return {"Table II: paper 97.01 %", "Table II: paper 53.33 %", "Table II: paper 45.02 %"};
  return {};
}

std::string modelName(const std::string& model) {
  if (model == "grid") return "grid map (ObstacleList)";
  if (model == "sector") return "sector model";
  return model;
}

/// Mean time per cycle of the named modules, s; false if none of them ran.
bool modulesTime(const nlohmann::json& summary, const std::vector<std::string>& names, double& total) {
  total = 0.0;
  bool any = false;
  if (!summary.contains("modules")) return false;
  for (const std::string& name : names) {
    const auto& modules = summary["modules"];
    if (!modules.contains(name) || !modules[name].contains("mean")) continue;
    total += modules[name]["mean"].get<double>();
    any = true;
  }
  return any;
}

void print(std::ostringstream& out, const std::vector<Section>& sections) {
  std::size_t label = 0, value = 0, unit = 0;
  for (const Section& s : sections) {
    for (const Row& r : s.rows) {
      label = std::max(label, r.label.size());
      value = std::max(value, r.value.size());
      unit = std::max(unit, r.unit.size());
    }
  }
  for (const Section& s : sections) {
    if (s.rows.empty()) continue;
    out << "\n" << s.title << "\n";
    for (const Row& r : s.rows) {
      std::string line = "  " + r.label + std::string(label - r.label.size() + 2, ' ') +
                         std::string(value - r.value.size(), ' ') + r.value + " " + r.unit;
      if (!r.reference.empty()) line += std::string(unit - r.unit.size() + 3, ' ') + r.reference;
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out << line << "\n";
    }
  }
}

}  // namespace

std::string metricsReport(const nlohmann::json& summary, const std::string& headProvider) {
  if (!summary.contains("metrics") || !summary["metrics"].is_object() || summary["metrics"].empty()) return "";
  const nlohmann::json& json = summary["metrics"];
  Metrics metrics(json);
  std::ostringstream out;
  const nlohmann::json* cycles = metrics.number("cycles");
  const bool evaluated = !cycles || cycles->get<double>() > 0.0;
  std::vector<Section> sections;

  if (!evaluated) {
    out << "metrics: no cycle evaluated (the run ended within the Evaluator's warm-up, its `warmup` parameter)\n";
  } else {
    out << "metrics (Evaluator";
    if (cycles) out << ", " << cycles->dump() << " cycles after its warm-up";
    out << "; targets and paper figures where a document gives them):\n";

    const TableTwo paper = tableTwo(headProvider);
    Section observation{"ball and observation", {}};
    add(observation, metrics, "ballValidity", "ball model validity", "%", 1.0, 2, paper.ball);
    add(observation, metrics, "ballValidityRaw", "ball model flagged valid", "%", 1.0, 2);
    add(observation, metrics, "fieldObserved", "soccer field observed", "%", 1.0, 2, paper.field);
    add(observation, metrics, "frontObserved", "robot's front observed", "%", 1.0, 2, paper.front);
    add(observation, metrics, "frontObservable", "front observable (its ceiling)", "%", 1.0, 2);
    sections.push_back(observation);

    Section localization{"localization (RobotPose against the true pose)", {}};
    add(localization, metrics, "localization.positionRmse", "position RMSE", "m", 1.0, 3);
    add(localization, metrics, "localization.headingRmse", "heading RMSE", "rad", 1.0, 3);
    add(localization, metrics, "localization.lostShare", "cycles lost (error > 0.5 m)", "%", 100.0, 2);
    sections.push_back(localization);

    // docs/mapping.md "Map quality" sets 0.90 for ObstacleList on the fig2 scene, the scene of tools/run.
    Section map{"obstacle map (ObstacleList against the true objects)", {}};
    add(map, metrics, "map.precision", "precision", "", 1.0, 3, "target >= 0.90");
    add(map, metrics, "map.recall", "recall", "", 1.0, 3, "target >= 0.90");
    add(map, metrics, "map.positionError", "position error of the matches", "m", 1.0, 3);
    // The breakdown (docs/evaluation.md "map"): rates per band and kind, the trail, the causes;
    // the counts behind the rates are in summary.json only.
    for (const char* group : {"bands", "kinds"}) {
      if (!json.contains("map") || !json["map"].contains(group)) continue;
      for (const auto& [name, counts] : json["map"][group].items()) {
        const std::string path = std::string("map.") + group + "." + name;
        const std::string label = std::string(group) == "bands" ? name + " m from the robot" : name + "s";
        add(map, metrics, path + ".precision", "precision, " + label, "", 1.0, 3);
        add(map, metrics, path + ".recall", "recall, " + label, "", 1.0, 3);
        for (const char* count : {"reported", "truths", "matched", "found"}) metrics.number(path + "." + count);
      }
    }
    add(map, metrics, "map.trail.mean", "trail behind moving obstacles, mean", "m", 1.0, 3, "target < 0.3 m");
    add(map, metrics, "map.trail.max", "trail behind moving obstacles, max", "m", 1.0, 3);
    add(map, metrics, "map.trail.samples", "trail samples", "", 1.0, 0);
    for (const char* group : {"falsePositives", "misses"}) {
      if (!json.contains("map") || !json["map"].contains(group)) continue;
      for (const auto& [cause, count] : json["map"][group].items())
        add(map, metrics, std::string("map.") + group + "." + cause,
            std::string(group) == "misses" ? "misses, " + cause : "false positives, " + cause, "cycles", 1.0, 0);
    }
    sections.push_back(map);

    Section table{"obstacle position error (Table I), sampled every 500 ms", {}};
    if (json.contains("obstacleErrors") && json["obstacleErrors"].is_object()) {
      for (const auto& [model, statistics] : json["obstacleErrors"].items()) {
        std::string reference;
        if (model == "grid") reference = "Table I, one pole at 1 / 2 / 3 m: paper 33.0 / 50.69 / 192.55 mm";
        if (model == "sector") reference = "Table I, one pole at 1 / 2 / 3 m: paper 227.92 / 227.2 / 383.0 mm";
        const std::string path = "obstacleErrors." + model;
        add(table, metrics, path + ".std", modelName(model) + ", standard deviation", "mm", 1e3, 1, reference);
        add(table, metrics, path + ".mean", modelName(model) + ", mean", "mm", 1e3, 1);
        add(table, metrics, path + ".count", modelName(model) + ", samples", "", 1.0, 0);
      }
    }
    sections.push_back(table);

    Section ghosts{"ghosts (cells left occupied behind a moving obstacle)", {}};
    add(ghosts, metrics, "ghosts.ghostCells", "ghost cells", "", 1.0, 0);
    add(ghosts, metrics, "ghosts.lifetimeMean", "ghost lifetime, mean", "s", 1.0, 2);
    add(ghosts, metrics, "ghosts.lifetimeMax", "ghost lifetime, max", "s", 1.0, 2);
    add(ghosts, metrics, "ghosts.stillOccupied", "ghosts still occupied at the head turn", "", 1.0, 0);
    add(ghosts, metrics, "ghosts.knownCells", "cells known at the head turn", "", 1.0, 0);
    add(ghosts, metrics, "ghosts.resetMean", "time back to unknown, mean", "s", 1.0, 2);
    add(ghosts, metrics, "ghosts.resetMax", "time back to unknown, max", "s", 1.0, 2);
    add(ghosts, metrics, "ghosts.neverReset", "cells never back to unknown", "", 1.0, 0);
    sections.push_back(ghosts);
  }

  // The paper's runtime figures (Sec. VII-A, on a 1.6 GHz Atom Z530), the modules grouped as
  // `fovea experiment timing` groups them. Its "20 ms never exceeded" is a maximum, which a mean
  // cannot be held against.
  Section timing{"runtime per cycle, mean over all cycles (modules grouped as in `fovea experiment timing`)", {}};
  double mapping = 0.0, entropy = 0.0;
  const bool hasMapping = modulesTime(summary, {"VisionObstacleMapper", "ObstacleMapFusion"}, mapping);
  const bool hasEntropy = modulesTime(summary, {"EntropyMapProvider", "ActiveGazeControl"}, entropy);
  if (hasMapping) {
    timing.rows.push_back(
        {"obstacle mapping and fusion", fixed(mapping * 1e3, 3), "ms", "paper 3.8 ms mean (1.6 GHz Atom)"});
  }
  if (hasEntropy) {
    timing.rows.push_back({"entropy map and gaze", fixed(entropy * 1e3, 3), "ms", "paper 5.4 to 15.6 ms (its range)"});
  }
  sections.push_back(timing);

  if (evaluated) {
    Section other{"other metrics (JSON path, unit as in docs/evaluation.md)", {}};
    metrics.rest(json, "", other.rows);
    sections.push_back(other);
  }
  print(out, sections);
  return out.str();
}

}  // namespace fovea::cli
