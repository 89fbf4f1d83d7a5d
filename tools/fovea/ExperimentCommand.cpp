// fovea experiment: the paper's experiments on the embedded simulator (docs/evaluation.md).
//   obstacle-accuracy  Table I: a single pole at 1, 2, 3 m, grid map against the sector model
//   ghosts             dynamic behaviour of the vision layer: ghost lifetime and reset time
// The experiment acts as the robot's behaviour: it writes the head and walk commands itself.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Cli.h"
#include "FieldLoader.h"
#include "RobotLoader.h"
#include "Scenario.h"
#include "SimulatedWorld.h"
#include "SimulatorPlatform.h"
#include "representations/evaluation/EvaluationMetrics.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/WalkRequest.h"

namespace fovea::cli {

namespace {

constexpr const char* kConfig = "configs/experiments/obstacle-accuracy.yaml";
/// Paper Table I, standard deviation in m, experiments 1-3 (1, 2, 3 m).
constexpr double kPaperSector[] = {0.22792, 0.2272, 0.3830};
constexpr double kPaperGrid[] = {0.0330, 0.05069, 0.19255};
/// "Walking in place": the simulator has no stepping-on-the-spot mode, so the walking engine
/// steps with a forward command that changes sign every half second (about +-2.5 mm of travel).
constexpr double kInPlaceSpeed = 0.01;  // m/s
constexpr double kInPlaceHalfPeriod = 0.5;  // s

/// Where RobotPose comes from: SelfLocator, or (when it is not installed, or asked for) the true
/// pose written by the experiment as if the platform provided it, which is how the paper maps
/// "with known poses". Printed with every result.
enum class PoseSource { localized, known };

PoseSource poseSource(const std::string& option, const Registry& registry) {
  if (option == "known") return PoseSource::known;
  if (option == "localized") {
    if (!registry.find("SelfLocator")) throw InputError("--pose localized needs the SelfLocator plugin, which is not installed");
    return PoseSource::localized;
  }
  return registry.find("SelfLocator") ? PoseSource::localized : PoseSource::known;
}

const char* poseName(PoseSource p) { return p == PoseSource::known ? "known (true pose)" : "localized (SelfLocator)"; }

/// One simulated robot and its pipeline, stepped by the experiment.
class Run {
 public:
  Run(PipelineConfig config, const Registry& registry, const Scenario& scenario, std::uint64_t seed, PoseSource pose)
      : pose_(pose) {
    const FieldDimensions field = loadField(scenario.fieldFile);
    std::vector<RobotDescription> robots;
    for (const ScenarioRobot& r : scenario.robots) robots.push_back(loadRobot(r.robotFile));
    world_ = std::make_unique<SimulatedWorld>(scenario, field, robots, seed);
    const auto cognition = world_->cognitionRobots();
    if (cognition.empty()) throw ConfigError(scenario.file.string() + ": no robot has controller 'cognition'");
    robot_ = cognition.front();
    PlatformSpec platform = simulatorPlatformSpec();
    if (pose_ == PoseSource::known) {
      config.providers.erase("RobotPose");
      platform.provides.push_back({"RobotPose", &typeOps<RobotPose>()});
    }
    pipeline_ = std::make_unique<Pipeline>(config, registry, platform);
  }

  SimulatedWorld& world() { return *world_; }
  Blackboard& blackboard() { return pipeline_->blackboard(); }
  std::size_t robot() const { return robot_; }
  double time() const { return world_->time(); }

  void cycle(const HeadJointRequest& head, const WalkRequest& walk, double dt) {
    world_->fillInputs(robot_, pipeline_->blackboard());
    if (pose_ == PoseSource::known) {
      const Pose2 truth = world_->robotPose(robot_);
      RobotPose& p = pipeline_->blackboard().get<RobotPose>();
      p.x = truth.x;
      p.y = truth.y;
      p.theta = truth.theta;
      p.covariance = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();
      p.positionEigenvalues = Eigen::Vector2d(1e-6, 1e-6);
      p.validity = 1.0;
      p.valid = true;
    }
    pipeline_->runCycle();
    world_->applyRequests(robot_, head, walk);
    world_->step(dt);
  }

 private:
  PoseSource pose_;
  std::unique_ptr<SimulatedWorld> world_;
  std::unique_ptr<Pipeline> pipeline_;
  std::size_t robot_ = 0;
};

WalkRequest walkInPlace(double time) {
  WalkRequest w;
  w.mode = WalkRequest::Mode::velocity;
  w.vx = static_cast<long long>(std::floor(time / kInPlaceHalfPeriod)) % 2 == 0 ? kInPlaceSpeed : -kInPlaceSpeed;
  return w;
}

/// Head tilt (positive down) that centres a ground point `distance` ahead of the camera.
double tiltTowards(const SimulatedWorld& world, std::size_t robot, double distance) {
  return std::atan2(world.cameraPose(robot).translation.z(), distance);
}

/// Pooled population statistics of several runs' ErrorStatistics (exact, see EvaluationMetrics.h).
struct Pool {
  double sum = 0.0;
  double sumSquares = 0.0;
  std::uint64_t count = 0;
  void add(const ErrorStatistics& s) {
    const auto n = static_cast<double>(s.count);
    sum += n * s.mean;
    sumSquares += n * (s.std * s.std + s.mean * s.mean);
    count += s.count;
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

struct AccuracyOptions {
  std::uint64_t seeds = 5;
  std::string out;
  bool json = false;
  std::vector<double> distances = {1.0, 2.0, 3.0};
  std::string mode = "image";
  std::string pose = "auto";
  double duration = 20.0;
};

void runObstacleAccuracy(const AccuracyOptions& o) {
  const PipelineConfig config = loadConfig(kConfig, pipelineSchema());
  auto registry = makeRegistry(&config);
  const PoseSource pose = poseSource(o.pose, *registry);
  const Scenario base = loadScenario(config.path("scenario"));
  if (base.obstacles.size() != 1 || base.robots.empty()) {
    throw ConfigError(base.file.string() + ": the obstacle-accuracy scenario needs exactly one obstacle and a cognition robot");
  }
  const std::string target = "obstacle" + std::to_string(loadField(base.fieldFile).obstacles.size());

  nlohmann::json experiments = nlohmann::json::array();
  // Per distance, the RobotPose error of the runs (printed beside the table, not in results.json).
  struct Rmse {
    double squares = 0.0;
    std::uint64_t cycles = 0;
    double rmse() const { return cycles ? std::sqrt(squares / static_cast<double>(cycles)) : 0.0; }
  };
  std::vector<Rmse> localization(o.distances.size());
  for (std::size_t k = 0; k < o.distances.size(); ++k) {
    const double distance = o.distances[k];
    Pool grid;
    Pool sector;
    for (std::uint64_t seed = 1; seed <= o.seeds; ++seed) {
      Scenario scenario = base;
      const Pose2 start = scenario.robots.front().start;
      scenario.obstacles.front().position = start * Eigen::Vector2d(distance, 0.0);
      PipelineConfig c = config;
      c.parameters["Evaluator"]["errorTarget"] = {YAML::Node(target), {}};
      Run run(c, *registry, scenario, seed, pose);
      HeadJointRequest head;
      head.tilt = tiltTowards(run.world(), run.robot(), distance);
      const auto cycles = static_cast<std::uint64_t>(std::lround(o.duration / config.cycleTime));
      for (std::uint64_t i = 0; i < cycles; ++i) run.cycle(head, walkInPlace(run.time()), config.cycleTime);
      const EvaluationMetrics& metrics = run.blackboard().get<EvaluationMetrics>();
      const auto& models = metrics.obstacleErrors.models;
      localization[k].squares += metrics.localization.positionRmse * metrics.localization.positionRmse * static_cast<double>(metrics.cycles);
      localization[k].cycles += metrics.cycles;
      if (auto it = models.find("grid"); it != models.end()) grid.add(it->second);
      if (auto it = models.find("sector"); it != models.end()) sector.add(it->second);
    }
    experiments.push_back({{"distance", distance}, {"grid", grid.json()}, {"sector", sector.json()}});
  }
  const nlohmann::json results = {{"mode", o.mode}, {"seeds", o.seeds}, {"experiments", experiments}};

  if (o.json) {
    std::cout << results.dump(2) << "\n";
  } else {
    std::cout << "Table I: obstacle position error, single pole ahead, sampled every 500 ms; mode " << o.mode << ", pose "
              << poseName(pose) << ", " << o.seeds << " seed(s) x " << o.duration << " s per distance\n";
    std::cout << std::left << std::setw(10) << "distance" << std::setw(8) << "model" << std::right << std::setw(12)
              << "std [mm]" << std::setw(12) << "mean [mm]" << std::setw(8) << "count" << std::setw(16) << "paper std [mm]"
              << std::setw(16) << "pose RMSE [mm]" << "\n";
    for (std::size_t k = 0; k < experiments.size(); ++k) {
      const auto& e = experiments[k];
      for (const char* model : {"sector", "grid"}) {
        const auto& s = e[model];
        // The paper's experiments 1-3 stand at 1, 2 and 3 m.
        const double distance = e["distance"].get<double>();
        const bool paper = distance == 1.0 || distance == 2.0 || distance == 3.0;
        const auto index = paper ? static_cast<std::size_t>(distance) - 1 : 0;
        const double paperStd = std::string(model) == "grid" ? kPaperGrid[index] : kPaperSector[index];
        std::ostringstream d;
        d << e["distance"].get<double>() << " m";
        std::cout << std::left << std::setw(10) << d.str() << std::setw(8) << model << std::right << std::setw(12)
                  << millimetres(s["std"]) << std::setw(12) << millimetres(s["mean"]) << std::setw(8)
                  << s["count"].get<std::uint64_t>() << std::setw(16) << (paper ? millimetres(paperStd) : std::string("-"))
                  << std::setw(16) << millimetres(localization[k].rmse()) << "\n";
      }
    }
  }
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    const auto file = std::filesystem::path(o.out) / "results.json";
    std::ofstream(file) << results.dump(2) << "\n";
    if (!o.json) std::cout << "results: " << file.string() << "\n";
  }
}

// ---- ghosts -------------------------------------------------------------------------------------

/// The vision layer's dynamic behaviour for one update-rule variant.
struct GhostFigures {
  std::uint64_t ghostCells = 0;     ///< cells occupied after the obstacle left them, while in view
  double ghostMean = 0.0;           ///< s, mean time they stayed occupied after it left
  double ghostMax = 0.0;            ///< s
  std::uint64_t stillOccupied = 0;  ///< of those, cells still occupied when the view turned away
  std::uint64_t knownCells = 0;     ///< cells known when the view turned away
  double resetMean = 0.0;           ///< s from the last observation to unknown
  double resetMax = 0.0;            ///< s
  std::uint64_t neverReset = 0;     ///< known cells still known at the end
};

constexpr double kGhostMargin = 0.15;     // m beyond the obstacle's radius that still counts as the obstacle
constexpr double kOccupied = 0.7;         // p above which a cell is occupied (ObstacleMapFusion's default threshold)
constexpr double kCrossDistance = 1.5;    // m ahead of the robot
constexpr double kCrossSpeed = 0.2;       // m/s
constexpr double kInViewPhase = 22.0;     // s: the pole crosses the view and stops outside it
constexpr double kAwayPhase = 10.0;       // s looking away
constexpr double kAwayPan = -2.0;         // rad: to the right, away from where the pole stopped

GhostFigures measureGhosts(const PipelineConfig& config, const Registry& registry, const Scenario& scenario,
                           PoseSource pose, std::uint64_t seed) {
  Run run(config, registry, scenario, seed, pose);
  HeadJointRequest head;
  head.tilt = tiltTowards(run.world(), run.robot(), kCrossDistance);
  const double dt = config.cycleTime;
  struct CellState {
    double lastCovered = -1.0;  ///< s, last time the pole stood on the cell; < 0: never
    double ghostFrom = -1.0;    ///< s, the pole left while the cell stayed occupied; < 0: no open ghost
    double knownAt = -1.0;      ///< s, last observation when the view turned away; < 0: not known then
  };
  std::vector<CellState> cells;
  GhostFigures f;
  double ghostSum = 0.0;
  double resetSum = 0.0;
  std::uint64_t resets = 0;
  bool away = false;
  while (run.time() < kInViewPhase + kAwayPhase) {
    const double now = run.time();
    if (!away && now >= kInViewPhase) {
      away = true;
      head.pan = kAwayPan;
      const OccupancyLayer& layer = run.blackboard().get<OccupancyLayer>("VisionObstacleLayer");
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].ghostFrom >= 0.0) {
          ++f.stillOccupied;
          const double lifetime = now - cells[i].ghostFrom;
          ghostSum += lifetime;
          f.ghostMax = std::max(f.ghostMax, lifetime);
        }
        if (layer.known(i, now)) {
          cells[i].knownAt = layer.cells[i].lastObserved;
          ++f.knownCells;
        }
      }
    }
    run.cycle(head, WalkRequest{}, dt);
    const double t = run.time() - dt;  // the time the pipeline just ran at
    const OccupancyLayer& layer = run.blackboard().get<OccupancyLayer>("VisionObstacleLayer");
    if (cells.size() != layer.cells.size()) cells.assign(layer.cells.size(), CellState{});
    const GroundTruthObject& pole = run.world().groundTruth(run.robot()).obstacles.back();
    const double reach = pole.radius + kGhostMargin;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      CellState& c = cells[i];
      if (away) {
        if (c.knownAt >= 0.0 && !layer.known(i, t)) {
          const double age = t - layer.cells[i].lastObserved;  // a glance while turning away renews a cell
          resetSum += age;
          f.resetMax = std::max(f.resetMax, age);
          ++resets;
          c.knownAt = -1.0;
        }
        continue;
      }
      const Eigen::Vector2d centre = layer.geometry.centreOf(layer.geometry.cellAt(i));
      const bool occupied = layer.known(i, t) && layer.probability(i, t) > kOccupied;
      if ((centre - pole.position).norm() <= reach) {
        c.lastCovered = t;
        c.ghostFrom = -1.0;
        continue;
      }
      // A ghost only counts while in view: the cell was observed after the pole left it.
      const bool seenSince = c.lastCovered >= 0.0 && layer.cells[i].lastObserved > c.lastCovered + 0.5 * dt;
      if (c.ghostFrom < 0.0 && occupied && seenSince) {
        c.ghostFrom = c.lastCovered;
        ++f.ghostCells;
      } else if (c.ghostFrom >= 0.0 && !occupied) {
        const double lifetime = t - c.ghostFrom;
        ghostSum += lifetime;
        f.ghostMax = std::max(f.ghostMax, lifetime);
        c.ghostFrom = -1.0;
        c.lastCovered = -1.0;
      }
    }
  }
  for (const CellState& c : cells)
    if (c.knownAt >= 0.0) ++f.neverReset;
  f.ghostMean = f.ghostCells ? ghostSum / static_cast<double>(f.ghostCells) : 0.0;
  f.resetMean = resets ? resetSum / static_cast<double>(resets) : 0.0;
  return f;
}

struct GhostOptions {
  std::uint64_t seed = 1;
  std::string out;
  bool json = false;
  std::string pose = "auto";
};

void runGhosts(const GhostOptions& o) {
  const PipelineConfig config = loadConfig(kConfig, pipelineSchema());
  auto registry = makeRegistry(&config);
  const PoseSource pose = poseSource(o.pose, *registry);
  Scenario scenario = loadScenario(config.path("scenario"));
  if (scenario.obstacles.size() != 1 || scenario.robots.empty()) {
    throw ConfigError(scenario.file.string() + ": the ghosts experiment needs exactly one obstacle and a cognition robot");
  }
  // The pole walks across the view 1.5 m ahead, from the right to the left, and stops outside it.
  const Pose2 start = scenario.robots.front().start;
  ScenarioObstacle& pole = scenario.obstacles.front();
  pole.position = start * Eigen::Vector2d(kCrossDistance, -1.6);
  pole.waypoints = {Waypoint{start * Eigen::Vector2d(kCrossDistance, 1.7), std::nullopt, kCrossSpeed}};

  struct Variant {
    std::string name;
    std::string rule;
    double timeout;
  };
  const std::vector<Variant> variants = {{"counting", "counting", 4.0},
                                         {"octomap", "octomap", 0.0},
                                         {"octomap+decay", "octomap", 4.0}};
  nlohmann::json results = {{"seed", o.seed}, {"variants", nlohmann::json::object()}};
  for (const Variant& v : variants) {
    PipelineConfig c = config;
    c.parameters["VisionObstacleMapper"]["updateRule"] = {YAML::Node(v.rule), {}};
    c.parameters["VisionObstacleMapper"]["reliabilityTimeout"] = {YAML::Node(v.timeout), {}};
    const GhostFigures f = measureGhosts(c, *registry, scenario, pose, o.seed);
    results["variants"][v.name] = {{"updateRule", v.rule},
                                   {"reliabilityTimeout", v.timeout},
                                   {"ghostCells", f.ghostCells},
                                   {"ghostLifetime", {{"mean", f.ghostMean}, {"max", f.ghostMax}}},
                                   {"stillOccupied", f.stillOccupied},
                                   {"knownCells", f.knownCells},
                                   {"resetTime", {{"mean", f.resetMean}, {"max", f.resetMax}}},
                                   {"neverReset", f.neverReset}};
  }
  if (o.json) {
    std::cout << results.dump(2) << "\n";
  } else {
    std::cout << "Vision layer dynamics: a pole crossing the view 1.5 m ahead at 0.2 m/s, then the head turned away for "
              << kAwayPhase << " s; pose " << poseName(pose) << ", seed " << o.seed << "\n";
    std::cout << std::left << std::setw(16) << "variant" << std::right << std::setw(8) << "ghosts" << std::setw(12)
              << "mean [s]" << std::setw(10) << "max [s]" << std::setw(8) << "stuck" << std::setw(8) << "known" << std::setw(16)
              << "reset mean [s]" << std::setw(12) << "reset max" << std::setw(8) << "never" << "\n";
    for (const Variant& v : variants) {
      const auto& r = results["variants"][v.name];
      std::cout << std::left << std::setw(16) << v.name << std::right << std::fixed << std::setprecision(2) << std::setw(8)
                << r["ghostCells"].get<std::uint64_t>() << std::setw(12) << r["ghostLifetime"]["mean"].get<double>()
                << std::setw(10) << r["ghostLifetime"]["max"].get<double>() << std::setw(8)
                << r["stillOccupied"].get<std::uint64_t>() << std::setw(8) << r["knownCells"].get<std::uint64_t>()
                << std::setw(16) << r["resetTime"]["mean"].get<double>() << std::setw(12) << r["resetTime"]["max"].get<double>()
                << std::setw(8) << r["neverReset"].get<std::uint64_t>() << "\n";
    }
    std::cout << "ghosts: cells occupied (p > 0.7) after the pole left them while they were seen again; mean/max: how long\n"
                 "they stayed occupied (cells still occupied when the head turned away count with the time until then);\n"
                 "stuck: those still occupied then. reset: time from a known cell's last observation to unknown; never:\n"
                 "cells still known at the end.\n";
  }
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    std::ofstream(std::filesystem::path(o.out) / "ghosts.json") << results.dump(2) << "\n";
  }
}

}  // namespace

CLI::App* experimentCommand(CLI::App& app) {
  const auto existing = app.get_subcommands([](CLI::App* s) { return s->get_name() == "experiment"; });
  if (!existing.empty()) return existing.front();
  auto* cmd = app.add_subcommand("experiment", "Run one of the paper's experiments on the simulator (docs/evaluation.md)");
  cmd->require_subcommand(1);
  return cmd;
}

void addExperimentCommand(CLI::App& app) {
  CLI::App* experiment = experimentCommand(app);

  auto a = std::make_shared<AccuracyOptions>();
  auto* accuracy = experiment->add_subcommand(
      "obstacle-accuracy", "Table I: obstacle position error of the grid map and the sector model, single pole at several distances");
  accuracy->add_option("--seeds", a->seeds, "runs per distance, seeds 1..N")->capture_default_str()->check(CLI::PositiveNumber);
  accuracy->add_option("--out", a->out, "directory for results.json");
  accuracy->add_flag("--json", a->json, "print results.json instead of the table");
  accuracy->add_option("--distances", a->distances, "pole distances ahead of the robot, m")->delimiter(',')->capture_default_str();
  accuracy->add_option("--mode", a->mode, "image: the real pipeline on rendered images (the only mode)")
      ->capture_default_str()
      ->check(CLI::IsMember({"image"}));
  accuracy->add_option("--pose", a->pose, "RobotPose from SelfLocator (localized), the true pose (known), or auto: localized if installed")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "localized", "known"}));
  accuracy->add_option("--duration", a->duration, "simulated seconds per run")->capture_default_str()->check(CLI::PositiveNumber);
  accuracy->callback([a] { runObstacleAccuracy(*a); });

  auto g = std::make_shared<GhostOptions>();
  auto* ghosts = experiment->add_subcommand(
      "ghosts", "Ghost lifetime and reset time of the vision layer: counting model beside the OctoMap update rule");
  ghosts->add_option("--seed", g->seed, "random seed of the simulation")->capture_default_str();
  ghosts->add_option("--out", g->out, "directory for ghosts.json");
  ghosts->add_flag("--json", g->json, "print the figures as JSON instead of the table");
  ghosts->add_option("--pose", g->pose, "as for obstacle-accuracy")->capture_default_str()->check(CLI::IsMember({"auto", "localized", "known"}));
  ghosts->callback([g] { runGhosts(*g); });
}

}  // namespace fovea::cli
