#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "fovea/math/CameraModel.h"
#include "representations/evaluation/EvaluationMetrics.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/SectorObstacleModel.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/GroundTruth.h"

namespace {

const fovea::Registry& registry() {
  static const fovea::Registry reg(fovea::Registry::defaultSearchPath());
  return reg;
}

// The default FieldDimensions: a 6 x 4 m field with a 0.7 m border, no goals or poles.
constexpr double kCell = 0.1;

// The Evaluator in a pipeline; the test is the platform and stands in for the models it names.
class Harness {
 public:
  explicit Harness(const std::vector<std::string>& models, const std::map<std::string, YAML::Node>& parameters = {}) {
    fovea::PipelineConfig config;
    config.file = "test";
    config.providers["EvaluationMetrics"] = {YAML::Node("Evaluator"), {}};
    for (const auto& [name, value] : parameters) config.parameters["Evaluator"][name] = {value, {}};
    fovea::PlatformSpec platform;
    platform.provides = {{"GroundTruth", &fovea::typeOps<GroundTruth>()},
                         {"FrameInfo", &fovea::typeOps<FrameInfo>()},
                         {"FieldDimensions", &fovea::typeOps<FieldDimensions>()},
                         {"CameraInfo", &fovea::typeOps<CameraInfo>()}};
    for (const std::string& m : models) {
      if (m == "RobotPose") platform.provides.push_back({m, &fovea::typeOps<RobotPose>()});
      if (m == "BallModel") platform.provides.push_back({m, &fovea::typeOps<BallModel>()});
      if (m == "ObstacleList") platform.provides.push_back({m, &fovea::typeOps<ObstacleList>()});
      if (m == "SectorObstacleModel") platform.provides.push_back({m, &fovea::typeOps<SectorObstacleModel>()});
      if (m == "ObstacleMap") platform.provides.push_back({m, &fovea::typeOps<ObstacleMap>()});
    }
    platform.restrictedTo["GroundTruth"] = "evaluation";
    pipeline_ = std::make_unique<fovea::Pipeline>(config, registry(), platform);
    // Nothing in view unless a test places the camera: looking straight up.
    truth().cameraPose.rotation << 0, 0, -1, 0, 1, 0, 1, 0, 0;
    truth().cameraPose.translation = {0.0, 0.0, 1.0};
  }
  template <class T>
  T& get(const std::string& name = std::string(fovea::RepresentationTraits<T>::name)) {
    return pipeline_->blackboard().get<T>(name);
  }
  GroundTruth& truth() { return get<GroundTruth>(); }
  const EvaluationMetrics& metrics() { return get<EvaluationMetrics>(); }
  void step(double time) {
    get<FrameInfo>().time = time;
    pipeline_->runCycle();
  }
  nlohmann::json json() {
    const fovea::Blackboard::Entry* e = pipeline_->blackboard().find("EvaluationMetrics");
    std::stringstream text;
    e->type->saveJson(e->data.get(), text);
    return nlohmann::json::parse(text.str()).at("EvaluationMetrics");
  }

 private:
  std::unique_ptr<fovea::Pipeline> pipeline_;
};

// A camera `height` m above `foot`, looking straight down; image columns run along the field's y.
fovea::Pose3 downwardCamera(const Eigen::Vector2d& foot, double height) {
  fovea::Pose3 p;
  p.rotation << 0, 0, 1, 0, 1, 0, -1, 0, 0;  // optical axis down, camera y = field y, camera z = field x
  p.translation = {foot.x(), foot.y(), height};
  return p;
}

// The ground rectangle such a camera sees: half extents along x (image rows) and y (columns).
Eigen::Vector2d footprintHalf(double height) {
  const fovea::CameraModel camera;
  return {height * camera.cy() / camera.focalLength(), height * camera.cx() / camera.focalLength()};
}

// Centres of the playing field's 0.1 m cells (60 x 40 on the default field).
std::vector<Eigen::Vector2d> fieldCellCentres() {
  std::vector<Eigen::Vector2d> cells;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 40; ++j) cells.push_back({-3.0 + (i + 0.5) * kCell, -2.0 + (j + 0.5) * kCell});
  return cells;
}

bool inRectangle(const Eigen::Vector2d& p, const Eigen::Vector2d& centre, const Eigen::Vector2d& half) {
  return std::abs(p.x() - centre.x()) <= half.x() && std::abs(p.y() - centre.y()) <= half.y();
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

TEST(Evaluator, JsonIsTheSummaryMetricsObject) {
  Harness h({"RobotPose", "BallModel", "ObstacleList", "SectorObstacleModel"}, {{"warmup", YAML::Node(0.0)}});
  h.step(0.0);
  const nlohmann::json j = h.json();
  for (const char* key : {"cycles", "ballValidity", "ballValidityRaw", "fieldObserved", "frontObserved"}) {
    EXPECT_TRUE(j.at(key).is_number()) << key;
  }
  for (const char* key : {"positionRmse", "headingRmse", "lostShare"})
    EXPECT_TRUE(j.at("localization").at(key).is_number()) << key;
  for (const char* key : {"precision", "recall", "positionError"}) EXPECT_TRUE(j.at("map").at(key).is_number()) << key;
  for (const char* model : {"grid", "sector"}) {
    for (const char* key : {"std", "mean", "count"})
      EXPECT_TRUE(j.at("obstacleErrors").at(model).at(key).is_number()) << model << key;
  }
  EXPECT_EQ(j.at("cycles").get<int>(), 1);
  EXPECT_FALSE(j.contains("hasBall"));
}

TEST(Evaluator, LeavesOutMetricsOfModelsWithoutAProvider) {
  Harness h({}, {{"warmup", YAML::Node(0.0)}});
  h.step(0.0);
  const nlohmann::json j = h.json();
  EXPECT_TRUE(j.contains("fieldObserved"));
  EXPECT_FALSE(j.contains("ballValidity"));
  EXPECT_FALSE(j.contains("localization"));
  EXPECT_FALSE(j.contains("map"));
  EXPECT_FALSE(j.contains("obstacleErrors"));
}

TEST(Evaluator, BallCountsOnlyWhenValidAndWithinHalfAMetre) {
  Harness near({"BallModel"});
  Harness far({"BallModel"});
  for (Harness* h : {&near, &far}) {
    h->truth().ballPosition = {1.0, 1.0};
    h->get<BallModel>().valid = true;
  }
  near.get<BallModel>().position = {1.4, 1.0};
  far.get<BallModel>().position = {1.6, 1.0};
  for (int i = 0; i < 150; ++i) {
    near.step(0.1 * i);
    far.step(0.1 * i);
  }
  EXPECT_DOUBLE_EQ(near.metrics().ballValidity, 100.0);
  EXPECT_DOUBLE_EQ(far.metrics().ballValidity, 0.0);
  EXPECT_DOUBLE_EQ(far.metrics().ballValidityRaw, 100.0);
}

TEST(Evaluator, WarmupIsNotScored) {
  Harness h({"BallModel"});
  h.truth().ballPosition = {1.0, 1.0};
  h.get<BallModel>().position = {1.0, 1.0};
  for (int i = 0; i < 150; ++i) {
    h.get<BallModel>().valid = i >= 100;  // valid from 10 s: the warm-up's default length
    h.step(0.1 * i);
  }
  EXPECT_EQ(h.metrics().cycles, 50u);
  EXPECT_DOUBLE_EQ(h.metrics().ballValidity, 100.0);
  EXPECT_DOUBLE_EQ(h.metrics().ballValidityRaw, 100.0);
}

TEST(Evaluator, CameraStaringAtOneSpotObservesItsFootprint) {
  const Eigen::Vector2d spot(0.83, 0.42);
  Harness h({}, {{"warmup", YAML::Node(1.0)}});
  h.truth().cameraPose = downwardCamera(spot, 1.0);
  for (int i = 0; i < 30; ++i) h.step(0.1 * i);
  int inside = 0;
  const auto cells = fieldCellCentres();
  for (const auto& c : cells) inside += inRectangle(c, spot, footprintHalf(1.0)) ? 1 : 0;
  ASSERT_GT(inside, 150);
  EXPECT_NEAR(h.metrics().fieldObserved, 100.0 * inside / static_cast<double>(cells.size()), 1e-9);
}

TEST(Evaluator, FieldCellsCountForTenSeconds) {
  const Eigen::Vector2d a(-1.77, -0.93);
  const Eigen::Vector2d b(1.83, 0.87);
  auto run = [&](double scoredAt) {
    Harness h({}, {{"warmup", YAML::Node(scoredAt - 0.01)}});
    for (int i = 0; 0.1 * i < scoredAt + 1e-9; ++i) {
      h.truth().cameraPose = downwardCamera(i < 10 ? a : b, 1.0);  // a until 0.9 s, then b
      h.step(0.1 * i);
    }
    return h.metrics().fieldObserved;
  };
  const auto cells = fieldCellCentres();
  int inA = 0;
  int inB = 0;
  for (const auto& c : cells) {
    inA += inRectangle(c, a, footprintHalf(1.0)) ? 1 : 0;
    inB += inRectangle(c, b, footprintHalf(1.0)) ? 1 : 0;
  }
  const double n = static_cast<double>(cells.size());
  EXPECT_NEAR(run(10.8), 100.0 * (inA + inB) / n, 1e-9);  // a last seen at 0.9 s: 9.9 s ago
  EXPECT_NEAR(run(11.0), 100.0 * inB / n, 1e-9);          // 10.1 s ago: expired
}

TEST(Evaluator, TallObstacleHidesTheGroundBehindIt) {
  const Eigen::Vector2d spot(0.03, 0.02);
  const Eigen::Vector2d pole(0.3, 0.02);
  const double radius = 0.1;
  auto observed = [&](double height) {
    Harness h({}, {{"warmup", YAML::Node(0.0)}});
    h.truth().cameraPose = downwardCamera(spot, 1.0);
    h.truth().obstacles.push_back({"obstacle0", pole, 0.0, radius, height, false, true});
    h.step(0.0);
    return h.metrics().fieldObserved;
  };
  int visible = 0;
  int unshadowed = 0;
  for (const auto& c : fieldCellCentres()) {
    if (!inRectangle(c, spot, footprintHalf(1.0)) || (c - pole).norm() <= radius) continue;
    ++visible;
    // Taller than the camera: every cell whose sight line crosses the circle is hidden.
    if (distanceToSegment(pole, spot, c) >= radius) ++unshadowed;
  }
  ASSERT_LT(unshadowed + 10, visible);
  const double n = 2400.0;
  EXPECT_NEAR(observed(2.0), 100.0 * unshadowed / n, 1e-9);
  // A flat disc hides only the ground under it (sight lines pass above it).
  EXPECT_NEAR(observed(1e-6), 100.0 * visible / n, 1e-9);
}

TEST(Evaluator, FrontIsTheQuarterCircleAheadOfTheTrueRobot) {
  Harness h({}, {{"warmup", YAML::Node(0.0)}});
  h.truth().robotPose = {0.5, -0.3, std::numbers::pi / 2};  // facing +y
  const Eigen::Vector2d spot(0.53, 0.52);
  h.truth().cameraPose = downwardCamera(spot, 1.0);
  h.step(0.0);
  int front = 0;
  int seen = 0;
  for (int i = 0; i < 74; ++i) {
    for (int j = 0; j < 54; ++j) {
      const Eigen::Vector2d c(-3.7 + (i + 0.5) * kCell, -2.7 + (j + 0.5) * kCell);
      const Eigen::Vector2d local(c.y() + 0.3, -(c.x() - 0.5));  // into the robot frame
      if (local.norm() < 0.2 || local.norm() > 1.5 || std::abs(std::atan2(local.y(), local.x())) > std::numbers::pi / 4)
        continue;
      ++front;
      seen += inRectangle(c, spot, footprintHalf(1.0)) ? 1 : 0;
    }
  }
  ASSERT_GT(seen, 20);
  ASSERT_LT(seen, front);
  EXPECT_NEAR(h.metrics().frontObserved, 100.0 * seen / front, 1e-9);
}

TEST(Evaluator, FrontObservableLeavesOutTheCellsAnObstacleHides) {
  // The camera looks at the sky, so nothing is observed; the ceiling counts every front cell in
  // the line of sight, and a pole taller than the camera 0.8 m ahead hides the cells behind it.
  const Eigen::Vector2d pole(0.8, 0.0);
  const double radius = 0.15;
  Harness h({}, {{"warmup", YAML::Node(0.0)}});
  h.truth().robotPose = {0.0, 0.0, 0.0};
  const Eigen::Vector2d eye = h.truth().cameraPose.translation.head<2>();
  h.truth().obstacles.push_back({"obstacle0", pole, 0.0, radius, 2.0, false, true});
  h.step(0.0);
  int front = 0;
  int visible = 0;
  for (int i = 0; i < 74; ++i) {
    for (int j = 0; j < 54; ++j) {
      const Eigen::Vector2d c(-3.7 + (i + 0.5) * kCell, -2.7 + (j + 0.5) * kCell);  // the carpet's cells
      if (c.norm() < 0.2 || c.norm() > 1.5 || std::abs(std::atan2(c.y(), c.x())) > std::numbers::pi / 4) continue;
      ++front;
      if ((c - pole).norm() > radius && distanceToSegment(pole, eye, c) >= radius) ++visible;
    }
  }
  ASSERT_LT(visible + 10, front);
  EXPECT_EQ(h.metrics().frontObserved, 0.0);
  EXPECT_NEAR(h.metrics().frontObservable, 100.0 * visible / front, 1e-9);

  // Once the pole is gone, every front cell is in the line of sight: the mean over the two cycles.
  h.truth().obstacles.clear();
  h.step(1.0);
  EXPECT_NEAR(h.metrics().frontObservable, 0.5 * (100.0 * visible / front + 100.0), 1e-9);
}

TEST(Evaluator, LocalizationErrorsAgainstTheTruePose) {
  Harness h({"RobotPose"}, {{"warmup", YAML::Node(0.0)}});
  h.truth().robotPose = {1.0, 1.0, -std::numbers::pi + 0.05};
  RobotPose& pose = h.get<RobotPose>();
  pose.theta = std::numbers::pi - 0.05;  // 0.1 rad off across the wrap
  for (int i = 0; i < 10; ++i) {
    pose.x = 1.0 + (i % 2 == 0 ? 0.6 : 0.2);
    pose.y = 1.0;
    h.step(0.1 * i);
  }
  EXPECT_NEAR(h.metrics().localization.positionRmse, std::sqrt((0.36 + 0.04) / 2.0), 1e-9);
  EXPECT_NEAR(h.metrics().localization.headingRmse, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(h.metrics().localization.lostShare, 0.5);
}

TEST(Evaluator, MapPrecisionRecallAndPositionError) {
  Harness h({"ObstacleList"}, {{"warmup", YAML::Node(0.0)}});
  h.truth().robots = {{"opponent1", {1.0, 0.0}, 0.0, 0.12, 0.6, false, true},
                      {"opponent2", {-1.0, 1.0}, 0.0, 0.12, 0.6, false, true}};
  Obstacle matched;
  matched.centroid = {1.1, 0.0};
  Obstacle ghost;
  ghost.centroid = {-1.0, -1.0};
  h.get<ObstacleList>().obstacles = {matched, ghost};
  h.step(0.0);
  EXPECT_DOUBLE_EQ(h.metrics().map.precision, 0.5);
  EXPECT_DOUBLE_EQ(h.metrics().map.recall, 0.5);
  EXPECT_NEAR(h.metrics().map.positionError, 0.1, 1e-9);
}

Obstacle reportedAt(const Eigen::Vector2d& centroid) {
  Obstacle o;
  o.centroid = centroid;
  return o;
}

TEST(Evaluator, MapScoresPerDistanceBandAndKind) {
  Harness h({"ObstacleList"}, {{"warmup", YAML::Node(0.0)}});
  // The true robot at the centre mark: a robot 0.5 m away (band 0-1), a pole 1.5 m away (1-2), a
  // robot 2.5 m away (2-3).
  h.truth().robotPose = {0.0, 0.0, 0.0};
  h.truth().robots = {{"near", {0.5, 0.0}, 0.0, 0.12, 0.6, false, true},
                      {"far", {0.0, 2.5}, 0.0, 0.12, 0.6, false, true}};
  h.truth().obstacles = {{"obstacle0", {-1.5, 0.0}, 0.0, 0.1, 0.9, false, true}};
  // Found: the near robot; the pole is missed; the far robot is found; a ghost 0.8 m beside the
  // far robot (2.62 m from the robot: band 2-3, attributed to the far robot's kind).
  h.get<ObstacleList>().obstacles = {reportedAt({0.55, 0.0}), reportedAt({0.0, 2.45}), reportedAt({0.8, 2.5})};
  h.step(0.0);
  const MapMetrics& map = h.metrics().map;
  EXPECT_EQ(map.bands.entries.at("0-1").reported, 1u);
  EXPECT_DOUBLE_EQ(map.bands.entries.at("0-1").precision, 1.0);
  EXPECT_DOUBLE_EQ(map.bands.entries.at("0-1").recall, 1.0);
  EXPECT_EQ(map.bands.entries.at("1-2").truths, 1u);
  EXPECT_DOUBLE_EQ(map.bands.entries.at("1-2").recall, 0.0);
  EXPECT_DOUBLE_EQ(map.bands.entries.at("1-2").precision, 1.0);  // nothing reported there
  EXPECT_EQ(map.bands.entries.at("2-3").reported, 2u);
  EXPECT_DOUBLE_EQ(map.bands.entries.at("2-3").precision, 0.5);
  EXPECT_DOUBLE_EQ(map.bands.entries.at("2-3").recall, 1.0);
  EXPECT_EQ(map.bands.entries.at("3+").truths, 0u);
  EXPECT_EQ(map.kinds.entries.at("robot").reported, 3u);
  EXPECT_NEAR(map.kinds.entries.at("robot").precision, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(map.kinds.entries.at("robot").recall, 1.0);
  EXPECT_DOUBLE_EQ(map.kinds.entries.at("pole").recall, 0.0);
  // The overall figures stay as before: 2 of 3 reported, 2 of 3 true.
  EXPECT_NEAR(map.precision, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(map.recall, 2.0 / 3.0, 1e-12);
  const nlohmann::json j = h.json().at("map");
  EXPECT_DOUBLE_EQ(j.at("bands").at("2-3").at("precision").get<double>(), 0.5);
  EXPECT_EQ(j.at("kinds").at("pole").at("truths").get<int>(), 1);
}

TEST(Evaluator, MapErrorsAreClassifiedByCause) {
  Harness h({"ObstacleList"}, {{"warmup", YAML::Node(0.0)}, {"errorSamples", YAML::Node(true)}});
  h.truth().robotPose = {0.0, 0.0, 0.0};
  // Two robots 0.4 m apart, the map has one obstacle between them, nearer the first, whose
  // region covers both: the second is merged into it. A third robot 0.5 m beside that obstacle,
  // outside its region, is not merged: it was not seen. The camera looks up, so nothing else is in
  // view.
  h.truth().robots = {{"a", {1.0, 0.0}, 0.0, 0.12, 0.6, false, true},
                      {"b", {1.0, 0.4}, 0.0, 0.12, 0.6, false, true},
                      {"c", {-1.0, -1.0}, 0.0, 0.12, 0.6, false, true},
                      {"d", {1.5, 0.1}, 0.0, 0.12, 0.6, false, true}};
  Obstacle both = reportedAt({1.0, 0.1});
  both.min = {0.85, -0.15};
  both.max = {1.15, 0.55};
  // Beyond the side line (the default field is 6 x 4 m): the field boundary; 0.45 m from the
  // matched first robot, on its other side: a split.
  h.get<ObstacleList>().obstacles = {both, reportedAt({0.5, 2.3}), reportedAt({1.0, -0.45})};
  h.step(0.0);
  const MapMetrics& map = h.metrics().map;
  EXPECT_EQ(map.falsePositives.entries.at("fieldBoundary"), 1u);
  EXPECT_EQ(map.falsePositives.entries.at("split"), 1u);
  EXPECT_EQ(map.misses.entries.at("merged"), 1u);
  EXPECT_EQ(map.misses.entries.at("notInView"), 2u);
  ASSERT_EQ(map.errors.size(), 5u);
  EXPECT_TRUE(map.errors[3].miss);
  EXPECT_DOUBLE_EQ(map.errors[3].x, -1.0);
  EXPECT_EQ(map.errors[3].cause, "notInView");
  EXPECT_DOUBLE_EQ(map.errors[4].x, 1.5);
  EXPECT_EQ(map.errors[4].cause, "notInView");
}

TEST(Evaluator, AMissTheMapLetGoWhileTheCameraLookedAwayHasFaded) {
  Harness h({"ObstacleList"}, {{"warmup", YAML::Node(0.0)}});
  h.truth().robotPose = {0.0, 0.0, 0.0};
  // Both robots under a camera looking down at them; the list reports only the first.
  h.truth().robots = {{"a", {1.0, 0.0}, 0.0, 0.12, 0.6, false, true}, {"b", {1.0, 0.25}, 0.0, 0.12, 0.6, false, true}};
  const fovea::Pose3 up = h.truth().cameraPose;
  h.truth().cameraPose = downwardCamera({1.0, 0.1}, 1.0);
  h.get<ObstacleList>().obstacles = {reportedAt({1.0, 0.0})};
  h.step(0.0);
  EXPECT_EQ(h.metrics().map.misses.entries.at("other"), 1u);  // b: seen, not mapped
  // The camera turns away and the list forgets the first: it faded; the second was never mapped.
  h.truth().cameraPose = up;
  h.get<ObstacleList>().obstacles.clear();
  h.step(0.1);
  const MapMetrics& map = h.metrics().map;
  EXPECT_EQ(map.misses.entries.at("faded"), 1u);
  EXPECT_EQ(map.misses.entries.at("other"), 2u);
}

TEST(Evaluator, TrailIsHowFarBehindAMovingRobotTheMapStaysOccupied) {
  Harness h({"ObstacleList", "ObstacleMap"}, {{"warmup", YAML::Node(0.0)}});
  h.truth().robotPose = {-2.0, 0.0, 0.0};
  ObstacleMap& map = h.get<ObstacleMap>();
  map.geometry = fovea::GridGeometry::covering({-3.7, -2.7}, {3.7, 2.7}, 0.05);
  map.probability.assign(map.geometry.cellCount(), 0.5f);
  map.known.assign(map.geometry.cellCount(), 0);
  // A robot of radius 0.1 m walks along y = 0 from x = 0 at 0.2 m/s; at 5 s it is at x = 1. The
  // map keeps the cells with centres from x = 0.525 m on occupied: the back of the body is at
  // 0.9 m, so the trail is 0.9 - 0.525 = 0.375 m (to within the 0.02 m path steps).
  for (int column = 0; column < map.geometry.columns(); ++column) {
    const Eigen::Vector2d c = map.geometry.centreOf({column, map.geometry.cellOf({0.0, 0.01}).y()});
    if (c.x() < 0.5 || c.x() > 1.1) continue;
    const std::size_t i = map.geometry.index(map.geometry.cellOf(c));
    map.probability[i] = 0.9f;
    map.known[i] = 1;
  }
  for (int k = 0; k <= 50; ++k) {
    h.truth().robots = {{"walker", {0.02 * k, 0.0}, 0.0, 0.1, 0.6, false, false}};
    h.step(0.1 * k);
  }
  const TrailMetrics& trail = h.metrics().map.trail;
  EXPECT_GT(trail.samples, 0u);
  EXPECT_NEAR(trail.max, 0.375, 0.021);
  // Where a robot turns back, a cell counts from its last pass. Only the cells with centres
  // 0.975-1.075 m are occupied; the robot walks on to x = 1.2 and back to x = 0.8, 3 cm beside its
  // way out. The cell at 1.075 m was left on the way back when the centre passed x = 1.0 (within
  // its radius of the cell centre, 5.5 cm to the side), so it lies 0.2 m behind; the path point
  // nearest to it is on the way out, 0.52 m of path back, which is not how far it trails.
  ObstacleMap turnMap = map;
  std::fill(turnMap.probability.begin(), turnMap.probability.end(), 0.5f);
  std::fill(turnMap.known.begin(), turnMap.known.end(), 0);
  for (const double x : {0.975, 1.025, 1.075}) {
    const std::size_t i = turnMap.geometry.index(turnMap.geometry.cellOf({x, 0.01}));
    turnMap.probability[i] = 0.9f;
    turnMap.known[i] = 1;
  }
  Harness turn({"ObstacleList", "ObstacleMap"}, {{"warmup", YAML::Node(0.0)}});
  turn.truth().robotPose = {-2.0, 0.0, 0.0};
  turn.get<ObstacleMap>() = turnMap;
  for (int k = 0; k <= 80; ++k) {
    const Eigen::Vector2d at = k <= 60 ? Eigen::Vector2d(0.02 * k, 0.0) : Eigen::Vector2d(1.2 - 0.02 * (k - 60), -0.03);
    turn.truth().robots = {{"walker", at, 0.0, 0.1, 0.6, false, false}};
    turn.step(0.1 * k);
  }
  EXPECT_NEAR(turn.metrics().map.trail.max, 0.2, 0.021);
  // A robot that stands still has no trail.
  Harness still({"ObstacleList", "ObstacleMap"}, {{"warmup", YAML::Node(0.0)}});
  still.get<ObstacleMap>() = map;
  for (int k = 0; k <= 20; ++k) {
    still.truth().robots = {{"stander", {1.0, 0.0}, 0.0, 0.1, 0.6, false, false}};
    still.step(0.1 * k);
  }
  EXPECT_EQ(still.metrics().map.trail.samples, 0u);
}

TEST(Evaluator, ObstacleErrorsAreSampledEveryHalfSecondAgainstTheTarget) {
  Harness h({"ObstacleList", "SectorObstacleModel"},
            {{"warmup", YAML::Node(0.0)}, {"errorTarget", YAML::Node("obstacle0")}});
  h.truth().robotPose = {-1.0, 0.0, 0.0};
  h.truth().obstacles = {{"obstacle0", {0.0, 0.0}, 0.0, 0.1, 0.9, false, true}};
  h.truth().robots = {{"opponent", {0.0, 1.5}, 0.0, 0.12, 0.6, false, true}};
  Obstacle a;
  a.centroid = {-0.05, 0.0};
  Obstacle b;
  b.centroid = {0.25, 0.0};
  Obstacle other;  // nearest to the opponent: not an estimate of the target
  other.centroid = {0.0, 1.4};
  h.get<ObstacleList>().obstacles = {a, b, other};
  SectorObstacle s;
  s.relative = {0.9, 0.0};  // through the true pose: 0.1 m short of the pole
  h.get<SectorObstacleModel>().obstacles = {s};
  for (int i = 0; i < 20; ++i) h.step(0.1 * i);  // samples at 0, 0.5, 1.0, 1.5 s
  const auto& grid = h.metrics().obstacleErrors.models.at("grid");
  EXPECT_EQ(grid.count, 8u);
  EXPECT_NEAR(grid.mean, 0.15, 1e-9);
  EXPECT_NEAR(grid.std, 0.1, 1e-9);
  const auto& sector = h.metrics().obstacleErrors.models.at("sector");
  EXPECT_EQ(sector.count, 4u);
  EXPECT_NEAR(sector.mean, 0.1, 1e-9);
  EXPECT_NEAR(sector.std, 0.0, 1e-6);
}

}  // namespace
