#include "SimulationRun.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <sstream>

#include "FieldLoader.h"
#include "RobotLoader.h"
#include "SimulatorPlatform.h"
#include "representations/behavior/KickRequest.h"
#include "representations/behavior/RobotRole.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/WalkRequest.h"

namespace fovea::cli {

namespace {

/// A UDP port no socket of this host uses now at any address (the kernel's pick for port 0 on
/// the wildcard address), or 0 if none. A probe on 127.0.0.1 alone could return a port that
/// another run's robots hold on 127.255.255.255, and the two runs would hear each other.
int freeUdpPort() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return 0;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  socklen_t length = sizeof a;
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &length) == 0) {
    port = ntohs(a.sin_port);
  }
  ::close(fd);
  return port;
}

/// All robots of one simulation share one host. Unless the configuration sets TeamCommunication's
/// port, this run's robots get a port of their own, so that simulations running side by side
/// (ctest -j, two terminals) never hear each other's team messages.
void separateTeamTraffic(PipelineConfig& config) {
  bool used = false;
  for (const auto& provider : config.providers)
    used |= provider.second.node.IsScalar() && provider.second.node.as<std::string>() == "TeamCommunication";
  const auto parameters = config.parameters.find("TeamCommunication");
  if (!used || (parameters != config.parameters.end() && parameters->second.count("port"))) return;
  if (const int port = freeUdpPort()) config.parameters["TeamCommunication"]["port"] = {YAML::Node(port), {}};
}

bool uses(const PipelineConfig& config, const std::string& module) {
  for (const auto& provider : config.providers)
    if (provider.second.node.IsScalar() && provider.second.node.as<std::string>() == module) return true;
  return false;
}

/// The same for the GameController: unless the configuration sets GameControllerReceiver's ports,
/// this run's GameController and robots get free ones, the broadcast address being loopback's.
std::pair<int, int> gameControllerPorts(PipelineConfig& config) {
  auto& parameters = config.parameters["GameControllerReceiver"];
  auto port = [&](const char* name) {
    if (const auto it = parameters.find(name); it != parameters.end()) return it->second.node.as<int>();
    const int free = freeUdpPort();
    if (uses(config, "GameControllerReceiver")) parameters[name] = {YAML::Node(free), {}};
    return free;
  };
  const int data = port("port");
  const int answer = port("returnPort");
  if (parameters.empty()) config.parameters.erase("GameControllerReceiver");
  return {data, answer};
}

}  // namespace

std::filesystem::path scenarioOf(const PipelineConfig& config, const std::filesystem::path& override) {
  if (!override.empty()) return override;
  return config.has("scenario") ? config.path("scenario") : std::filesystem::path();
}

SimulationRun::SimulationRun(const PipelineConfig& config, const Registry& registry, std::uint64_t seed,
                             const std::filesystem::path& scenario, const std::filesystem::path& field)
    : cycleTime_(config.cycleTime) {
  const std::filesystem::path scenarioFile = scenarioOf(config, scenario);
  if (scenarioFile.empty()) throw ConfigError(config.file.string() + ": no 'scenario' to simulate");
  const std::filesystem::path fieldFile =
      !field.empty() ? field : (config.has("field") ? config.path("field") : std::filesystem::path());
  world_ = SimulatedWorld::fromFiles(scenarioFile, seed, fieldFile);
  build(config, registry);
}

SimulationRun::SimulationRun(const PipelineConfig& config, const Registry& registry, std::uint64_t seed,
                             const Scenario& scenario)
    : cycleTime_(config.cycleTime) {
  const FieldDimensions field = loadField(config.has("field") ? config.path("field") : scenario.fieldFile);
  std::vector<RobotDescription> robots;
  std::vector<RobotErrors> errors;
  for (const ScenarioRobot& r : scenario.robots) {
    robots.push_back(loadRobot(r.robotFile));
    errors.push_back(loadRobotErrors(r.robotFile));
  }
  world_ = std::make_unique<SimulatedWorld>(scenario, field, robots, seed, errors);
  build(config, registry);
}

void SimulationRun::build(const PipelineConfig& config, const Registry& registry) {
  robots_ = world_->cognitionRobots();
  if (robots_.empty()) throw ConfigError(world_->scenario().file.string() + ": no robot has controller 'cognition'");
  const PlatformSpec platform = simulatorPlatformSpec();
  PipelineConfig shared = config;
  separateTeamTraffic(shared);
  if (world_->scenario().gameController.enabled) {
    const auto [port, returnPort] = gameControllerPorts(shared);
    gameController_ = std::make_unique<GameControllerBroadcaster>(world_->scenario().gameController, "127.255.255.255",
                                                                  port, returnPort);
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    // The robot's own parameters from the scenario win over the configuration's; the pipeline
    // checks them like any other (unknown module or parameter, type, range).
    PipelineConfig own = shared;
    const ScenarioRobot& setup = world_->robotSetup(robots_[i]);
    const std::string file = world_->scenario().file.string();
    for (const auto& module : setup.parameters) {
      const std::string name = module.first.as<std::string>();
      if (!module.second.IsMap())
        throw ConfigError(locationOf(module.second, file), "parameters of '" + name + "' must be a map");
      own.parameterModules[name] = locationOf(module.first, file);
      for (const auto& p : module.second)
        own.parameters[name][p.first.as<std::string>()] = Located{p.second, locationOf(p.first, file)};
    }
    pipelines_.push_back(std::make_unique<Pipeline>(own, registry, platform));
  }
}

void SimulationRun::runCycle() {
  if (gameController_) {
    gameController_->update(world_->time());
    // The referee puts the ball on the centre mark for the kick-off after a goal.
    if (gameController_->takeBallPlacement()) world_->setBall(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Pipeline& p = *pipelines_[i];
    world_->fillInputs(robots_[i], p.blackboard());
    p.runCycle();
    world_->applyRequests(robots_[i], p.blackboard().get<HeadJointRequest>(), p.blackboard().get<WalkRequest>());
    if (p.blackboard().find(RepresentationTraits<KickRequest>::name))
      world_->applyKick(robots_[i], p.blackboard().get<KickRequest>());
  }
  world_->step(cycleTime_);
  const auto& goals = world_->goals();
  for (; goalsSeen_ < goals.size(); ++goalsSeen_) {
    if (gameController_) gameController_->goal(goals[goalsSeen_].opponentGoal, goals[goalsSeen_].time);
  }
  if (gameController_ &&
      world_->cycle() % static_cast<std::uint64_t>(std::max(1.0, std::round(1.0 / cycleTime_))) == 1) {
    static const char* kStates[] = {"initial", "ready", "set", "playing", "finished"};
    if (timeline_.empty()) {
      std::string header = "time,state,goals,goalsAgainst";
      for (std::size_t i = 0; i < robots_.size(); ++i) header += "," + robotName(i);
      timeline_.push_back(header);
    }
    std::ostringstream line;
    line << world_->time() << ',' << kStates[gameController_->state()] << ',' << gameController_->ownScore() << ','
         << gameController_->opponentScore();
    for (auto& p : pipelines_) {
      const bool has = p->blackboard().find(RepresentationTraits<RobotRole>::name) != nullptr;
      line << ',' << (has ? roleName(p->blackboard().get<RobotRole>().role) : "-");
    }
    timeline_.push_back(line.str());
  }
}

}  // namespace fovea::cli
