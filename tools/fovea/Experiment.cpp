#include "Experiment.h"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <cmath>
#include <sstream>

#include "fovea/Text.h"

namespace fovea::cli {

namespace fs = std::filesystem;

namespace {

std::string fixed(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// map[key] as a string; missing (without a fallback) or not a scalar is a located error.
std::string text(const YAML::Node& map, const std::string& key, const std::string& file,
                 const std::string* fallback = nullptr) {
  const YAML::Node n = map[key];
  if (!n) {
    if (fallback) return *fallback;
    throw ConfigError(locationOf(map, file), "missing key '" + key + "'");
  }
  if (!n.IsScalar()) throw ConfigError(locationOf(n, file), "'" + key + "' must be a string");
  return n.Scalar();
}

const std::vector<std::string> kReports = {"obstacle-accuracy", "ghosts",    "gaze-coverage", "timing",
                                           "map-quality",       "navigation"};

void checkKeys(const YAML::Node& map, const std::string& file, const std::vector<std::string>& known,
               const std::string& what) {
  if (!map.IsMap()) throw ConfigError(locationOf(map, file), what + " must be a map");
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw ConfigError(locationOf(kv.first, file), "unknown key '" + key + "' in " + what + didYouMean(key, known));
    }
  }
}

double number(const YAML::Node& n, const std::string& file, const std::string& what, double min, double max) {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v) || v < min || v > max) {
    throw ConfigError(locationOf(n, file),
                      "'" + what + "' must be a number in [" + fixed(min) + ", " + fixed(max) + "]");
  }
  return v;
}

Eigen::Vector2d vector2(const YAML::Node& n, const std::string& file, const std::string& what) {
  if (!n.IsSequence() || n.size() != 2)
    throw ConfigError(locationOf(n, file), "'" + what + "' must be a list [x, y] in m");
  return {number(n[0], file, what, -100.0, 100.0), number(n[1], file, what, -100.0, 100.0)};
}

ScenarioPoint point(const YAML::Node& map, const std::string& file, const std::string& what) {
  const bool ahead = static_cast<bool>(map["ahead"]);
  if (ahead == static_cast<bool>(map["position"])) {
    throw ConfigError(locationOf(map, file),
                      what + " needs exactly one of 'position' (field frame) and 'ahead' (robot frame)");
  }
  return {vector2(ahead ? map["ahead"] : map["position"], file, ahead ? "ahead" : "position"), ahead};
}

std::vector<ObstacleEdit> obstacleEdits(const YAML::Node& scenario, const std::string& file) {
  checkKeys(scenario, file, {"file", "obstacles", "lighting"}, "a variant's 'scenario'");
  std::vector<ObstacleEdit> edits;
  const YAML::Node list = scenario["obstacles"];
  if (!list) return edits;
  if (!list.IsSequence())
    throw ConfigError(locationOf(list, file), "'obstacles' must be a list, one edit per scenario obstacle");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    checkKeys(e, file, {"position", "ahead", "waypoints"}, "an obstacle edit");
    ObstacleEdit edit;
    edit.index = i;
    if (e["position"] || e["ahead"]) edit.position = point(e, file, "an obstacle edit");
    if (const YAML::Node w = e["waypoints"]) {
      if (!w.IsSequence()) throw ConfigError(locationOf(w, file), "'waypoints' must be a list");
      edit.waypoints.emplace();
      for (const auto& p : w) {
        checkKeys(p, file, {"position", "ahead", "speed"}, "a waypoint");
        if (!p["speed"]) throw ConfigError(locationOf(p, file), "a waypoint needs 'speed' (m/s)");
        edit.waypoints->push_back({point(p, file, "a waypoint"), number(p["speed"], file, "speed", 0.0, 10.0)});
      }
    }
    edits.push_back(edit);
  }
  return edits;
}

void overlay(const YAML::Node& providers, const YAML::Node& parameters, const std::string& file,
             std::map<std::string, Located>& toProviders,
             std::map<std::string, std::map<std::string, Located>>& toParameters) {
  if (providers) {
    if (!providers.IsMap()) throw ConfigError(locationOf(providers, file), "'providers' must be a map");
    for (const auto& kv : providers) {
      if (!kv.second.IsScalar())
        throw ConfigError(locationOf(kv.second, file),
                          "provider of '" + kv.first.as<std::string>() + "' must be a module name or 'off'");
      toProviders[kv.first.as<std::string>()] = {kv.second, locationOf(kv.second, file)};
    }
  }
  if (parameters) {
    if (!parameters.IsMap()) throw ConfigError(locationOf(parameters, file), "'parameters' must be a map");
    for (const auto& module : parameters) {
      const std::string name = module.first.as<std::string>();
      if (!module.second.IsMap())
        throw ConfigError(locationOf(module.second, file), "parameters of '" + name + "' must be a map");
      for (const auto& p : module.second)
        toParameters[name][p.first.as<std::string>()] = {p.second, locationOf(p.first, file)};
    }
  }
}

}  // namespace

const std::vector<std::string>& knownMetrics() {
  static const std::vector<std::string> names = {"cycles",
                                                 "ballValidity",
                                                 "ballValidityRaw",
                                                 "fieldObserved",
                                                 "frontObserved",
                                                 "frontObservable",
                                                 "localization.positionRmse",
                                                 "localization.headingRmse",
                                                 "localization.lostShare",
                                                 "map.precision",
                                                 "map.recall",
                                                 "map.positionError",
                                                 "map.trail.mean",
                                                 "map.trail.max",
                                                 "obstacleErrors.grid.std",
                                                 "obstacleErrors.grid.mean",
                                                 "obstacleErrors.sector.std",
                                                 "obstacleErrors.sector.mean",
                                                 "ghosts",
                                                 "moduleTimes",
                                                 "navigation.collisions",
                                                 "navigation.collisionSeconds",
                                                 "navigation.timeToBall",
                                                 "navigation.pathLengthRatio",
                                                 "navigation.pathObserved"};
  return names;
}

Experiment loadExperiment(const fs::path& path) {
  const std::string file = path.string();
  const YAML::Node root = loadYamlFile(path);
  checkKeys(root, file, {"description", "report", "pipeline", "seeds", "duration", "metrics", "variants"},
            "an experiment file");
  Experiment e;
  e.file = path;
  e.name = path.stem().string();
  const std::string none;
  e.description = text(root, "description", file, &none);
  e.report = text(root, "report", file);
  if (std::find(kReports.begin(), kReports.end(), e.report) == kReports.end()) {
    throw ConfigError(locationOf(root["report"], file),
                      "unknown report '" + e.report + "'" + didYouMean(e.report, kReports));
  }
  const std::string pipeline = text(root, "pipeline", file);
  e.pipeline =
      (fs::path(pipeline).is_relative() ? path.parent_path() / pipeline : fs::path(pipeline)).lexically_normal();
  e.seeds = root["seeds"] ? static_cast<std::uint64_t>(number(root["seeds"], file, "seeds", 1, 1000)) : 1;
  if (root["seeds"] && root["seeds"].as<double>() != std::floor(root["seeds"].as<double>())) {
    throw ConfigError(locationOf(root["seeds"], file), "'seeds' must be a whole number");
  }
  if (!root["duration"]) throw ConfigError(locationOf(root, file), "missing key 'duration'");
  e.duration = number(root["duration"], file, "duration", 0.001, 36000.0);
  if (const YAML::Node metrics = root["metrics"]) {
    if (!metrics.IsSequence()) throw ConfigError(locationOf(metrics, file), "'metrics' must be a list of metric names");
    for (const auto& m : metrics) {
      const std::string name = m.as<std::string>();
      if (std::find(knownMetrics().begin(), knownMetrics().end(), name) == knownMetrics().end()) {
        throw ConfigError(locationOf(m, file), "unknown metric '" + name + "'" + didYouMean(name, knownMetrics()));
      }
      e.metrics.push_back(name);
    }
  }
  const YAML::Node variants = root["variants"];
  if (!variants || !variants.IsSequence() || variants.size() == 0) {
    throw ConfigError(locationOf(variants ? variants : root, file), "'variants' must be a non-empty list");
  }
  for (const auto& v : variants) {
    checkKeys(v, file, {"name", "label", "providers", "parameters", "scenario", "reference"}, "a variant");
    ExperimentVariant variant;
    variant.name = text(v, "name", file);
    variant.where = locationOf(v, file);
    for (const auto& other : e.variants)
      if (other.name == variant.name)
        throw ConfigError(locationOf(v["name"], file), "variant '" + variant.name + "' is named twice");
    overlay(v["providers"], v["parameters"], file, variant.providers, variant.parameters);
    if (v["scenario"]) {
      variant.obstacles = obstacleEdits(v["scenario"], file);
      const auto relative = [&](const char* key) {
        const fs::path p = text(v["scenario"], key, file);
        return (p.is_relative() ? path.parent_path() / p : p).lexically_normal();
      };
      if (v["scenario"]["file"]) variant.scenarioFile = relative("file");
      if (v["scenario"]["lighting"]) variant.lightingFile = relative("lighting");
    }
    if (const YAML::Node label = v["label"]) {
      if (!label.IsMap()) throw ConfigError(locationOf(label, file), "'label' must be a map");
      variant.label = label;
    }
    if (const YAML::Node reference = v["reference"]) {
      if (!reference.IsMap())
        throw ConfigError(locationOf(reference, file), "'reference' must be a map of metric to value");
      for (const auto& kv : reference) {
        const std::string name = kv.first.as<std::string>();
        if (std::find(e.metrics.begin(), e.metrics.end(), name) == e.metrics.end()) {
          throw ConfigError(locationOf(kv.first, file),
                            "reference for '" + name + "', which is not in 'metrics'" + didYouMean(name, e.metrics));
        }
        variant.reference[name] = number(kv.second, file, name, -1e9, 1e9);
      }
    }
    e.variants.push_back(std::move(variant));
  }
  return e;
}

PipelineConfig variantConfig(const PipelineConfig& base, const ExperimentVariant& variant) {
  PipelineConfig c = base;
  for (const auto& [representation, provider] : variant.providers) c.providers[representation] = provider;
  for (const auto& [module, values] : variant.parameters) {
    c.parameterModules[module] = variant.where;
    // Located's assignment rebinds the node; it does not rewrite the base's (Config.h).
    for (const auto& [name, value] : values) c.parameters[module][name] = value;
  }
  return c;
}

Scenario variantScenario(const Scenario& base, const ExperimentVariant& variant) {
  Scenario s = variant.scenarioFile.empty() ? base : loadScenario(variant.scenarioFile);
  if (!variant.lightingFile.empty()) {
    // The same scene lit as another scenario's hall, so that a scene is not copied to be lit.
    s.lighting = loadScenario(variant.lightingFile).lighting;
    if (!s.lighting) {
      throw ConfigError(variant.where, "variant '" + variant.name + "': " + variant.lightingFile.string() +
                                           " has no 'lighting' to light the scene with");
    }
  }
  if (variant.obstacles.empty()) return s;
  const auto robot = std::find_if(s.robots.begin(), s.robots.end(),
                                  [](const ScenarioRobot& r) { return r.controller == Controller::cognition; });
  const Pose2 start = robot != s.robots.end() ? robot->start : Pose2();
  auto place = [&](const ScenarioPoint& p) { return p.ahead ? Eigen::Vector2d(start * p.value) : p.value; };
  for (const ObstacleEdit& edit : variant.obstacles) {
    if (edit.index >= s.obstacles.size()) {
      throw ConfigError(variant.where, "variant '" + variant.name + "' edits obstacle " +
                                           std::to_string(edit.index + 1) + ", but " + s.file.string() + " has " +
                                           std::to_string(s.obstacles.size()));
    }
    ScenarioObstacle& o = s.obstacles[edit.index];
    if (edit.position) o.position = place(*edit.position);
    if (edit.waypoints) {
      o.waypoints.clear();
      for (const auto& [p, speed] : *edit.waypoints) o.waypoints.push_back(Waypoint{place(p), std::nullopt, speed});
    }
  }
  return s;
}

std::vector<fs::path> experimentDirectories() {
  std::vector<fs::path> dirs;
  std::error_code ec;
  const fs::path program = boost::dll::program_location(ec).string();
  if (ec) return dirs;
  const fs::path prefix = program.parent_path().parent_path();
  dirs.push_back(prefix / "share" / "fovea" / "configs" / "experiments");
#ifdef FOVEA_BUILD_DIR
  // Only a fovea that runs from its own build tree reads the source tree's configs.
  if (fs::equivalent(prefix, FOVEA_BUILD_DIR, ec))
    dirs.push_back(fs::path(FOVEA_SOURCE_DIR) / "configs" / "experiments");
#endif
  return dirs;
}

fs::path findExperiment(const std::string& nameOrFile) {
  const fs::path given(nameOrFile);
  std::error_code ec;
  if (given.has_extension() || given.has_parent_path()) {
    if (!fs::is_regular_file(given, ec)) throw ConfigError(nameOrFile + ": no such experiment file");
    return given;
  }
  std::vector<std::string> names;
  for (const fs::path& dir : experimentDirectories()) {
    const fs::path candidate = dir / (nameOrFile + ".yaml");
    if (fs::is_regular_file(candidate, ec)) return candidate;
    if (fs::is_directory(dir, ec))
      for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  throw ConfigError("no experiment '" + nameOrFile + "'" + didYouMean(nameOrFile, names) +
                    " (fovea experiment list shows them)");
}

fs::path pipelineFile(const std::string& fileOrExperiment) {
  const fs::path given(fileOrExperiment);
  std::error_code ec;
  if (fs::exists(given, ec) || given.has_extension() || given.has_parent_path()) return given;
  return loadExperiment(findExperiment(fileOrExperiment)).pipeline;
}

}  // namespace fovea::cli
