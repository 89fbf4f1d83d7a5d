#include "MapQualityReport.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "FieldLoader.h"
#include "Figures.h"

namespace fovea::cli {

namespace {

const std::vector<std::string> kBands = {"0-1", "1-2", "2-3", "3+"};
const std::vector<std::string> kKinds = {"robot", "pole", "post"};

/// BGR colour of each cause in the top view; a cause not listed is drawn grey.
cv::Scalar causeColour(const std::string& cause) {
  static const std::map<std::string, cv::Scalar> colours = {
      {"fieldBoundary", {0, 0, 230}}, {"trail", {230, 0, 230}},     {"split", {0, 160, 255}},
      {"hiddenFoot", {255, 120, 0}},  {"misplaced", {0, 220, 220}}, {"imageBorder", {255, 255, 0}},
      {"farStamp", {120, 60, 0}},     {"merged", {0, 100, 0}},      {"notInView", {200, 200, 200}},
      {"faded", {180, 0, 120}},       {"other", {60, 60, 60}}};
  const auto it = colours.find(cause);
  return it == colours.end() ? cv::Scalar(128, 128, 128) : it->second;
}

double at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* node = &j;
  for (const char* part : path) {
    if (!node->is_object() || !node->contains(part)) return std::nan("");
    node = &(*node)[part];
  }
  return node->is_number() ? node->get<double>() : std::nan("");
}

std::string cell(const Spread& s, int precision = 2) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << s.mean << " +- " << s.std;
  return out.str();
}

/// The top view of one run's sampled errors: false positives as crosses, misses as rings, in
/// their cause's colour, over the field and the scene's true obstacles (grey discs).
void drawCauses(const std::filesystem::path& file, const Scenario& scenario, const nlohmann::json& errors,
                const std::string& title) {
  const FieldDimensions field = loadField(scenario.fieldFile);
  const FieldView view = FieldView::wholeField(field, 100.0);
  cv::Mat image = view.canvas(cv::Scalar(255, 255, 255));
  view.drawField(image, field, true, cv::Scalar(255, 255, 255));
  for (const ScenarioRobot& r : scenario.robots) {
    cv::circle(image, view.pixel(r.start.translation()), view.pixels(0.12), cv::Scalar(90, 90, 90), cv::FILLED,
               cv::LINE_AA);
    if (r.controller == Controller::cognition) view.drawPose(image, r.start, cv::Scalar(255, 0, 0));
  }
  for (const ScenarioObstacle& o : scenario.obstacles)
    cv::circle(image, view.pixel(o.position), view.pixels(o.radius), cv::Scalar(90, 90, 90), cv::FILLED, cv::LINE_AA);
  std::map<std::string, int> counts;
  for (const nlohmann::json& e : errors) {
    const std::string cause = e.at("cause").get<std::string>();
    const bool miss = e.at("miss").get<bool>();
    const cv::Point p = view.pixel({e.at("x").get<double>(), e.at("y").get<double>()});
    const cv::Scalar colour = causeColour(cause);
    if (miss) {
      cv::circle(image, p, 7, colour, 2, cv::LINE_AA);
    } else {
      cv::drawMarker(image, p, colour, cv::MARKER_TILTED_CROSS, 10, 2, cv::LINE_AA);
    }
    ++counts[(miss ? "miss " : "false positive ") + cause];
  }
  std::vector<LegendEntry> legend;
  for (const auto& [name, n] : counts)
    legend.push_back({name + " (" + std::to_string(n) + ")", causeColour(name.substr(name.rfind(' ') + 1))});
  std::filesystem::create_directories(file.parent_path());
  cv::imwrite(file.string(), framed(image, title, legend));
}

}  // namespace

void mapQualityReport(const ExperimentOutcome& r, const ExperimentOptions& o) {
  const Experiment& e = r.experiment;
  nlohmann::json scenes = nlohmann::json::object();
  std::vector<std::string> order;
  std::set<std::string> fpCauses, missCauses;
  for (std::size_t first = 0; first < r.plans.size();) {
    std::size_t end = first + 1;
    while (end < r.plans.size() && !r.plans[end].first) ++end;
    const std::string& name = r.plans[first].variant;
    order.push_back(name);
    std::map<std::string, std::vector<double>> samples;
    std::map<std::string, double> fp, miss;
    for (std::size_t i = first; i < end; ++i) {
      const nlohmann::json& map = r.results[i].metrics.at("map");
      samples["precision"].push_back(at(map, {"precision"}));
      samples["recall"].push_back(at(map, {"recall"}));
      for (const std::string& b : kBands) {
        samples[b + ".precision"].push_back(at(map, {"bands", b.c_str(), "precision"}));
        samples[b + ".recall"].push_back(at(map, {"bands", b.c_str(), "recall"}));
      }
      for (const std::string& k : kKinds) {
        if (!map.contains("kinds") || !map["kinds"].contains(k)) continue;
        samples[k + ".precision"].push_back(at(map, {"kinds", k.c_str(), "precision"}));
        samples[k + ".recall"].push_back(at(map, {"kinds", k.c_str(), "recall"}));
      }
      if (at(map, {"trail", "samples"}) > 0) {
        samples["trail.mean"].push_back(at(map, {"trail", "mean"}));
        samples["trail.max"].push_back(at(map, {"trail", "max"}));
      }
      for (const auto& [cause, n] : map.at("falsePositives").items()) {
        fp[cause] += n.get<double>();
        fpCauses.insert(cause);
      }
      for (const auto& [cause, n] : map.at("misses").items()) {
        miss[cause] += n.get<double>();
        missCauses.insert(cause);
      }
      if (!o.json)
        std::cerr << name << " seed " << r.plans[i].seed << ": precision " << map.at("precision") << ", recall "
                  << map.at("recall") << "\n";
    }
    nlohmann::json scene = nlohmann::json::object();
    for (const auto& [key, values] : samples) {
      const Spread s = spread(values);
      scene[key] = {{"mean", s.mean}, {"std", s.std}};
    }
    scene["falsePositives"] = fp;
    scene["misses"] = miss;
    scenes[name] = scene;
    if (!o.out.empty()) {
      const std::filesystem::path file = std::filesystem::path(o.out) / "figures" / ("causes_" + name + ".png");
      drawCauses(
          file, r.plans[first].scenario, r.results[first].metrics.at("map").at("errors"),
          name + ", seed " + std::to_string(r.plans[first].seed) + ": false positives (x) and misses (o) by cause");
    }
    first = end;
  }
  const nlohmann::json results = {{"seeds", e.seeds},
                                  {"duration", e.duration},
                                  {"config", r.plans.front().config.file.string()},
                                  {"pose", r.pose},
                                  {"scenes", scenes}};
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    std::ofstream(std::filesystem::path(o.out) / "results.json") << results.dump(2) << "\n";
  }
  if (o.json) {
    std::cout << results.dump(2) << "\n";
    return;
  }
  auto value = [&](const std::string& scene, const std::string& key) {
    const nlohmann::json& s = scenes[scene];
    if (!s.contains(key)) return std::string("-");
    return cell({s[key]["mean"].get<double>(), s[key]["std"].get<double>()});
  };
  std::cout << "map quality (ObstacleList), " << e.seeds << " seeds x " << e.duration << " s, pose " << r.pose
            << "; mean +- std over seeds\n\n";
  std::cout << std::left << std::setw(20) << "scene" << std::setw(16) << "precision" << std::setw(16) << "recall"
            << std::setw(16) << "trail mean [m]"
            << "trail max [m]\n";
  for (const std::string& s : order)
    std::cout << std::left << std::setw(20) << s << std::setw(16) << value(s, "precision") << std::setw(16)
              << value(s, "recall") << std::setw(16) << value(s, "trail.mean") << value(s, "trail.max") << "\n";
  for (const auto& [title, keys] :
       std::vector<std::pair<std::string, std::vector<std::string>>>{{"distance band [m]", kBands}, {"kind", kKinds}}) {
    std::cout << "\nprecision / recall per " << title << "\n" << std::left << std::setw(20) << "scene";
    for (const std::string& k : keys) std::cout << std::setw(30) << k;
    std::cout << "\n";
    for (const std::string& s : order) {
      std::cout << std::left << std::setw(20) << s;
      for (const std::string& k : keys) {
        const nlohmann::json& j = scenes[s];
        std::ostringstream c;
        if (j.contains(k + ".precision"))
          c << std::fixed << std::setprecision(2) << j[k + ".precision"]["mean"].get<double>() << " / "
            << j[k + ".recall"]["mean"].get<double>();
        else
          c << "-";
        std::cout << std::setw(30) << c.str();
      }
      std::cout << "\n";
    }
  }
  for (const auto& [title, key, causes] : std::vector<std::tuple<std::string, std::string, std::set<std::string>>>{
           {"false positives", "falsePositives", fpCauses}, {"misses", "misses", missCauses}}) {
    std::cout << "\n" << title << " per cause (obstacle-cycles, all seeds)\n" << std::left << std::setw(20) << "scene";
    for (const std::string& c : causes) std::cout << std::setw(14) << c;
    std::cout << "\n";
    for (const std::string& s : order) {
      std::cout << std::left << std::setw(20) << s;
      for (const std::string& c : causes) {
        const nlohmann::json& j = scenes[s][key];
        std::cout << std::setw(14) << (j.contains(c) ? static_cast<long long>(j[c].get<double>()) : 0LL);
      }
      std::cout << "\n";
    }
  }
  if (!o.out.empty())
    std::cout << "\nresults: " << (std::filesystem::path(o.out) / "results.json").string()
              << ", figures: " << (std::filesystem::path(o.out) / "figures").string() << "\n";
}

}  // namespace fovea::cli
