// `fovea perceive IMAGE...`: the perception chain on image files, with the camera placed by a
// robot file, head angles and the torso's IMU angles, as a robot would see them.

#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <utility>
#include <vector>

#include "Cli.h"
#include "FieldLoader.h"
#include "RobotLoader.h"
#include "fovea/math/CameraModel.h"
#include "representations/perception/BallPercept.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/FieldBoundary.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/LinePercept.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/perception/VisionDebugImage.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/OdometryData.h"
#include "representations/platform/RobotDescription.h"

namespace fovea::cli {
namespace {

// The perception chain of the default pipeline; a --config may name other providers for these.
const std::vector<std::pair<std::string, std::string>> kChain = {
    {"CameraMatrix", "CameraMatrixProvider"},        {"ColorTable", "ColorTableProvider"},
    {"ColorScanlines", "ColorScanlineProvider"},     {"FieldBoundary", "FieldBoundaryProvider"},
    {"ObstaclePercept", "ObstaclePerceptor"},        {"BallPercept", "BallPerceptor"},
    {"LandmarkPercept", "LandmarkPerceptor"},        {"LinePercept", "LinePerceptor"},
    {"VisionDebugImage", "VisionDebugImageProvider"}};

struct PerceiveOptions {
  std::vector<std::string> images;
  std::string robot, field, config, debug;
  std::vector<double> head, imu{0.0, 0.0};
  bool json = false;
};

nlohmann::json xy(const Eigen::Vector2d& p) { return nlohmann::json::array({p.x(), p.y()}); }

nlohmann::json perceptsJson(const std::string& image, const Blackboard& bb) {
  nlohmann::json j;
  j["image"] = image;
  j["goalPosts"] = nlohmann::json::array();
  for (const auto& p : bb.get<LandmarkPercept>().goalPosts) {
    const char* side = p.side == GoalPostPercept::Side::left    ? "left"
                       : p.side == GoalPostPercept::Side::right ? "right"
                                                                : "unknown";
    j["goalPosts"].push_back({{"bearing", p.observation.bearing},
                              {"distance", p.observation.distance},
                              {"footVisible", p.observation.footVisible},
                              {"side", side}});
  }
  const LinePercept& lines = bb.get<LinePercept>();
  j["lines"] = nlohmann::json::array();
  for (const auto& s : lines.segments) j["lines"].push_back({{"from", xy(s.from)}, {"to", xy(s.to)}});
  j["intersections"] = nlohmann::json::array();
  for (const auto& x : lines.intersections) {
    const char* type = x.type == LineIntersection::Type::L ? "L" : x.type == LineIntersection::Type::T ? "T" : "X";
    j["intersections"].push_back({{"type", type}, {"position", xy(x.position)}});
  }
  j["centreCircle"] = lines.circle.seen
                          ? nlohmann::json{{"centre", xy(lines.circle.centre)}, {"radius", lines.circle.radius}}
                          : nlohmann::json(nullptr);
  j["penaltyMarks"] = nlohmann::json::array();
  for (const auto& m : lines.penaltyMarks) j["penaltyMarks"].push_back(xy(m.position));
  j["balls"] = nlohmann::json::array();
  const BallPercept& ball = bb.get<BallPercept>();
  if (ball.seen) {
    j["balls"].push_back({{"position", xy(ball.position)}, {"bearing", ball.bearing}, {"distance", ball.distance}});
  }
  j["obstacles"] = nlohmann::json::array();
  for (const auto& s : bb.get<ObstaclePercept>().scanlines)
    if (s.endsOnObstacle) j["obstacles"].push_back({{"position", xy(s.groundEnd)}});
  j["fieldBoundary"] = nlohmann::json::array();
  for (const auto& p : bb.get<FieldBoundary>().points) j["fieldBoundary"].push_back(xy(p));
  return j;
}

void printSummary(const nlohmann::json& j, std::ostream& out) {
  out << j["image"].get<std::string>() << ": " << j["goalPosts"].size() << " goal posts, " << j["lines"].size()
      << " line segments, " << j["intersections"].size() << " intersections, "
      << (j["centreCircle"].is_null() ? "no centre circle" : "centre circle") << ", " << j["penaltyMarks"].size()
      << " marks, " << j["balls"].size() << " balls, " << j["obstacles"].size() << " obstacle points\n";
  for (const auto& p : j["goalPosts"]) {
    out << "  goal post: bearing " << p["bearing"].get<double>() << " rad, distance " << p["distance"].get<double>()
        << " m, side " << p["side"].get<std::string>() << (p["footVisible"].get<bool>() ? "" : ", foot not in view")
        << '\n';
  }
  for (const auto& x : j["intersections"]) {
    out << "  " << x["type"].get<std::string>() << " at (" << x["position"][0].get<double>() << ", "
        << x["position"][1].get<double>() << ") m\n";
  }
}

void perceive(const PerceiveOptions& o) {
  const RobotDescription robot = loadRobot(o.robot);
  const FieldDimensions field = loadField(o.field);
  PipelineConfig config;
  std::unique_ptr<Registry> registry;
  PipelineConfig loaded;
  if (!o.config.empty()) loaded = loadConfig(o.config, pipelineSchema());
  config.file = loaded.file;
  config.pluginPath = loaded.pluginPath;
  for (const auto& [representation, module] : kChain) {
    const auto it = loaded.providers.find(representation);
    config.providers[representation] = it != loaded.providers.end() ? it->second : Located{YAML::Node(module), {}};
    const std::string name = config.providers[representation].node.as<std::string>();
    const auto params = loaded.parameters.find(name);
    if (params != loaded.parameters.end()) config.parameters[name] = params->second;
  }
  if (!o.debug.empty()) config.parameters["VisionDebugImageProvider"]["debugImage"] = {YAML::Node(true), {}};
  registry = makeRegistry(&config);
  PlatformSpec platform;
  platform.provides = {{"FrameInfo", &typeOps<FrameInfo>()},
                       {"CameraImage", &typeOps<CameraImage>()},
                       {"CameraInfo", &typeOps<CameraInfo>()},
                       {"JointAngles", &typeOps<JointAngles>()},
                       {"InertialData", &typeOps<InertialData>()},
                       {"OdometryData", &typeOps<OdometryData>()},
                       {"FieldDimensions", &typeOps<FieldDimensions>()},
                       {"RobotDescription", &typeOps<RobotDescription>()}};
  Pipeline pipeline(config, *registry, platform);
  Blackboard& bb = pipeline.blackboard();
  const CameraModel camera(robot.camera.width, robot.camera.height, robot.camera.horizontalFov);
  bb.get<CameraInfo>() = {camera.width(),       camera.height(),      camera.horizontalFov(),
                          camera.verticalFov(), camera.focalLength(), camera.cx(),
                          camera.cy()};
  bb.get<FieldDimensions>() = field;
  bb.get<RobotDescription>() = robot;
  if (!o.debug.empty()) std::filesystem::create_directories(o.debug);

  std::vector<std::string> bad;
  for (std::size_t i = 0; i < o.images.size(); ++i) {
    const std::string& path = o.images[i];
    // Checked first: OpenCV would print a warning of its own for a missing file.
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
      bad.push_back(path + ": no such file");
      continue;
    }
    cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    if (image.empty()) {
      bad.push_back(path + ": not a readable PNG or JPEG image");
      continue;
    }
    if (image.cols != camera.width() || image.rows != camera.height()) {
      bad.push_back(path + ": image is " + std::to_string(image.cols) + " x " + std::to_string(image.rows) + " px, " +
                    o.robot + "'s camera takes " + std::to_string(camera.width()) + " x " +
                    std::to_string(camera.height()));
      continue;
    }
    // Each image is a cycle of its own, the robot standing: the same head and torso angles.
    const double time = static_cast<double>(i) * config.cycleTime;
    auto& frame = bb.get<FrameInfo>();
    frame.time = time;
    frame.cycle = i;
    frame.cycleTime = config.cycleTime;
    bb.get<CameraImage>().image = image;
    bb.get<CameraImage>().timestamp = time;
    auto& joints = bb.get<JointAngles>();
    joints.headPan = o.head[0];
    joints.headTilt = o.head[1];
    joints.time = time;
    auto& imu = bb.get<InertialData>();
    imu.roll = o.imu[0];
    imu.pitch = o.imu[1];
    pipeline.runCycle();
    const nlohmann::json j = perceptsJson(path, bb);
    if (o.json) {
      std::cout << j.dump() << '\n';
    } else {
      printSummary(j, std::cout);
    }
    if (!o.debug.empty()) {
      const cv::Mat& debug = bb.get<VisionDebugImage>().image;
      const auto out = std::filesystem::path(o.debug) / (std::filesystem::path(path).stem().string() + ".png");
      if (debug.empty() || !cv::imwrite(out.string(), debug))
        bad.push_back(out.string() + ": could not write the debug image");
    }
  }
  if (bad.empty()) return;
  for (std::size_t i = 0; i + 1 < bad.size(); ++i) std::cerr << bad[i] << '\n';
  throw InputError(bad.back());
}

}  // namespace

void addPerceiveCommand(CLI::App& app) {
  auto o = std::make_shared<PerceiveOptions>();
  auto* cmd = app.add_subcommand(
      "perceive", "Run the perception chain on image files (PNG or JPEG) and print what it found, per image");
  cmd->add_option("images", o->images, "image files, of the size the robot file's camera states")->required();
  cmd->add_option("--robot", o->robot, "robot file (robots/*.yaml): camera and head kinematics")->required();
  cmd->add_option("--field", o->field, "field file (configs/fields/*.yaml): dimensions and markings")->required();
  cmd->add_option("--head", o->head, "head pan and tilt, rad (pan positive to the left, tilt positive down)")
      ->expected(2)
      ->required();
  cmd->add_option("--imu", o->imu, "torso roll and pitch from the IMU, rad (default 0 0)")->expected(2);
  cmd->add_option("--config", o->config,
                  "pipeline file whose perception providers and parameters to use (default: the built-in chain)");
  cmd->add_flag("--json", o->json,
                "print one JSON object per image: goalPosts, lines, intersections, centreCircle, penaltyMarks, balls, "
                "obstacles, fieldBoundary (m and rad in the robot frame, px for the boundary)");
  cmd->add_option("--debug", o->debug, "directory for each image with the boundary, segments and detections drawn");
  cmd->callback([o] { perceive(*o); });
}

}  // namespace fovea::cli
