#include "NavigationReport.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "Cli.h"

namespace fovea::cli {

namespace {

/// One run's navigation figures.
struct Run {
  double collisions = 0.0;
  double walkedInto = 0.0;  ///< of the collisions: a walker walked into the robot
  double pathInto = 0.0;    ///< of the others: the planned path led into the object
  double collisionSeconds = 0.0;
  bool reached = false;
  double timeToBall = 0.0;
  double ratio = 0.0;
  double ballValidity = 0.0;
  double pathObserved = 0.0;
};

/// The runs of one table cell (policy x map, or policy x map x scene).
struct Cell {
  std::string policy;
  std::string map;
  std::string scene;
  std::vector<Run> runs;

  template <class F>
  std::vector<double> values(F f, bool reachedOnly = false) const {
    std::vector<double> v;
    for (const Run& r : runs)
      if (!reachedOnly || r.reached) v.push_back(f(r));
    return v;
  }
  std::size_t reached() const {
    return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [](const Run& r) { return r.reached; }));
  }
};

std::string label(const ExperimentVariant& v, const char* key) {
  if (!v.label || !v.label[key])
    throw InputError(v.where.str() + ": variant '" + v.name + "' needs label." + key + " for the navigation report");
  return v.label[key].as<std::string>();
}

Run runOf(const nlohmann::json& m, const std::string& file) {
  if (!m.contains("navigation"))
    throw InputError(file + ": no navigation metrics; the navigation report needs a Path provider (PathPlanner)");
  const nlohmann::json& n = m["navigation"];
  Run r;
  r.collisions = n.at("collisions").get<double>();
  r.walkedInto = n.value("collisionsWalkedInto", 0.0);
  r.pathInto = n.value("collisionsPathInto", 0.0);
  r.collisionSeconds = n.at("collisionSeconds").get<double>();
  r.reached = n.at("ballReached").get<bool>();
  r.timeToBall = n.at("timeToBall").get<double>();
  r.ratio = n.at("pathLengthRatio").get<double>();
  r.ballValidity = m.value("ballValidity", 0.0);
  r.pathObserved = n.at("pathObserved").get<double>();
  return r;
}

/// Mean of the values, or null when there are none.
nlohmann::json meanOrNull(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  return spread(v).mean;
}

std::string text(const std::vector<double>& v, int precision) {
  if (v.empty()) return "-";
  const Spread s = spread(v);
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << s.mean << " +- " << s.std;
  return out.str();
}

void printTable(std::ostream& out, const std::vector<Cell>& cells, bool scenes) {
  out << std::left << std::setw(26) << "policy" << std::setw(8) << "map";
  if (scenes) out << std::setw(8) << "scene";
  out << std::right << std::setw(7) << "coll." << std::setw(8) << "runs" << std::setw(12) << "walker/path"
      << std::setw(16) << "contact [s]" << std::setw(9) << "reached" << std::setw(16) << "to ball [s]" << std::setw(15)
      << "length ratio" << std::setw(16) << "ball valid [%]" << std::setw(16) << "path seen [%]"
      << "\n";
  for (const Cell& c : cells) {
    double collisions = 0.0;
    double walkedInto = 0.0;
    double pathInto = 0.0;
    std::size_t colliding = 0;
    for (const Run& r : c.runs) {
      collisions += r.collisions;
      walkedInto += r.walkedInto;
      pathInto += r.pathInto;
      if (r.collisions > 0.0) ++colliding;
    }
    out << std::left << std::setw(26) << c.policy << std::setw(8) << c.map;
    if (scenes) out << std::setw(8) << c.scene;
    std::ostringstream runs, reached, causes;
    runs << colliding << "/" << c.runs.size();
    causes << walkedInto << "/" << pathInto;
    reached << c.reached() << "/" << c.runs.size();
    out << std::right << std::setw(7) << collisions << std::setw(8) << runs.str() << std::setw(12) << causes.str()
        << std::setw(16) << text(c.values([](const Run& r) { return r.collisionSeconds; }), 2) << std::setw(9)
        << reached.str() << std::setw(16) << text(c.values([](const Run& r) { return r.timeToBall; }, true), 1)
        << std::setw(15) << text(c.values([](const Run& r) { return r.ratio; }, true), 2) << std::setw(16)
        << text(c.values([](const Run& r) { return r.ballValidity; }), 1) << std::setw(16)
        << text(c.values([](const Run& r) { return r.pathObserved; }), 1) << "\n";
  }
}

}  // namespace

void navigationReport(const ExperimentOutcome& r, const ExperimentOptions& o) {
  const Experiment& e = r.experiment;
  std::vector<Cell> cells;   // policy x map, in the file's order
  std::vector<Cell> scenes;  // policy x map x scene
  for (std::size_t i = 0; i < r.plans.size(); ++i) {
    const ExperimentVariant& v = *std::find_if(e.variants.begin(), e.variants.end(),
                                               [&](const auto& x) { return x.name == r.plans[i].variant; });
    const std::string policy = label(v, "policy");
    const std::string map = label(v, "map");
    const std::string scene = v.label["scene"] ? v.label["scene"].as<std::string>() : v.name;
    const Run run = runOf(r.results[i].metrics, e.file.string());
    auto find = [](std::vector<Cell>& list, const Cell& key, bool byScene) -> Cell& {
      const auto it = std::find_if(list.begin(), list.end(), [&](const Cell& c) {
        return c.policy == key.policy && c.map == key.map && (!byScene || c.scene == key.scene);
      });
      if (it != list.end()) return *it;
      list.push_back(key);
      return list.back();
    };
    find(cells, {policy, map, "", {}}, false).runs.push_back(run);
    find(scenes, {policy, map, scene, {}}, true).runs.push_back(run);
  }

  nlohmann::json list = nlohmann::json::array();
  for (const Cell& c : cells) {
    double collisions = 0.0;
    double walkedInto = 0.0;
    double pathInto = 0.0;
    for (const Run& run : c.runs) {
      collisions += run.collisions;
      walkedInto += run.walkedInto;
      pathInto += run.pathInto;
    }
    list.push_back({{"policy", c.policy},
                    {"map", c.map},
                    {"collisions", static_cast<std::uint64_t>(collisions)},
                    {"collisionsWalkedInto", static_cast<std::uint64_t>(walkedInto)},
                    {"collisionsPathInto", static_cast<std::uint64_t>(pathInto)},
                    {"collisionSeconds", spread(c.values([](const Run& x) { return x.collisionSeconds; })).mean},
                    {"timeToBall", meanOrNull(c.values([](const Run& x) { return x.timeToBall; }, true))},
                    {"pathLengthRatio", meanOrNull(c.values([](const Run& x) { return x.ratio; }, true))},
                    {"ballValidity", spread(c.values([](const Run& x) { return x.ballValidity; })).mean},
                    {"pathObserved", spread(c.values([](const Run& x) { return x.pathObserved; })).mean}});
  }
  const nlohmann::json results = {{"seeds", e.seeds}, {"cells", list}};
  save(o.out, "results.json", results);
  if (o.json) {
    std::cout << results.dump(2) << "\n";
    return;
  }
  std::cout << "Navigation: the striker to the ball, " << e.seeds << " seed(s) x " << e.duration
            << " s per scene; pose " << r.pose << "\n"
            << "coll.: contact events summed over the runs; runs: runs with a contact; walker/path: of the\n"
               "contacts, those a walker began by walking into the robot / those where the planned path led\n"
               "into the object (the rest: off the path's heading); reached: runs that came to the ball;\n"
               "to ball, length ratio: over those; mean +- std over runs (scenes and seeds)\n\n";
  printTable(std::cout, cells, false);
  std::cout << "\nper scene (mean +- std over seeds):\n";
  printTable(std::cout, scenes, true);
  if (!o.out.empty()) std::cout << "\nresults: " << (std::filesystem::path(o.out) / "results.json").string() << "\n";
}

}  // namespace fovea::cli
