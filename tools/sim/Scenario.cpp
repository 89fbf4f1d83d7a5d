#include "Scenario.h"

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

}  // namespace

Scenario loadScenario(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YamlMap r = YamlMap::file(file, {"description", "field", "robot", "robots", "ball", "obstacles", "lighting"});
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
  if (r.has("lighting")) s.lighting = readLighting(r, "lighting");
  return s;
}

}  // namespace fovea
