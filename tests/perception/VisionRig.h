#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "FieldLoader.h"
#include "RobotLoader.h"
#include "Scenario.h"
#include "SimulatedWorld.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "representations/perception/BallPercept.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/FieldBoundary.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/perception/VisionDebugImage.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/GroundTruth.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/OdometryData.h"
#include "representations/platform/RobotDescription.h"

/// The simulator's world (by default the 2011 field) with one cognition robot ("self", by default DD2010) and a
/// pipeline of CameraMatrixProvider and the vision chain (colour table, colour scanlines, obstacle, ball and
/// landmark perceptors, debug image) fed by it, as the platform would.
/// Run from the repository root (robot and field files are loaded by relative path).
class VisionRig {
 public:
  struct Setup {
    fovea::Pose2 robot{0.0, 0.0, 0.0};  ///< field frame
    Eigen::Vector2d ball{10.0, 10.0};   ///< field frame; the default is off the carpet, out of view
    std::vector<fovea::ScenarioObstacle> obstacles;
    bool noisy = true;  ///< the robot file's pixel noise and blur
    std::uint64_t seed = 1;
    /// Parameters per module of the chain, e.g. parameters["BallPerceptor"]["minBallSizeRatio"].
    std::map<std::string, std::map<std::string, YAML::Node>> parameters;
    std::string robotFile = "robots/dd2010.yaml";
    std::string fieldFile = "configs/fields/kidsize-2011.yaml";
    /// The renderer's light and hall (a scenario's `lighting:`); absent: flat light.
    std::optional<fovea::Lighting> lighting;
    /// The robot file's `errors:` (the camera's white balance among them) apply when true.
    bool robotErrors = false;
  };

  static const fovea::Registry& registry() {
    static const fovea::Registry reg(fovea::Registry::defaultSearchPath());
    return reg;
  }

  explicit VisionRig(const Setup& setup) {
    fovea::Scenario s;
    fovea::ScenarioRobot self;
    self.name = "self";
    self.controller = fovea::Controller::cognition;
    self.start = setup.robot;
    s.robots.push_back(self);
    s.obstacles = setup.obstacles;
    s.ball.position = setup.ball;
    s.lighting = setup.lighting;
    auto robot = fovea::loadRobot(setup.robotFile);
    if (!setup.noisy) {
      robot.camera.pixelNoise = 0.0;
      robot.camera.exposureTime = 0.0;
    }
    world_ = std::make_unique<fovea::SimulatedWorld>(
        s, fovea::loadField(setup.fieldFile), std::vector<RobotDescription>{robot}, setup.seed,
        setup.robotErrors ? std::vector<fovea::RobotErrors>{fovea::loadRobotErrors(setup.robotFile)}
                          : std::vector<fovea::RobotErrors>{});
    fovea::PipelineConfig config;
    config.providers["CameraMatrix"] = {YAML::Node("CameraMatrixProvider"), {}};
    for (const auto& [representation, module] : {std::pair{"ColorTable", "ColorTableProvider"},
                                                 {"ColorScanlines", "ColorScanlineProvider"},
                                                 {"FieldBoundary", "FieldBoundaryProvider"},
                                                 {"ObstaclePercept", "ObstaclePerceptor"},
                                                 {"BallPercept", "BallPerceptor"},
                                                 {"LandmarkPercept", "LandmarkPerceptor"},
                                                 {"LinePercept", "LinePerceptor"},
                                                 {"VisionDebugImage", "VisionDebugImageProvider"}}) {
      config.providers[representation] = {YAML::Node(module), {}};
    }
    for (const auto& [module, values] : setup.parameters)
      for (const auto& [name, value] : values) config.parameters[module][name] = {value, {}};
    fovea::PlatformSpec platform;
    platform.provides = {{"FrameInfo", &fovea::typeOps<FrameInfo>()},
                         {"CameraImage", &fovea::typeOps<CameraImage>()},
                         {"CameraInfo", &fovea::typeOps<CameraInfo>()},
                         {"JointAngles", &fovea::typeOps<JointAngles>()},
                         {"InertialData", &fovea::typeOps<InertialData>()},
                         {"OdometryData", &fovea::typeOps<OdometryData>()},
                         {"FieldDimensions", &fovea::typeOps<FieldDimensions>()},
                         {"RobotDescription", &fovea::typeOps<RobotDescription>()},
                         {"GroundTruth", &fovea::typeOps<GroundTruth>()}};
    pipeline_ = std::make_unique<fovea::Pipeline>(config, registry(), platform);
  }

  fovea::SimulatedWorld& world() { return *world_; }
  fovea::Pipeline& pipeline() { return *pipeline_; }
  fovea::Blackboard& blackboard() { return pipeline_->blackboard(); }

  void setHead(double pan, double tilt) { world_->setHeadAngles(0, pan, tilt); }
  /// Renders and fills the platform inputs, then runs the cycle.
  void frame() {
    world_->fillInputs(0, blackboard());
    pipeline_->runCycle();
  }
  /// Runs the cycle on the inputs as they are (after a test changed them).
  void rerun() { pipeline_->runCycle(); }

  const ColorScanlines& scanlines() { return blackboard().get<ColorScanlines>(); }
  const FieldBoundary& boundary() { return blackboard().get<FieldBoundary>(); }
  const ObstaclePercept& obstacles() { return blackboard().get<ObstaclePercept>(); }
  const BallPercept& ball() { return blackboard().get<BallPercept>(); }
  const LandmarkPercept& landmarks() { return blackboard().get<LandmarkPercept>(); }
  const CameraMatrix& cameraMatrix() { return blackboard().get<CameraMatrix>(); }

  /// A field point in this robot's frame.
  Eigen::Vector2d toRobot(const Eigen::Vector2d& field) const { return world_->robotPose(0).inverse() * field; }

 private:
  std::unique_ptr<fovea::SimulatedWorld> world_;
  std::unique_ptr<fovea::Pipeline> pipeline_;
};

/// The current rules' 9 x 6 m field (white goals, lines, no poles) with the modern KidSize robot
/// (80 deg lens, 640 x 480) at `robot`, field frame.
inline VisionRig::Setup field2024Setup(const fovea::Pose2& robot) {
  VisionRig::Setup setup;
  setup.robot = robot;
  setup.robotFile = "robots/modern-kidsize.yaml";
  setup.fieldFile = "configs/fields/kidsize-2024.yaml";
  return setup;
}

/// field2024Setup in the sports hall of configs/scenarios/kidsize-2024-hall.yaml: its lighting,
/// and the robot file's camera white balance.
inline VisionRig::Setup hall2024Setup(const fovea::Pose2& robot) {
  VisionRig::Setup setup = field2024Setup(robot);
  setup.lighting = fovea::loadScenario("configs/scenarios/kidsize-2024-hall.yaml").lighting;
  setup.robotErrors = true;
  return setup;
}

/// The carpet's far edge in robot 0's image from the true camera pose, ignoring what stands in
/// front of it: per column, the highest row whose pixel centre's ray meets the carpet, or -1 if
/// none does (0 when the carpet reaches above the image).
inline std::vector<int> trueFieldBoundary(VisionRig& rig, const FieldDimensions& field) {
  const fovea::CameraModel& camera = rig.world().camera(0);
  const fovea::Pose3 pose = rig.world().cameraPose(0);
  std::vector<int> rows(static_cast<std::size_t>(camera.width()), -1);
  for (int u = 0; u < camera.width(); ++u) {
    for (int v = 0; v < camera.height(); ++v) {
      const auto p = camera.groundPoint(pose, {u + 0.5, v + 0.5});
      if (p && std::abs(p->x()) <= field.carpetHalfLength() && std::abs(p->y()) <= field.carpetHalfWidth()) {
        rows[static_cast<std::size_t>(u)] = v;
        break;
      }
    }
  }
  return rows;
}

/// Head tilt, rad, that puts a ground point at distance d, m, in the image centre for DD2010.
inline double tiltToLookAt(double d) { return std::atan2(0.55, d); }
