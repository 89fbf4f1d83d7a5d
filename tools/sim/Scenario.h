#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Lighting.h"
#include "fovea/math/Pose2.h"

namespace fovea {

/// A point a scripted robot or moving obstacle walks to.
struct Waypoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame
  std::optional<double> theta;  ///< rad, heading to turn to on the way; keep the heading if absent
  double speed = 0.2;           ///< m/s towards this point (limited by the robot's maximum)
};

/// Who decides a robot's motion.
enum class Controller {
  cognition,  ///< a fovea pipeline (HeadJointRequest, WalkRequest)
  scripted,   ///< follows the waypoints
  still,      ///< stands where it starts ("static" in the file)
};

struct ScenarioRobot {
  std::string name;         ///< unique in the scenario
  std::string role;         ///< free text for behaviour and logs, e.g. striker, goalie
  bool opponent = false;    ///< team: own or opponent
  Pose2 start;              ///< m, m, rad, field frame
  Controller controller = Controller::still;
  std::vector<Waypoint> waypoints;  ///< scripted only
  bool loop = false;                ///< start over after the last waypoint
  std::filesystem::path robotFile;  ///< resolved; the scenario's robot file unless overridden
  /// Cognition robots: module parameters for this robot's pipeline only (module -> name -> value),
  /// over the configuration's, e.g. each robot's player number for team communication.
  YAML::Node parameters;
};

struct ScenarioBall {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s
};

/// An obstacle pole placed by the scenario: static without waypoints, moving with them.
struct ScenarioObstacle {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, start, field frame
  double radius = 0.1;  ///< m
  double height = 0.9;  ///< m
  std::vector<Waypoint> waypoints;
  bool loop = false;
};

/// One change of the scripted GameController's state (docs/scenarios.md "GameController").
struct GameControllerEvent {
  double time = 0.0;  ///< s since the start
  int state = 0;      ///< 0 initial, 1 ready, 2 set, 3 playing, 4 finished (the packets' codes)
  /// Who kicks off from this event on: "own", "opponent", or empty for no kick-off (drop ball).
  std::string kickOff;
  /// Own players (by player number) penalised from this event on, with their penalty code;
  /// every own player not listed is unpenalised.
  std::vector<std::pair<int, int>> penalties;
};

/// The scenario's GameController: what the simulator broadcasts over UDP on loopback.
struct ScenarioGameController {
  bool enabled = false;  ///< the scenario has a `gameController:` block
  int version = 19;      ///< 19 (RoboCup GameController) or 12 (the Humanoid League's older one)
  int ownTeam = 1;       ///< team numbers in the packets
  int opponentTeam = 2;
  int playersPerTeam = 4;
  /// s from a goal to the GameController's own set (the referee's ready time) and from set to
  /// playing; the simulator's referee places the ball on the centre mark at set.
  double readyAfterGoal = 15.0;
  double setDuration = 5.0;
  std::vector<GameControllerEvent> events;  ///< by time
};

/// A scenario file (configs/scenarios/*.yaml, schema in docs/scenarios.md) with its file paths
/// resolved relative to the scenario file.
struct Scenario {
  std::filesystem::path file;
  std::string description;
  std::filesystem::path fieldFile;
  std::filesystem::path robotFile;
  std::vector<ScenarioRobot> robots;
  ScenarioBall ball;
  std::vector<ScenarioObstacle> obstacles;
  ScenarioGameController gameController;
  /// The scenario's `lighting:` section, over the field file's; neither: flat light.
  std::optional<Lighting> lighting;
};

Scenario loadScenario(const std::filesystem::path& file);

}  // namespace fovea
