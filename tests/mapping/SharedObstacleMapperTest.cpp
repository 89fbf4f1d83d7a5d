// SharedObstacleMapper through real pipelines: the stamp against the report's geometry, fading
// with the message's age, and what it must leave out (the teammates, the receiving robot, what
// the own camera sees, penalised senders).

#include <gtest/gtest.h>

#include <cmath>

#include "fovea/testing/Harness.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

namespace {

using fovea::testing::Parameters;
using fovea::testing::Providers;

class Harness : public fovea::testing::PipelineHarness {
 public:
  explicit Harness(const Providers& providers, const Parameters& parameters = {})
      : PipelineHarness(fovea::testing::makeConfig(providers, parameters), fovea::testing::Platform()
                                                                               .clock(&FrameInfo::time)
                                                                               .provide<FieldDimensions>()
                                                                               .provide<ObstaclePercept>()
                                                                               .provide<RobotPose>()
                                                                               .provide<TeammateData>()) {
    // The default FieldDimensions: 6 x 4 m with a 0.7 m border, cells from (-3.7, -2.7).
    pose().valid = true;
    pose().covariance.setZero();
    pose().x = -3.0;
    pose().y = -2.0;
  }
  RobotPose& pose() { return get<RobotPose>(); }
  const OccupancyLayer& layer() { return get<OccupancyLayer>("SharedObstacleLayer"); }
  std::vector<TeammateData::Teammate>& mates() { return get<TeammateData>().teammates; }
};

const Providers kShared = {{"SharedObstacleLayer", "SharedObstacleMapper"}};

TeammateData::Teammate sender(double time, std::vector<TeammateData::ReportedObstacle> reports) {
  TeammateData::Teammate t;
  t.playerNumber = 3;
  t.poseKnown = true;
  t.x = 3.0;
  t.y = 2.0;
  t.timeOfLastMessage = time;
  t.obstacles = std::move(reports);
  return t;
}

TeammateData::ReportedObstacle report(double x, double y, Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero()) {
  TeammateData::ReportedObstacle r;
  r.position = {x, y};
  r.covariance = covariance;
  return r;
}

double at(const OccupancyLayer& layer, double x, double y, double now) {
  return layer.probability(layer.geometry.index(layer.geometry.cellOf(Eigen::Vector2d(x, y))), now);
}
bool knownAt(const OccupancyLayer& layer, double x, double y, double now) {
  return layer.known(layer.geometry.index(layer.geometry.cellOf(Eigen::Vector2d(x, y))), now);
}

}  // namespace

TEST(SharedObstacleMapper, StampIsTheReportSpreadByTheFootprint) {
  Harness h(kShared);
  // Cell centres lie on odd multiples of 2.5 cm. Report sigma 0.1 m along x, 0.05 m along y;
  // footprint (radius 0.1 m) adds 0.0025 m^2: Sigma = diag(0.0125, 0.005).
  h.mates() = {sender(5.0, {report(1.025, 0.525, Eigen::Vector2d(0.01, 0.0025).asDiagonal())})};
  h.cycle(5.0);
  const OccupancyLayer& layer = h.layer();
  EXPECT_DOUBLE_EQ(at(layer, 1.025, 0.525, 5.0), 1.0);
  // 0.1 m along x: d^2 = 0.01 / 0.0125; 0.05 m along y: d^2 = 0.0025 / 0.005.
  EXPECT_NEAR(at(layer, 1.125, 0.525, 5.0), 0.5 + 0.5 * std::exp(-0.4), 1e-5);
  EXPECT_NEAR(at(layer, 1.025, 0.575, 5.0), 0.5 + 0.5 * std::exp(-0.25), 1e-5);
  // Beyond two sigmas (0.224 m along x, 0.141 m along y): unknown, never free.
  EXPECT_FALSE(knownAt(layer, 1.275, 0.525, 5.0));
  EXPECT_FALSE(knownAt(layer, 1.025, 0.725, 5.0));
  EXPECT_TRUE(knownAt(layer, 1.225, 0.525, 5.0));
  for (std::size_t i = 0; i < layer.cells.size(); ++i) ASSERT_GE(layer.probability(i, 5.0), 0.5);
}

TEST(SharedObstacleMapper, ReportsFadeWithMessageAge) {
  Harness h(kShared);
  h.mates() = {sender(5.0, {report(1.025, 0.525)})};
  h.cycle(5.0);
  EXPECT_DOUBLE_EQ(at(h.layer(), 1.025, 0.525, 5.0), 1.0);
  // Half the 2 s fade later, no newer message: half the evidence.
  h.cycle(6.0);
  EXPECT_NEAR(at(h.layer(), 1.025, 0.525, 6.0), 0.75, 1e-6);
  h.cycle(6.9);
  EXPECT_NEAR(at(h.layer(), 1.025, 0.525, 6.9), 0.525, 1e-5);
  // A message as old as fadeTime contributes nothing.
  h.cycle(7.0);
  EXPECT_FALSE(knownAt(h.layer(), 1.025, 0.525, 7.0));
  // A new message moves the obstacle; the old stamp is gone.
  h.mates() = {sender(7.5, {report(-1.025, 0.525)})};
  h.cycle(7.5);
  EXPECT_DOUBLE_EQ(at(h.layer(), -1.025, 0.525, 7.5), 1.0);
  EXPECT_FALSE(h.layer().observed(h.layer().geometry.index(h.layer().geometry.cellOf(Eigen::Vector2d(1.025, 0.525)))));
}

TEST(SharedObstacleMapper, LeavesOutTheReceiverTheTeammatesAndPenalisedSenders) {
  Harness h(kShared);
  h.pose().x = 0.0;
  h.pose().y = 0.0;
  TeammateData::Teammate other = sender(5.0, {});
  other.playerNumber = 4;
  other.x = 1.0;
  other.y = -1.0;
  // The receiver (0.1 m from its own pose), teammate 4 (0.15 m from its reported pose), a real one.
  h.mates() = {sender(5.0, {report(0.1, 0.05), report(1.1, -1.1), report(-2.025, 1.025)}), other};
  h.cycle(5.0);
  std::size_t known = 0;
  for (std::size_t i = 0; i < h.layer().cells.size(); ++i)
    if (h.layer().known(i, 5.0)) {
      ++known;
      const Eigen::Vector2d c = h.layer().geometry.centreOf(h.layer().geometry.cellAt(i));
      ASSERT_LT((c - Eigen::Vector2d(-2.025, 1.025)).norm(), 0.2) << c.transpose();
    }
  EXPECT_GT(known, 0U);
  h.mates()[0].state = TeammateData::State::penalised;
  h.cycle(5.1);
  for (std::size_t i = 0; i < h.layer().cells.size(); ++i) ASSERT_FALSE(h.layer().observed(i));
}

// The newer view decides: floor the own camera saw after the message vetoes the report; floor
// seen before it (a glimpse past a wall, then the view blocked) does not.
TEST(SharedObstacleMapper, TheNewerViewDecides) {
  Harness h(
      Providers{{"VisionObstacleLayer", "VisionObstacleMapper"}, {"SharedObstacleLayer", "SharedObstacleMapper"}});
  h.pose().x = 0.0;
  h.pose().y = 0.0;
  // The own camera sees free ground along y = 0.025 m from 0.2 to 2 m ahead.
  ObstacleScanline free;
  free.groundStart = {0.2, 0.025};
  free.groundEnd = {2.0, 0.025};
  h.get<ObstaclePercept>().scanlines = {free};
  h.mates() = {sender(5.0, {report(1.025, 0.025), report(1.025, 1.525)})};
  // The vision layer is only USED: it may be read as the last cycle left it, so two cycles.
  h.get<ObstaclePercept>().time = 5.0;
  h.cycle(5.0);
  h.get<ObstaclePercept>().time = 5.033;
  h.cycle(5.033);
  EXPECT_TRUE(knownAt(h.get<OccupancyLayer>("VisionObstacleLayer"), 1.025, 0.025, 5.033));
  EXPECT_FALSE(knownAt(h.layer(), 1.025, 0.025, 5.033));
  EXPECT_GT(at(h.layer(), 1.025, 1.525, 5.033), 0.98);
  // A message of 6 s: the floor seen until 5.033 s, still known, is older than the report.
  h.get<ObstaclePercept>().scanlines.clear();
  h.mates() = {sender(6.0, {report(1.025, 0.025)})};
  for (const double t : {6.0, 6.033}) {
    h.get<ObstaclePercept>().time = t;
    h.cycle(t);
  }
  ASSERT_TRUE(knownAt(h.get<OccupancyLayer>("VisionObstacleLayer"), 1.025, 0.025, 6.033));
  EXPECT_GT(at(h.layer(), 1.025, 0.025, 6.033), 0.98);
}

// A teammate's report of an obstacle the robot maps already is the same obstacle seen from
// elsewhere, offset by two localisations: one in the cells behind what the own camera sees (which
// it cannot know), one beside a landmark pole every robot knows. Neither becomes a second
// obstacle; a report away from both is mapped.
TEST(SharedObstacleMapper, AReportOfAnObstacleTheRobotMapsIsLeftOut) {
  Harness h(Providers{{"VisionObstacleLayer", "VisionObstacleMapper"},
                      {"StaticObstacleLayer", "StaticObstacleMapper"},
                      {"SharedObstacleLayer", "SharedObstacleMapper"}});
  FieldPole pole;
  pole.position = {0.0, 1.5};
  pole.bands = {"yellow", "blue", "yellow"};
  h.get<FieldDimensions>().poles = {pole};
  h.pose().x = 0.0;
  h.pose().y = 0.0;
  // The own camera sees an obstacle's foot 1.5 m ahead; the ground behind it stays unknown.
  ObstacleScanline seen;
  seen.groundStart = {0.2, 0.0};
  seen.groundEnd = {1.5, 0.0};
  seen.endsOnObstacle = true;
  seen.endCovariance = Eigen::Matrix2d::Identity() * 0.03 * 0.03;
  h.get<ObstaclePercept>().scanlines = {seen};
  const Eigen::Matrix2d spread = Eigen::Matrix2d::Identity() * 0.1 * 0.1;
  h.mates() = {sender(5.0, {report(1.75, 0.05, spread), report(0.15, 1.6, spread), report(-1.0, -1.0, spread)})};
  for (const double t : {5.0, 5.033}) {  // the vision layer is USED: read as the last cycle left it
    h.get<ObstaclePercept>().time = t;
    h.cycle(t);
  }
  const double now = 5.033;
  ASSERT_GT(at(h.get<OccupancyLayer>("VisionObstacleLayer"), 1.5, 0.0, now), 0.7);
  ASSERT_FALSE(knownAt(h.get<OccupancyLayer>("VisionObstacleLayer"), 1.75, 0.05, now));
  EXPECT_FALSE(knownAt(h.layer(), 1.75, 0.05, now)) << "the report behind the own camera's obstacle";
  EXPECT_FALSE(knownAt(h.layer(), 0.15, 1.6, now)) << "the report beside the known pole";
  EXPECT_GT(at(h.layer(), -1.0, -1.0, now), 0.9);
}

TEST(SharedObstacleMapper, AFourthLayerOfTheFusionByOneParameter) {
  Harness h(Providers{{"SharedObstacleLayer", "SharedObstacleMapper"},
                      {"TeammateObstacleLayer", "TeammateObstacleMapper"},
                      {"ObstacleMap", "ObstacleMapFusion"},
                      {"ObstacleList", "ObstacleMapFusion"}},
            {{"ObstacleMapFusion", {{"layers", YAML::Load("[TeammateObstacleLayer, SharedObstacleLayer]")}}}});
  h.mates() = {sender(5.0, {report(-1.0, 0.5, Eigen::Matrix2d::Identity() * 0.0004)})};
  h.cycle(5.0);
  const ObstacleList& list = h.get<ObstacleList>();
  // The sender's own footprint and its report.
  ASSERT_EQ(list.obstacles.size(), 2U);
  int found = 0;
  for (const Obstacle& o : list.obstacles) {
    if ((o.centroid - Eigen::Vector2d(-1.0, 0.5)).norm() < 0.02) ++found;
    if ((o.centroid - Eigen::Vector2d(3.0, 2.0)).norm() < 0.02) ++found;
  }
  EXPECT_EQ(found, 2);
}
