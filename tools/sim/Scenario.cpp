#include "Scenario.h"

#include <algorithm>
#include <set>

#include "fovea/YamlMap.h"

namespace fovea {

namespace {

std::filesystem::path resolveFile(const YamlMap& r, const std::string& key, const std::filesystem::path& scenario) {
  std::filesystem::path p = r.text(key);
  if (p.is_relative()) p = scenario.parent_path() / p;
  p = p.lexically_normal();
  // Only whether it is there: loading it says precisely what is wrong with something that is.
  std::error_code ec;
  if (!std::filesystem::exists(p, ec)) {
    throw ConfigError(r.where(key), "'" + r.keyPath(key) + "': no such file " + p.string() +
                                        " (paths are relative to the scenario file)");
  }
  return p;
}

std::vector<Waypoint> readWaypoints(const YamlMap& r) {
  std::vector<Waypoint> points;
  for (const auto& w : r.list("waypoints", {"position", "theta", "speed"})) {
    Waypoint p;
    p.position = w.vector2("position", Range::any("m"));
    if (w.has("theta")) p.theta = w.number("theta", {-7.0, 7.0, false, "rad"});
    p.speed = w.number("speed", Range::positive("m/s", 5.0));
    points.push_back(p);
  }
  return points;
}

ScenarioGameController readGameController(const YamlMap& r) {
  ScenarioGameController gc;
  if (!r.has("gameController")) return gc;
  const YamlMap m =
      r.map("gameController", {"version", "teams", "playersPerTeam", "readyAfterGoal", "setDuration", "events"});
  gc.enabled = true;
  gc.version = m.has("version") ? m.integer("version", 0, 255) : gc.version;
  if (gc.version != 12 && gc.version != 19) {
    throw ConfigError(m.where("version"),
                      "'gameController.version' must be 19 or 12, not " + std::to_string(gc.version));
  }
  if (m.has("teams")) {
    const Eigen::Vector2d teams = m.vector2("teams", {0.0, 254.0, false, "(team numbers: own, opponent)"});
    gc.ownTeam = static_cast<int>(teams.x());
    gc.opponentTeam = static_cast<int>(teams.y());
    if (teams.x() != gc.ownTeam || teams.y() != gc.opponentTeam)
      throw ConfigError(m.where("teams"), "'gameController.teams' must be whole team numbers");
    if (gc.ownTeam == gc.opponentTeam)
      throw ConfigError(m.where("teams"), "'gameController.teams' must be two different team numbers");
  }
  gc.playersPerTeam =
      m.has("playersPerTeam") ? m.integer("playersPerTeam", 1, gc.version == 12 ? 11 : 20) : gc.playersPerTeam;
  gc.readyAfterGoal = m.number("readyAfterGoal", Range::positive("s", 120.0), gc.readyAfterGoal);
  gc.setDuration = m.number("setDuration", Range::positive("s", 120.0), gc.setDuration);
  const int maxPlayer = gc.version == 12 ? 11 : 20;
  for (const auto& e : m.list("events", {"time", "state", "kickOff", "penalties"})) {
    GameControllerEvent event;
    event.time = e.number("time", Range::nonNegative("s"));
    if (!gc.events.empty() && event.time < gc.events.back().time) {
      throw ConfigError(e.where("time"), "gameController events must be in time order");
    }
    const std::string state = e.choice("state", {"initial", "ready", "set", "playing", "finished"});
    static const std::vector<std::string> kStates = {"initial", "ready", "set", "playing", "finished"};
    event.state = static_cast<int>(std::find(kStates.begin(), kStates.end(), state) - kStates.begin());
    if (e.has("kickOff")) {
      event.kickOff = e.choice("kickOff", {"own", "opponent", "none"});
      if (event.kickOff == "none") event.kickOff.clear();
    } else if (!gc.events.empty()) {
      event.kickOff = gc.events.back().kickOff;
    }
    for (const auto& p : e.list("penalties", {"player", "penalty"})) {
      event.penalties.emplace_back(p.integer("player", 1, maxPlayer), p.integer("penalty", 1, 255));
    }
    gc.events.push_back(event);
  }
  if (gc.events.empty()) throw ConfigError(m.where(), "'gameController.events' must list at least one event");
  return gc;
}

}  // namespace

Scenario loadScenario(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YamlMap r = YamlMap::file(
      file, {"description", "field", "robot", "robots", "ball", "obstacles", "gameController", "lighting"});
  Scenario s;
  s.file = path;
  s.description = r.text("description", "");
  s.fieldFile = resolveFile(r, "field", path);
  s.robotFile = resolveFile(r, "robot", path);

  std::set<std::string> names;
  bool anyCognition = false;
  for (const auto& e : r.list("robots", {"name", "role", "team", "pose", "controller", "waypoints", "loop", "robot", "parameters"})) {
    ScenarioRobot robot;
    robot.name = e.text("name");
    if (!names.insert(robot.name).second) {
      throw ConfigError(e.where("name"), "robot name '" + robot.name + "' is used twice; names must be unique");
    }
    robot.role = e.text("role", "player");
    robot.opponent = e.choice("team", {"own", "opponent"}) == "opponent";
    const Eigen::Vector3d pose = e.vector3("pose", Range::any("(m, m, rad)"));
    robot.start = Pose2(pose.x(), pose.y(), pose.z());
    const std::string controller = e.choice("controller", {"cognition", "scripted", "static"});
    robot.controller = controller == "cognition" ? Controller::cognition
                       : controller == "scripted" ? Controller::scripted
                                                  : Controller::still;
    anyCognition = anyCognition || robot.controller == Controller::cognition;
    robot.waypoints = readWaypoints(e);
    robot.loop = e.flag("loop", false);
    if (robot.controller == Controller::scripted && robot.waypoints.empty()) {
      throw ConfigError(e.where("controller"), "robot '" + robot.name + "' is scripted but has no 'waypoints'");
    }
    if (robot.controller != Controller::scripted && !robot.waypoints.empty()) {
      throw ConfigError(e.where("waypoints"), "robot '" + robot.name + "' has 'waypoints' but its controller is '" +
                                                  controller + "'; waypoints need 'controller: scripted'");
    }
    robot.robotFile = e.has("robot") ? resolveFile(e, "robot", path) : s.robotFile;
    if (e.has("parameters")) {
      robot.parameters = e.node("parameters");
      if (!robot.parameters.IsMap()) throw ConfigError(e.where("parameters"), "'parameters' must map module names to parameter maps");
      if (robot.controller != Controller::cognition) {
        throw ConfigError(e.where("parameters"), "robot '" + robot.name + "' has 'parameters' but runs no pipeline (controller '" +
                                                     controller + "')");
      }
    }
    s.robots.push_back(robot);
  }
  if (s.robots.empty()) throw ConfigError(r.where(), "'robots' must list at least one robot");
  if (!anyCognition) throw ConfigError(r.where("robots"), "no robot has 'controller: cognition'; at least one must run the pipeline");

  const YamlMap ball = r.map("ball", {"position", "velocity"});
  s.ball.position = ball.vector2("position", Range::any("m"));
  if (ball.has("velocity")) s.ball.velocity = ball.vector2("velocity", {-20.0, 20.0, false, "m/s"});

  for (const auto& o : r.list("obstacles", {"position", "radius", "height", "waypoints", "loop"})) {
    ScenarioObstacle obstacle;
    obstacle.position = o.vector2("position", Range::any("m"));
    obstacle.radius = o.number("radius", Range::positive("m", 2.0), obstacle.radius);
    obstacle.height = o.number("height", Range::positive("m", 5.0), obstacle.height);
    obstacle.waypoints = readWaypoints(o);
    obstacle.loop = o.flag("loop", false);
    s.obstacles.push_back(obstacle);
  }
  s.gameController = readGameController(r);
  if (r.has("lighting")) s.lighting = readLighting(r, "lighting");
  return s;
}

}  // namespace fovea
