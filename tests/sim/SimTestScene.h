#pragma once

#include <memory>
#include <vector>

#include "FieldLoader.h"
#include "RobotLoader.h"
#include "Scenario.h"
#include "SimulatedWorld.h"

/// The scene of the tests: the robot "self" at (-1, 0) facing +x, the ball at (2, -1.5) and the
/// given extras.
inline fovea::Scenario makeTestScenario(const std::vector<fovea::ScenarioRobot>& others = {},
                                        const std::vector<fovea::ScenarioObstacle>& obstacles = {}) {
  fovea::Scenario s;
  fovea::ScenarioRobot self;
  self.name = "self";
  self.controller = fovea::Controller::cognition;
  self.start = fovea::Pose2(-1.0, 0.0, 0.0);
  s.robots.push_back(self);
  for (const auto& o : others) s.robots.push_back(o);
  s.obstacles = obstacles;
  s.ball.position = {2.0, -1.5};
  return s;
}

/// A world on the 2011 field with makeTestScenario's scene, without pixel noise or blur unless
/// asked, so that colours can be checked exactly.
inline std::unique_ptr<fovea::SimulatedWorld> makeTestWorld(const std::vector<fovea::ScenarioRobot>& others = {},
                                                            const std::vector<fovea::ScenarioObstacle>& obstacles = {},
                                                            bool noisy = false, std::uint64_t seed = 1) {
  const fovea::Scenario s = makeTestScenario(others, obstacles);
  auto robot = fovea::loadRobot("robots/dd2010.yaml");
  if (!noisy) {
    robot.camera.pixelNoise = 0.0;
    robot.camera.exposureTime = 0.0;
  }
  std::vector<RobotDescription> robots(s.robots.size(), robot);
  return std::make_unique<fovea::SimulatedWorld>(s, fovea::loadField("configs/fields/kidsize-2011.yaml"), robots, seed);
}
