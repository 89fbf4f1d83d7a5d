#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "FieldLoader.h"
#include "RobotLoader.h"
#include "Scenario.h"
#include "SimulatedWorld.h"
#include "fovea/Config.h"

namespace fs = std::filesystem;

namespace {

/// A directory of this process's own, so that concurrent test runs do not share files.
fs::path scratchDir() { return fs::temp_directory_path() / ("fovea-sim-test-" + std::to_string(::getpid())); }

/// Writes `text` to a fresh file in the test's temporary directory and returns its path.
fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path dir = scratchDir();
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The message of the ConfigError that loading `file` throws, with the file name replaced by "F".
template <class Load>
std::string errorOf(Load load, const fs::path& file) {
  try {
    load(file);
  } catch (const fovea::ConfigError& e) {
    std::string m = e.what();
    const std::string name = file.string();
    if (m.rfind(name, 0) == 0) m = "F" + m.substr(name.size());
    return m;
  }
  return "no error";
}

/// The field file with one line replaced.
std::string fieldWith(const std::string& from, const std::string& to) {
  std::string text = readText("configs/fields/kidsize-2011.yaml");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST(FieldFile, KidSize2011) {
  const auto f = fovea::loadField("configs/fields/kidsize-2011.yaml");
  EXPECT_EQ(f.name, "kidsize-2011");
  EXPECT_DOUBLE_EQ(f.length, 6.0);
  EXPECT_DOUBLE_EQ(f.width, 4.0);
  // Boundary (4), halfway line, two goal areas of three lines each; no penalty area.
  EXPECT_EQ(f.lines.size(), 11u);
  ASSERT_EQ(f.goals.size(), 2u);
  EXPECT_EQ(f.goals[0].colour, "blue");
  EXPECT_FALSE(f.goals[0].opponent);
  EXPECT_EQ(f.goals[1].colour, "yellow");
  // Posts: 1.5 m clear width plus half a 0.1 m post on each side; left as seen from the centre.
  EXPECT_TRUE(f.goals[1].leftPost.isApprox(Eigen::Vector2d(3.0, 0.8)));
  EXPECT_TRUE(f.goals[1].rightPost.isApprox(Eigen::Vector2d(3.0, -0.8)));
  EXPECT_TRUE(f.goals[0].leftPost.isApprox(Eigen::Vector2d(-3.0, -0.8)));
  EXPECT_DOUBLE_EQ(f.goals[1].crossbarHeight, 0.9);
  EXPECT_DOUBLE_EQ(f.goals[1].depth, 0.5);
  ASSERT_EQ(f.poles.size(), 2u);
  EXPECT_EQ(f.poles[0].bands, (std::vector<std::string>{"yellow", "blue", "yellow"}));
  EXPECT_DOUBLE_EQ(f.poles[0].height(), 0.6);
  EXPECT_EQ(f.marks.size(), 3u);
  EXPECT_DOUBLE_EQ(f.carpetHalfLength(), 3.7);
}

TEST(FieldFile, KidSize2024) {
  const auto f = fovea::loadField("configs/fields/kidsize-2024.yaml");
  EXPECT_EQ(f.lines.size(), 17u);  // plus two penalty areas
  EXPECT_TRUE(f.goals[1].leftPost.isApprox(Eigen::Vector2d(4.5, 1.35)));
  EXPECT_EQ(f.goals[0].colour, "white");
  EXPECT_TRUE(f.poles.empty());
  EXPECT_DOUBLE_EQ(f.marks[1].position.x(), 3.0);
}

TEST(FieldFile, ErrorsNameTheLocationAndTheRightValue) {
  auto load = [](const fs::path& p) { return fovea::loadField(p); };
  EXPECT_EQ(errorOf(load, writeFile("f1.yaml", fieldWith("length: 6.0 ", "length: -6  "))),
            "F:6:9: 'length' must be a number in (0, 50] m, got '-6'");
  EXPECT_EQ(errorOf(load, writeFile("f2.yaml", fieldWith("lineWidth:", "lineWidht:"))),
            "F:8:1: unknown key 'lineWidht' (did you mean 'lineWidth'?)");
  EXPECT_EQ(errorOf(load, writeFile("f3.yaml", fieldWith("    colour: yellow", "    colour: yelow"))),
            "F:34:13: 'goals.opponent.colour' names colour 'yelow', which 'colours' does not define (did you mean "
            "'yellow'?)");
  EXPECT_EQ(errorOf(load, writeFile("f4.yaml", fieldWith("  - {position: [0.0, 2.4]", "  - {position: [0.0, x]"))),
            "F:43:22: 'poles[0].position[1]' must be a number m, got 'x'");
  EXPECT_EQ(errorOf(load, writeFile("f5.yaml", fieldWith("  ball: [255, 120, 0]", "  ball: [255, 120]"))),
            "F:20:9: 'colours.ball' must be a list of 3 numbers, got a list");
  EXPECT_EQ(errorOf(load, writeFile("f6.yaml", "name: [")), "F:1:1: malformed YAML: end of sequence flow not found");
  EXPECT_EQ(errorOf(load, fs::path("configs/fields/none.yaml")), "F: no such file");
  fs::remove_all(scratchDir());
}

TEST(RobotFile, Dd2010) {
  const auto r = fovea::loadRobot("robots/dd2010.yaml");
  EXPECT_EQ(r.name, "DD2010");
  EXPECT_NEAR(r.head.panMax, 2.356194490192345, 1e-12);
  EXPECT_DOUBLE_EQ(r.head.maxSpeed, 6.0);
  EXPECT_DOUBLE_EQ(r.head.maxAcceleration, 14.0);
  EXPECT_EQ(r.camera.width, 640);
  EXPECT_DOUBLE_EQ(r.angularUncertainty.standingTilt, 0.02);
  EXPECT_DOUBLE_EQ(r.angularUncertainty.walkingTilt, 0.04);
  const auto m = fovea::loadRobot("robots/modern-kidsize.yaml");
  EXPECT_NEAR(m.camera.horizontalFov, 80.0 * 3.14159265358979 / 180.0, 1e-9);
  // The NAO's documented numbers agree with each other: a 4:3 image of 56.3 deg horizontal field
  // of view is 43.7 deg high, and the top camera sits about half a metre above the ground.
  const auto nao = fovea::loadRobot("robots/nao-v6.yaml");
  const double vertical =
      2.0 * std::atan(std::tan(nao.camera.horizontalFov / 2.0) * nao.camera.height / nao.camera.width);
  EXPECT_NEAR(vertical * 180.0 / 3.14159265358979, 43.7, 0.2);
  const double cameraHeight = nao.head.neckOffset.z() + nao.head.cameraOffset.z();
  EXPECT_GT(cameraHeight, 0.45);
  EXPECT_LT(cameraHeight, nao.body.height);
}

TEST(RobotFile, ErrorsNameTheLocationAndTheRightValue) {
  auto load = [](const fs::path& p) { return fovea::loadRobot(p); };
  auto robotWith = [](const std::string& from, const std::string& to) {
    std::string text = readText("robots/dd2010.yaml");
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  EXPECT_EQ(errorOf(load, writeFile("r1.yaml", robotWith("  width: 640", "  width: 64.5"))),
            "F:31:10: 'camera.width' must be a whole number in [16, 8192], got '64.5'");
  EXPECT_EQ(errorOf(load, writeFile("r2.yaml", robotWith("  tiltMax: 1.2217 ", "  tiltMax: -0.6   "))),
            "F:17:12: 'head.tiltMax' must be a number in (-0.5236, 1.6] rad, got '-0.6'");
  EXPECT_EQ(errorOf(load, writeFile("r3.yaml", robotWith("  maxSpeed: 6.0", "  maxSped: 6.0"))),
            "F:18:3: unknown key 'head.maxSped' (did you mean 'maxSpeed'?)");
  EXPECT_EQ(errorOf(load, writeFile("r4.yaml",
                                    robotWith("  neckOffset: [0.0, 0.0, 0.50]", "  neckOffset: [0.0, 0.0, 0.70]"))),
            "F:11:15: 'head.neckOffset' must put the neck above the ground and below 'body.height' (0.600000 m)");
  fs::remove_all(scratchDir());
}

TEST(ScenarioFile, Fig2) {
  const auto s = fovea::loadScenario("configs/scenarios/fig2.yaml");
  ASSERT_EQ(s.robots.size(), 7u);
  EXPECT_EQ(s.robots[0].name, "self");
  EXPECT_EQ(s.robots[0].controller, fovea::Controller::cognition);
  EXPECT_FALSE(s.robots[0].opponent);
  EXPECT_DOUBLE_EQ(s.robots[0].start.theta, 0.0);  // facing the yellow goal at +x
  EXPECT_FALSE(s.robots[1].opponent);
  EXPECT_LT(s.robots[1].start.x, -2.0);  // the teammate near the blue goal
  // The own team's robots run their own pipelines, each with its own player number.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.robots[i].controller, fovea::Controller::cognition) << i;
    EXPECT_EQ(s.robots[i].parameters["TeamCommunication"]["playerNumber"].as<int>(), i == 0 ? 2 : i == 1 ? 1 : 3);
  }
  int opponents = 0;
  for (const auto& r : s.robots) opponents += r.opponent ? 1 : 0;
  EXPECT_EQ(opponents, 4);
  EXPECT_EQ(s.robots[6].controller, fovea::Controller::scripted);
  EXPECT_EQ(s.robots[6].waypoints.size(), 2u);
  // The ball lies to the left front of the robot.
  const Eigen::Vector2d ball = s.robots[0].start.inverse() * s.ball.position;
  EXPECT_GT(ball.x(), 0.0);
  EXPECT_GT(ball.y(), 0.0);
  EXPECT_EQ(s.fieldFile, fs::path("configs/fields/kidsize-2011.yaml"));
  EXPECT_EQ(s.robots[0].robotFile, fs::path("robots/dd2010.yaml"));
}

TEST(ScenarioFile, ErrorsNameTheLocationAndTheRightValue) {
  auto load = [](const fs::path& p) { return fovea::loadScenario(p); };
  auto scenario = [&](const std::string& name, const std::string& robots) {
    const fs::path file = scratchDir() / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "field: " << fs::absolute("configs/fields/kidsize-2011.yaml").string() << "\n"
                        << "robot: " << fs::absolute("robots/dd2010.yaml").string() << "\n"
                        << "ball: {position: [0, 0]}\n"
                        << "robots:\n"
                        << robots;
    return file;
  };
  EXPECT_EQ(errorOf(load, scenario("s1.yaml", "  - {name: a, team: own, controller: cognitoin, pose: [0, 0, 0]}\n")),
            "F:5:38: 'robots[0].controller' must be one of cognition, scripted, static, got 'cognitoin' "
            "(did you mean 'cognition'?)");
  EXPECT_EQ(errorOf(load, scenario("s2.yaml", "  - {name: a, team: own, controller: scripted, pose: [0, 0, 0]}\n")),
            "F:5:38: robot 'a' is scripted but has no 'waypoints'");
  EXPECT_EQ(errorOf(load, scenario("s3.yaml", "  - {name: a, team: own, controller: static, pose: [0, 0, 0]}\n")),
            "F:5:3: no robot has 'controller: cognition'; at least one must run the pipeline");
  EXPECT_EQ(errorOf(load, scenario("s4.yaml", "  - {name: a, team: ours, controller: cognition, pose: [0, 0, 0]}\n")),
            "F:5:21: 'robots[0].team' must be one of own, opponent, got 'ours'");
  EXPECT_EQ(errorOf(load, scenario("s5.yaml", "  - {name: a, team: own, controller: cognition, pose: [0, 0]}\n")),
            "F:5:55: 'robots[0].pose' must be a list of 3 numbers, got a list");
  EXPECT_EQ(errorOf(load, writeFile("s6.yaml", "field: nowhere.yaml\n")),
            "F:1:8: 'field': no such file " + (scratchDir() / "nowhere.yaml").string() +
                " (paths are relative to the scenario file)");
  // The scripted GameController (docs/scenarios.md): version, order and states are checked.
  const std::string robot = "  - {name: a, team: own, controller: cognition, pose: [0, 0, 0]}\n";
  EXPECT_EQ(
      errorOf(load, scenario("s7.yaml", robot + "gameController: {version: 15, events: [{time: 0, state: ready}]}\n")),
      "F:6:27: 'gameController.version' must be 19 or 12, not 15");
  EXPECT_EQ(
      errorOf(load, scenario("s8.yaml",
                             robot + "gameController: {events: [{time: 2, state: ready}, {time: 1, state: set}]}\n")),
      "F:6:59: gameController events must be in time order");
  EXPECT_EQ(
      errorOf(load, scenario("s9.yaml", robot + "gameController: {events: [{time: 0, state: kickoff}]}\n")),
      "F:6:44: 'gameController.events[0].state' must be one of initial, ready, set, playing, finished, got 'kickoff'");
  EXPECT_EQ(errorOf(load, scenario("s10.yaml", robot + "gameController: {events: []}\n")),
            "F:6:17: 'gameController.events' must list at least one event");
  EXPECT_EQ(
      errorOf(load, scenario("s11.yaml", robot + "gameController: {teams: [3, 3], events: [{time: 0, state: set}]}\n")),
      "F:6:25: 'gameController.teams' must be two different team numbers");
  fs::remove_all(scratchDir());
}

// `lighting:` in a field file lights every scenario on it; a scenario's own replaces it.
TEST(LightingSection, FieldFileLightsTheWorldAndTheScenarioReplacesIt) {
  const fs::path field = writeFile(
      "lit-field.yaml", readText("configs/fields/kidsize-2011.yaml") + "lighting:\n  gradient: 0.3\n  shadows: true\n");
  const std::string scenario = "description: lit\nfield: " + field.string() +
                               "\nrobot: " + fs::absolute("robots/dd2010.yaml").string() +
                               "\nrobots:\n  - {name: self, team: own, controller: cognition, pose: [0, 0, 0]}\n"
                               "ball: {position: [1, 0]}\n";
  const auto fromField = fovea::SimulatedWorld::fromFiles(writeFile("lit-by-field.yaml", scenario), 1);
  ASSERT_TRUE(fromField->renderer(0).settings().lighting);
  EXPECT_EQ(fromField->renderer(0).settings().lighting->gradient, 0.3);
  EXPECT_TRUE(fromField->renderer(0).settings().lighting->shadows);
  const auto own =
      fovea::SimulatedWorld::fromFiles(writeFile("lit-by-scenario.yaml", scenario + "lighting: {gradient: 0.1}\n"), 1);
  EXPECT_EQ(own->renderer(0).settings().lighting->gradient, 0.1);
  EXPECT_FALSE(own->renderer(0).settings().lighting->shadows);
  const auto flat = fovea::SimulatedWorld::fromFiles("configs/scenarios/empty.yaml", 1);
  EXPECT_FALSE(flat->renderer(0).settings().lighting);
}

TEST(LightingSection, BadValuesNameTheirPlace) {
  const std::string head = "field: " + fs::absolute("configs/fields/kidsize-2024.yaml").string() +
                           "\nrobot: " + fs::absolute("robots/modern-kidsize.yaml").string() +
                           "\nrobots:\n  - {name: self, team: own, controller: cognition, pose: [0, 0, 0]}\n"
                           "ball: {position: [1, 0]}\n";
  const auto load = [](const fs::path& p) { return fovea::loadScenario(p); };
  const auto error = [&](const std::string& name, const std::string& lighting) {
    return errorOf(load, writeFile(name, head + lighting));
  };
  EXPECT_EQ(error("typo.yaml", "lighting: {gradiant: 0.5}\n"),
            "F:6:12: unknown key 'lighting.gradiant' (did you mean 'gradient'?)");
  EXPECT_EQ(error("range.yaml", "lighting: {gradient: 3}\n"),
            "F:6:22: 'lighting.gradient' must be a number in [0, 1.9] (relative), got '3'");
  EXPECT_EQ(error("door.yaml", "lighting:\n  doors: [{wall: opponent, position: 0, width: 1}]\n"),
            "F:7:10: 'lighting.doors' needs walls: add a 'hall' section");
  EXPECT_EQ(error("wall.yaml", "lighting:\n  hall: {}\n  doors: [{wall: north, position: 0, width: 1}]\n"),
            "F:8:18: 'lighting.doors[0].wall' must be one of own, opponent, left, right, got 'north'");
}
