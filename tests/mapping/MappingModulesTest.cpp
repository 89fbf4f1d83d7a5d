#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fovea/testing/Harness.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

namespace {

// A KidSize 2011 field (6 x 4 m, 0.7 m border) with its goal posts and landmark poles.
FieldDimensions testField() {
  FieldDimensions f;
  for (const double x : {-3.0, 3.0}) {
    FieldGoal g;
    g.leftPost = {x, x < 0 ? -0.75 : 0.75};
    g.rightPost = {x, x < 0 ? 0.75 : -0.75};
    g.postDiameter = 0.1;
    f.goals.push_back(g);
  }
  for (const double y : {-2.4, 2.4}) {
    FieldPole p;
    p.position = {0.0, y};
    p.diameter = 0.2;
    f.poles.push_back(p);
  }
  return f;
}

using fovea::testing::Parameters;
using fovea::testing::Providers;

// What the test writes in place of the platform, perception, localization and team communication.
fovea::testing::Platform inputs() {
  return fovea::testing::Platform()
      .clock(&FrameInfo::time)
      .provide<FieldDimensions>()
      .provide<ObstaclePercept>()
      .provide<RobotPose>()
      .provide<TeammateData>();
}

// A pipeline over the mapping modules on the 2011 field, with an exactly known pose.
class Harness : public fovea::testing::PipelineHarness {
 public:
  explicit Harness(const Providers& providers, const Parameters& parameters = {})
      : PipelineHarness(fovea::testing::makeConfig(providers, parameters), inputs()) {
    get<FieldDimensions>() = testField();
    pose().valid = true;
    pose().covariance.setZero();
  }
  /// One cycle at `time`, the percept stamped as from a new image of that time (VisionObstacleMapper
  /// stamps an image's scanlines once).
  void cycle(double time) {
    percept().time = time;
    PipelineHarness::cycle(time);
  }
  ObstaclePercept& percept() { return get<ObstaclePercept>(); }
  RobotPose& pose() { return get<RobotPose>(); }
  const OccupancyLayer& layer(const std::string& name) { return get<OccupancyLayer>(name); }
};

ObstacleScanline scanline(Eigen::Vector2d start, Eigen::Vector2d end, bool obstacle = false,
                          Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero()) {
  ObstacleScanline s;
  s.groundStart = start;
  s.groundEnd = end;
  s.endsOnObstacle = obstacle;
  s.endCovariance = covariance;
  return s;
}

double probabilityAt(const OccupancyLayer& layer, const Eigen::Vector2d& p, double now) {
  return layer.probability(layer.geometry.index(layer.geometry.cellOf(p)), now);
}

const Providers kVisionOnly = {{"VisionObstacleLayer", "VisionObstacleMapper"}};

TEST(VisionObstacleMapper, GridCoversFieldAndBorder) {
  Harness h(kVisionOnly);
  h.cycle(0.0);
  const fovea::GridGeometry& g = h.layer("VisionObstacleLayer").geometry;
  EXPECT_TRUE(g.origin().isApprox(Eigen::Vector2d(-3.7, -2.7)));
  EXPECT_EQ(g.columns(), 148);
  EXPECT_EQ(g.rows(), 108);
  EXPECT_DOUBLE_EQ(g.cellSize(), 0.05);
}

TEST(VisionObstacleMapper, MarksTheCellsAlongAFreeRay) {
  Harness h(kVisionOnly);
  h.percept().scanlines = {scanline({0.22, 0.01}, {2.02, 0.01})};
  h.cycle(1.0);
  const OccupancyLayer& layer = h.layer("VisionObstacleLayer");
  const fovea::GridGeometry& g = layer.geometry;
  const int row = g.cellOf(Eigen::Vector2d(0.0, 0.01)).y();
  int freeCells = 0;
  for (int column = 0; column < g.columns(); ++column) {
    const double x = g.centreOf({column, row}).x();
    const std::size_t i = g.index(column, row);
    if (x > 0.2 && x < 2.05) {
      EXPECT_TRUE(layer.known(i, 1.0)) << x;
      EXPECT_DOUBLE_EQ(layer.probability(i, 1.0), 0.0) << x;
      ++freeCells;
    } else {
      EXPECT_FALSE(layer.known(i, 1.0)) << x;
    }
    EXPECT_FALSE(layer.known(g.index(column, row + 1), 1.0));
    EXPECT_FALSE(layer.known(g.index(column, row - 1), 1.0));
  }
  EXPECT_EQ(freeCells, 37);  // cells 0.20-0.25 to 2.00-2.05
  // Not observed again: linear fade over the 4 s timeout, then unknown.
  EXPECT_NEAR(probabilityAt(layer, {1.0, 0.01}, 3.0), 0.25, 1e-6);
  EXPECT_DOUBLE_EQ(probabilityAt(layer, {1.0, 0.01}, 5.0), 0.5);
}

// The stamp's geometry, read off one frame with the paper's model (no freePrior), where a cell's
// p = 0.5 + w / 2 is its weight.
const Parameters kPaperModel = {{"VisionObstacleMapper", {{"freePrior", YAML::Node(0.0)}}}};

TEST(VisionObstacleMapper, ObstacleGaussianLandsInFieldCoordinatesForARotatedPose) {
  Harness h(kVisionOnly, kPaperModel);
  h.pose().x = 1.0;
  h.pose().y = -0.5;
  h.pose().theta = std::numbers::pi / 2;
  // Radial (robot x) sigma 0.1 m, lateral 0.05 m; 2 m straight ahead is field (1.0, 1.5), and the
  // radial axis now points along field y.
  const Eigen::Matrix2d robotCovariance = Eigen::Vector2d(0.01, 0.0025).asDiagonal();
  h.percept().scanlines = {scanline({0.2, 0.0}, {2.0, 0.0}, true, robotCovariance)};
  h.cycle(1.0);
  const OccupancyLayer& layer = h.layer("VisionObstacleLayer");
  const fovea::GridGeometry& g = layer.geometry;
  const Eigen::Vector2d mean(1.0, 1.5);
  const Eigen::Matrix2d fieldCovariance =
      Eigen::Matrix2d(Eigen::Vector2d(0.0025, 0.01).asDiagonal()) + Eigen::Matrix2d::Identity() * (0.05 * 0.05 / 12.0);
  const Eigen::Matrix2d information = fieldCovariance.inverse();
  int occupiedCells = 0;
  for (int row = 0; row < g.rows(); ++row) {
    for (int column = 0; column < g.columns(); ++column) {
      const Eigen::Vector2d c = g.centreOf({column, row});
      const double d2 = (c - mean).dot(information * (c - mean));
      if (d2 > 9.0) continue;
      // One observation with weight w: c_o = 0.5 + w/2, c_f = 0.5 - w/2, so p = 0.5 + w/2.
      ASSERT_NEAR(layer.probability(g.index(column, row), 1.0), 0.5 + 0.5 * std::exp(-0.5 * d2), 1e-5) << c.transpose();
      ++occupiedCells;
    }
  }
  EXPECT_GT(occupiedCells, 30);
  // Elongated along field y: 0.1 m along y is 1 sigma, along x 2 sigma.
  EXPECT_GT(probabilityAt(layer, mean + Eigen::Vector2d(0.0, 0.1), 1.0),
            probabilityAt(layer, mean + Eigen::Vector2d(0.1, 0.0), 1.0) + 0.1);
  // The free part of the ray runs along field y from (1.0, -0.3); near the robot it is free.
  EXPECT_DOUBLE_EQ(probabilityAt(layer, {1.0, 0.2}, 1.0), 0.0);
  EXPECT_FALSE(layer.known(g.index(g.cellOf(Eigen::Vector2d(2.0, 0.2))), 1.0));
}

TEST(VisionObstacleMapper, PoseCovarianceWidensTheEndpoint) {
  Harness narrow(kVisionOnly, kPaperModel);
  Harness wide(kVisionOnly, kPaperModel);
  wide.pose().covariance = Eigen::Vector3d(0.0, 0.0, 0.01).asDiagonal();  // 0.1 rad heading sigma
  const Eigen::Vector2d end(2.01, 0.01);
  for (Harness* h : {&narrow, &wide}) {
    h->percept().scanlines = {scanline({0.2, 0.01}, end, true, Eigen::Matrix2d::Identity() * 0.0004)};
    h->cycle(1.0);
  }
  // The heading error moves the endpoint sideways by theta * range: J = (-y, x) = (-0.01, 2.01).
  const Eigen::Vector2d jacobian(-0.01, 2.01);
  const Eigen::Matrix2d covariance =
      Eigen::Matrix2d::Identity() * (0.0004 + 0.05 * 0.05 / 12.0) + 0.01 * jacobian * jacobian.transpose();
  const Eigen::Vector2d side(2.01, 0.16);  // beyond 3 sigma without the heading noise
  const OccupancyLayer& n = narrow.layer("VisionObstacleLayer");
  EXPECT_FALSE(n.known(n.geometry.index(n.geometry.cellOf(side)), 1.0));
  const OccupancyLayer& w = wide.layer("VisionObstacleLayer");
  const Eigen::Vector2d centre = w.geometry.centreOf(w.geometry.cellOf(side));
  const double d2 = (centre - end).dot(covariance.inverse() * (centre - end));
  EXPECT_NEAR(probabilityAt(w, side, 1.0), 0.5 + 0.5 * std::exp(-0.5 * d2), 1e-5);
  EXPECT_GT(probabilityAt(w, side, 1.0), 0.75);
}

TEST(VisionObstacleMapper, OccupiedBeatsFreeAndEachCellChangesOncePerCycle) {
  Harness h(kVisionOnly);
  h.percept().scanlines = {
      scanline({0.225, 0.025}, {2.025, 0.025}, true, Eigen::Matrix2d::Identity() * 1e-4),  // at a cell centre
      scanline({0.225, 0.025}, {3.025, 0.025}),  // a ray passing through the obstacle cell
      scanline({0.225, 0.025}, {3.025, 0.025}),  // and the same ray again
  };
  h.cycle(1.0);
  const OccupancyLayer& layer = h.layer("VisionObstacleLayer");
  const fovea::GridGeometry& g = layer.geometry;
  const std::size_t obstacle = g.index(g.cellOf(Eigen::Vector2d(2.025, 0.025)));
  EXPECT_DOUBLE_EQ(layer.probability(obstacle, 1.0), 1.0);
  EXPECT_FLOAT_EQ(layer.cells[obstacle].free + layer.cells[obstacle].occupied, 1.0f);
  const std::size_t beyond = g.index(g.cellOf(Eigen::Vector2d(2.6, 0.025)));
  EXPECT_FLOAT_EQ(layer.cells[beyond].free, 1.0f);
  EXPECT_FLOAT_EQ(layer.cells[beyond].occupied, 0.0f);
  // Next cycle: the obstacle is seen again and accumulates.
  h.cycle(1.033);
  EXPECT_FLOAT_EQ(layer.cells[obstacle].free + layer.cells[obstacle].occupied, 2.0f);
}

// A walker's feet below the image: the scanline says "an obstacle between the robot's body
// (0.12 m) and the bottom row's ground (0.52 m)". The evidence lies along that segment, peaked in
// its middle, frees nothing on it, and claims nothing beyond its ends. Read off with the paper's
// model (kPaperModel), as the stamp's geometry above.
TEST(VisionObstacleMapper, AFootBelowTheImageIsStampedAlongItsSegment) {
  Harness h(kVisionOnly, kPaperModel);
  ObstacleScanline s = scanline({0.525, 0.025}, {0.525, 0.025}, true, Eigen::Vector2d(4e-4, 1e-4).asDiagonal());
  s.footBelowImage = true;
  s.groundNear = {0.125, 0.025};
  h.percept().scanlines = {s};
  h.cycle(1.0);
  const OccupancyLayer& layer = h.layer("VisionObstacleLayer");
  const fovea::GridGeometry& g = layer.geometry;
  // The segment's middle, 0.325 m, is certain; its ends are undecided evidence, nothing is free.
  EXPECT_NEAR(probabilityAt(layer, {0.325, 0.025}, 1.0), 1.0, 1e-3);
  for (double x = 0.125; x < 0.53; x += 0.05) {
    const std::size_t i = g.index(g.cellOf(Eigen::Vector2d(x, 0.025)));
    EXPECT_TRUE(layer.known(i, 1.0)) << x;
    EXPECT_GE(layer.probability(i, 1.0), 0.5) << x;
  }
  EXPECT_GT(probabilityAt(layer, {0.325, 0.025}, 1.0), probabilityAt(layer, {0.525, 0.025}, 1.0) + 0.2);
  EXPECT_GT(probabilityAt(layer, {0.225, 0.025}, 1.0), 0.7);  // a planner keeps out of it
  EXPECT_GT(probabilityAt(layer, {0.425, 0.025}, 1.0), 0.7);
  // Nothing beyond the ends: the Gaussian's tails along the line of sight are cut off there.
  for (const double x : {0.025, 0.075, 0.575, 0.625})
    EXPECT_FALSE(layer.known(g.index(g.cellOf(Eigen::Vector2d(x, 0.025))), 1.0)) << x;
  // The same scanline with its foot seen (the old reading of it) is stamped at the bottom row.
  Harness seen(kVisionOnly, kPaperModel);
  ObstacleScanline foot = s;
  foot.footBelowImage = false;
  foot.groundNear = foot.groundEnd;
  seen.percept().scanlines = {foot};
  seen.cycle(1.0);
  const OccupancyLayer& seenLayer = seen.layer("VisionObstacleLayer");
  EXPECT_NEAR(probabilityAt(seenLayer, {0.525, 0.025}, 1.0), 1.0, 1e-3);
  EXPECT_FALSE(seenLayer.known(g.index(g.cellOf(Eigen::Vector2d(0.325, 0.025))), 1.0));
  // The foot, once seen there, then below the image: the obstacle mapped on the segment explains
  // it, nothing is added (the cell only fades with the time since it was seen) and no phantom
  // appears between it and the robot.
  seen.percept().scanlines = {s};
  for (int k = 1; k <= 10; ++k) seen.cycle(1.0 + 0.033 * k);
  EXPECT_NEAR(probabilityAt(seenLayer, {0.525, 0.025}, 1.33), 0.5 + 0.5 * (1.0 - 0.33 / 4.0), 1e-3);
  EXPECT_FALSE(seenLayer.known(g.index(g.cellOf(Eigen::Vector2d(0.325, 0.025))), 1.33));
  // Three seconds after the last look the foot's cell has faded to 0.625, below 0.7, and still
  // explains the segment: the fading says how current the evidence is, not that nothing was seen.
  seen.cycle(4.0);
  EXPECT_NEAR(probabilityAt(seenLayer, {0.525, 0.025}, 4.0), 0.625, 1e-3);
  EXPECT_FALSE(seenLayer.known(g.index(g.cellOf(Eigen::Vector2d(0.325, 0.025))), 4.0));
  // Without that rule the segment is stamped, and still its undecided rim does not wear the foot
  // down (ten rim updates of (0.62, 0.38) would take it to 0.65, below a planner's 0.7).
  Harness always(kVisionOnly,
                 {{"VisionObstacleMapper", {{"explainedOccupancy", YAML::Node(1.0)}, {"freePrior", YAML::Node(0.0)}}}});
  always.percept().scanlines = {foot};
  always.cycle(1.0);
  always.percept().scanlines = {s};
  for (int k = 1; k <= 10; ++k) always.cycle(1.0 + 0.033 * k);
  const OccupancyLayer& alwaysLayer = always.layer("VisionObstacleLayer");
  EXPECT_GT(probabilityAt(alwaysLayer, {0.525, 0.025}, 1.33), 0.95);
  EXPECT_GT(probabilityAt(alwaysLayer, {0.325, 0.025}, 1.33), 0.95);
}

// A body 0.4 m ahead, its front mapped while its foot was in view, then filling the bottom of the
// image over three neighbouring columns: the middle column's segment meets the mapped front (0.43
// m from the robot), the outer ones (the body's sides) pass beside it. The run is one body: the
// middle adds nothing, and the sides' feet are no nearer than its front, so their segments start
// at 0.43 m; from the robot's body on, their middles (0.33 m) would be a phantom between the body
// and the robot. A column between them that saw the ground splits the run: the left side is then
// a foot of its own, anywhere from the robot's body on.
TEST(VisionObstacleMapper, ARunOfFeetBelowTheImageStartsAtTheBodyItsMiddleMeets) {
  const Eigen::Matrix2d covariance = Eigen::Vector2d(4e-4, 1e-4).asDiagonal();
  auto below = [&](Eigen::Vector2d end) {
    ObstacleScanline s = scanline(end, end, true, covariance);
    s.footBelowImage = true;
    s.groundNear = {0.125, 0.025};
    return s;
  };
  const std::vector<ObstacleScanline> run = {below({0.525, 0.175}), below({0.525, 0.025}), below({0.525, -0.125})};
  const Eigen::Vector2d leftMiddle(0.325, 0.1);
  const Eigen::Vector2d rightMiddle(0.325, -0.05);
  for (const bool split : {false, true}) {
    Harness h(kVisionOnly, kPaperModel);
    h.percept().scanlines = {scanline({0.125, 0.025}, {0.425, 0.025}, true, covariance)};
    h.cycle(1.0);
    const OccupancyLayer& layer = h.layer("VisionObstacleLayer");
    const fovea::GridGeometry& g = layer.geometry;
    ASSERT_GT(probabilityAt(layer, {0.425, 0.025}, 1.0), 0.95);
    ASSERT_FALSE(layer.known(g.index(g.cellOf(leftMiddle)), 1.0));
    std::vector<ObstacleScanline> percept = run;
    // A column between the middle and the left side that saw the carpet up to a foot beyond.
    if (split) percept.insert(percept.begin() + 1, scanline({0.6, 0.12}, {0.9, 0.2}, true, covariance));
    h.percept().scanlines = percept;
    h.cycle(1.033);
    EXPECT_EQ(layer.known(g.index(g.cellOf(leftMiddle)), 1.033), split) << split;
    if (split) {
      EXPECT_GT(probabilityAt(layer, leftMiddle, 1.033), 0.7);
    }
    EXPECT_FALSE(layer.known(g.index(g.cellOf(rightMiddle)), 1.033)) << split;
    EXPECT_FALSE(layer.known(g.index(g.cellOf(Eigen::Vector2d(0.375, -0.075))), 1.033)) << split;
    EXPECT_GT(probabilityAt(layer, {0.47, -0.104}, 1.033), 0.6) << split;  // the right side, beyond the front
    EXPECT_GT(probabilityAt(layer, {0.425, 0.025}, 1.033), 0.95);
  }
}

TEST(VisionObstacleMapper, NonFinitePerceptsAreSkippedAndCounted) {
  Harness h(kVisionOnly);
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Matrix2d badCovariance = Eigen::Matrix2d::Identity() * 0.01;
  badCovariance(1, 0) = inf;
  h.percept().scanlines = {
      scanline({0.2, 0.01}, {nan, 0.01}),
      scanline({inf, 0.01}, {1.0, 0.01}),
      scanline({0.2, 0.01}, {1.0, 0.5}, true, badCovariance),
      scanline({0.2, 0.01}, {1.0, 0.5}, true, Eigen::Matrix2d::Identity() * 4.0),  // 2 m sigma: implausible
      scanline({0.21, -1.01}, {1.01, -1.01}),                                      // the one good scanline
  };
  h.cycle(1.0);
  const OccupancyLayer& layer = h.layer("VisionObstacleLayer");
  EXPECT_EQ(layer.rejectedObservations, 4u);
  std::size_t observed = 0;
  for (std::size_t i = 0; i < layer.cells.size(); ++i) {
    ASSERT_TRUE(std::isfinite(layer.cells[i].free) && std::isfinite(layer.cells[i].occupied));
    if (layer.observed(i)) ++observed;
  }
  EXPECT_EQ(observed, 17u);  // only the good ray's cells, 0.20 to 1.05
}

TEST(VisionObstacleMapper, InvalidPoseChangesNothing) {
  Harness h(kVisionOnly);
  h.pose().valid = false;
  h.percept().scanlines = {scanline({0.21, 0.01}, {2.01, 0.01})};
  h.cycle(1.0);
  h.pose().valid = true;
  h.pose().x = std::nan("");
  h.cycle(1.033);
  const OccupancyLayer& layer = h.layer("VisionObstacleLayer");
  for (std::size_t i = 0; i < layer.cells.size(); ++i) ASSERT_FALSE(layer.observed(i));
}

TEST(VisionObstacleMapper, OctoMapRuleVariant) {
  Harness h(kVisionOnly, {{"VisionObstacleMapper",
                           {{"updateRule", YAML::Node("octomap")}, {"reliabilityTimeout", YAML::Node(0.0)}}}});
  h.percept().scanlines = {scanline({0.21, 0.01}, {2.01, 0.01}, true, Eigen::Matrix2d::Identity() * 1e-4)};
  h.cycle(1.0);
  const OccupancyLayer& layer = h.layer("VisionObstacleLayer");
  EXPECT_EQ(layer.model, OccupancyLayer::Model::logOdds);
  EXPECT_NEAR(probabilityAt(layer, {1.0, 0.01}, 1.0), 0.4, 1e-6);  // one miss
  for (int k = 1; k < 20; ++k) h.cycle(1.0 + 0.033 * k);
  EXPECT_NEAR(probabilityAt(layer, {1.0, 0.01}, 100.0), 0.12, 1e-5);  // clamped, never decays
  EXPECT_GT(probabilityAt(layer, {2.01, 0.01}, 100.0), 0.95);
}

TEST(VisionObstacleMapper, RejectsAnUnknownUpdateRule) {
  EXPECT_EQ(fovea::testing::configError([] {
              Harness(kVisionOnly, {{"VisionObstacleMapper", {{"updateRule", YAML::Node("bayes")}}}});
            }),
            "test: module 'VisionObstacleMapper': updateRule 'bayes' is unknown (expected 'counting' or 'octomap')");
}

TEST(StaticObstacleMapper, MarksPostsAndPolesAndNothingElse) {
  Harness h(Providers{{"StaticObstacleLayer", "StaticObstacleMapper"}});
  h.cycle(0.0);
  const OccupancyLayer& layer = h.layer("StaticObstacleLayer");
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(-3.0, 0.75), Eigen::Vector2d(3.0, -0.75), Eigen::Vector2d(0.0, 2.4)}) {
    EXPECT_DOUBLE_EQ(probabilityAt(layer, p, 1e4), 1.0) << p.transpose();  // never decays
  }
  EXPECT_FALSE(layer.known(layer.geometry.index(layer.geometry.cellOf(Eigen::Vector2d(0.0, 0.0))), 0.0));
  EXPECT_FALSE(layer.known(layer.geometry.index(layer.geometry.cellOf(Eigen::Vector2d(-3.0, 0.9))), 0.0));
  std::size_t occupied = 0;
  for (std::size_t i = 0; i < layer.cells.size(); ++i)
    if (layer.known(i, 0.0)) ++occupied;
  // Centres within 0.05 m of a post (posts on cell corners: 4 cells each) and 0.1 m of a pole
  // (pole axes on cell corners: the 12 centres within 0.1 m).
  EXPECT_EQ(occupied, 4u * 4u + 2u * 12u);
}

TEST(TeammateObstacleMapper, FootprintFadesWithMessageAge) {
  Harness h(Providers{{"TeammateObstacleLayer", "TeammateObstacleMapper"}});
  TeammateData::Teammate t;
  t.playerNumber = 2;
  t.poseKnown = true;
  t.x = 1.025;
  t.y = 1.025;
  t.timeOfLastMessage = 10.0;
  h.get<TeammateData>().teammates = {t};
  h.cycle(10.0);
  const OccupancyLayer& layer = h.layer("TeammateObstacleLayer");
  EXPECT_DOUBLE_EQ(probabilityAt(layer, {1.025, 1.025}, 10.0), 1.0);
  // 0.1 m away with footprint sigma 0.1 m: w = exp(-0.5), p = 0.5 + w / 2.
  EXPECT_NEAR(probabilityAt(layer, {1.125, 1.025}, 10.0), 0.5 + 0.5 * std::exp(-0.5), 1e-5);
  EXPECT_FALSE(layer.known(layer.geometry.index(layer.geometry.cellOf(Eigen::Vector2d(1.3, 1.025))), 10.0));
  // One second later (half the 2 s fade): p = 0.5 + w / 2 * r.
  h.cycle(11.0);
  EXPECT_NEAR(probabilityAt(layer, {1.025, 1.025}, 11.0), 0.75, 1e-6);
  // A moved, penalised teammate leaves nothing behind.
  h.get<TeammateData>().teammates[0].state = TeammateData::State::penalised;
  h.cycle(11.033);
  for (std::size_t i = 0; i < layer.cells.size(); ++i) ASSERT_FALSE(layer.observed(i));
}

const Providers kFused = {{"VisionObstacleLayer", "VisionObstacleMapper"},
                          {"StaticObstacleLayer", "StaticObstacleMapper"},
                          {"ObstacleMap", "ObstacleMapFusion"},
                          {"ObstacleList", "ObstacleMapFusion"}};

TEST(ObstacleMapFusion, MaximumOverKnownCellsAndUnknownNeverOverrides) {
  Harness h(kFused);
  // Vision sees free space straight through the right goal post at (3.0, -0.75) and beyond.
  h.percept().scanlines = {scanline({2.0, -0.7}, {3.5, -0.7})};
  h.cycle(1.0);
  const ObstacleMap& map = h.get<ObstacleMap>();
  auto at = [&](double x, double y) { return map.geometry.index(map.geometry.cellOf(Eigen::Vector2d(x, y))); };
  EXPECT_EQ(map.geometry, h.layer("VisionObstacleLayer").geometry);
  // Static post (p = 1) against vision's free (p = 0): the maximum.
  EXPECT_FLOAT_EQ(map.probability[at(2.975, -0.725)], 1.0f);
  EXPECT_EQ(map.known[at(2.975, -0.725)], 1);
  // Only vision knows the cell: its free estimate stands (the static layer's unknown has no say).
  EXPECT_FLOAT_EQ(map.probability[at(2.5, -0.7)], 0.0f);
  EXPECT_EQ(map.known[at(2.5, -0.7)], 1);
  // Nobody knows the cell.
  EXPECT_FLOAT_EQ(map.probability[at(0.0, 0.0)], 0.5f);
  EXPECT_EQ(map.known[at(0.0, 0.0)], 0);
  // After the vision evidence expired, the post is still there.
  h.percept().scanlines.clear();
  h.cycle(6.0);
  EXPECT_FLOAT_EQ(map.probability[at(2.5, -0.7)], 0.5f);
  EXPECT_FLOAT_EQ(map.probability[at(2.975, -0.725)], 1.0f);
}

TEST(ObstacleMapFusion, ExtractsConnectedObstacles) {
  Harness h(kFused);
  const Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity() * 0.0009;  // 3 cm sigma
  h.percept().scanlines = {scanline({0.2, 0.0}, {1.513, 0.412}, true, covariance),
                           scanline({0.2, 0.0}, {1.0, -1.2}, true, covariance)};
  // A third of a second: with the mapper's freePrior the narrow stamps' neighbour cells
  // (w of about 0.5) cross 0.7 after 8 frames (c_o / (c_f + c_o + 0.5) > 0.7).
  for (int k = 0; k < 10; ++k) h.cycle(1.0 + 0.033 * k);
  const ObstacleList& list = h.get<ObstacleList>();
  // 4 goal posts, 2 poles, 2 vision obstacles.
  ASSERT_EQ(list.obstacles.size(), 8u);
  int found = 0;
  for (const Obstacle& o : list.obstacles) {
    EXPECT_GE(o.maxProbability, 0.7);
    EXPECT_LE(o.min.x(), o.centroid.x());
    EXPECT_GE(o.max.x(), o.centroid.x());
    for (const Eigen::Vector2d& truth : {Eigen::Vector2d(1.513, 0.412), Eigen::Vector2d(1.0, -1.2)}) {
      if ((o.centroid - truth).norm() < 0.1) {
        ++found;
        EXPECT_LT((o.centroid - truth).norm(), 0.02) << o.centroid.transpose();
        EXPECT_GT(o.cellCount, 1);
        EXPECT_GT(o.covariance.determinant(), 0.0);
        EXPECT_LT(std::sqrt(o.covariance(0, 0)), 0.06);
      }
    }
    if (std::abs(o.centroid.x() - 3.0) < 0.01 && std::abs(o.centroid.y() - 0.75) < 0.01) {
      EXPECT_EQ(o.cellCount, 4);
      EXPECT_TRUE(o.min.isApprox(Eigen::Vector2d(2.95, 0.70), 1e-9));
      EXPECT_TRUE(o.max.isApprox(Eigen::Vector2d(3.05, 0.80), 1e-9));
    }
  }
  EXPECT_EQ(found, 2);
}

// What the camera reports of a robot (radius 0.12 m) whose centre is `centre` in the robot frame,
// seen from the origin: scanlines every 0.02 m across it, ending on the body's near side with the
// covariance of the camera's angular uncertainty (REFERENCE: a camera 0.55 m up, 0.02 rad of tilt,
// 0.04 rad of pan). The outer 0.04 m on either side end free there: ObstaclePerceptor's side
// probe takes a column that meets the body's steep side for a side, not a foot. With `noise`, the
// frame's camera error moves the ends: one draw per call, shared by all scanlines, of a quarter of
// those sigmas (0.005 rad of tilt: about 2 px at 640 px over 80 degrees; the simulated dd2010's
// camera pose is exact but for the foot row's pixel jitter). Frame-to-frame errors of a whole
// sigma give a robot 2 m away two hills in the map as deep as a neighbour's (docs/mapping.md).
std::vector<ObstacleScanline> robotSeenFromOrigin(const Eigen::Vector2d& centre, std::mt19937* noise = nullptr) {
  constexpr double kRadius = 0.12;
  constexpr double kHeight = 0.55;
  constexpr double kTilt = 0.02;
  constexpr double kPan = 0.04;
  const double d = centre.norm();
  const double bearing = std::atan2(centre.y(), centre.x());
  const double radial = kHeight / std::tan(std::atan(kHeight / d) - kTilt) - d;
  const double lateral = std::tan(kPan) * d;
  std::normal_distribution<double> gauss;
  const double tiltError = noise ? 0.25 * gauss(*noise) : 0.0;  // in sigmas
  const double panError = noise ? 0.25 * kPan * gauss(*noise) : 0.0;
  std::vector<ObstacleScanline> out;
  for (double offset = -kRadius + 0.01; offset < kRadius; offset += 0.02) {
    const double angle = bearing + std::asin(offset / d);
    const Eigen::Vector2d ray(std::cos(angle), std::sin(angle));
    const double along = ray.dot(centre);
    const double across2 = centre.squaredNorm() - along * along;
    const double reach = along - std::sqrt(kRadius * kRadius - across2);
    const Eigen::Vector2d seen(std::cos(angle + panError), std::sin(angle + panError));
    const Eigen::Vector2d end = (reach + radial * tiltError) * seen;
    Eigen::Matrix2d rotation;
    rotation << ray.x(), -ray.y(), ray.y(), ray.x();
    const Eigen::Matrix2d covariance =
        rotation * Eigen::Vector2d(radial * radial, lateral * lateral).asDiagonal() * rotation.transpose();
    out.push_back(scanline(0.2 * seen, end, std::abs(offset) < kRadius - 0.04, covariance));
  }
  return out;
}

// configs/default.yaml's fusion settings, with `changes` on top.
Parameters defaultFusion(std::map<std::string, YAML::Node> changes = {}) {
  std::map<std::string, YAML::Node> fusion = {{"separateLayers", YAML::Load("[StaticObstacleLayer]")},
                                              {"coreDepth", YAML::Node(0.08)}};
  for (const auto& [key, value] : changes) fusion[key] = value;
  return {{"ObstacleMapFusion", fusion}, {"VisionObstacleMapper", {{"evidenceLimit", YAML::Node(10.0)}}}};
}

// The obstacles whose centroids lie within `radius` of `point`.
std::vector<Obstacle> obstaclesNear(const ObstacleList& list, const Eigen::Vector2d& point, double radius) {
  std::vector<Obstacle> near;
  for (const Obstacle& o : list.obstacles)
    if ((o.centroid - point).norm() < radius) near.push_back(o);
  return near;
}

TEST(ObstacleMapFusion, TwoRobotsSideBySideAreTwoObstaclesWhereTheyStand) {
  for (const double gap : {0.3, 0.4, 0.5}) {
    SCOPED_TRACE(gap);
    const std::vector<Eigen::Vector2d> robots = {{1.5, 0.5 * gap}, {1.5, -0.5 * gap}};
    auto run = [&](double coreDepth) {
      Harness h(kFused, defaultFusion({{"coreDepth", YAML::Node(coreDepth)}}));
      for (const Eigen::Vector2d& r : robots)
        for (const ObstacleScanline& s : robotSeenFromOrigin(r)) h.percept().scanlines.push_back(s);
      for (int k = 0; k < 10; ++k) h.cycle(1.0 + 0.033 * k);
      return obstaclesNear(h.get<ObstacleList>(), {1.5, 0.0}, 0.6);
    };
    // At 0.3 m the stamps form one region: with one obstacle per region the pair is one obstacle
    // between them.
    if (gap < 0.35) {
      ASSERT_EQ(run(0.0).size(), 1u);
    }
    const std::vector<Obstacle> split = run(0.08);
    ASSERT_EQ(split.size(), 2u);
    for (const Eigen::Vector2d& r : robots) {
      const auto nearest = std::min_element(split.begin(), split.end(), [&](const Obstacle& a, const Obstacle& b) {
        return (a.centroid - r).norm() < (b.centroid - r).norm();
      });
      // Across the line of sight within a cell of the centre; along it on the near side the
      // camera sees, within the body's radius.
      EXPECT_NEAR(nearest->centroid.y(), r.y(), 0.05) << nearest->centroid.transpose();
      EXPECT_LT((nearest->centroid - r).norm(), 0.12 + 0.05) << nearest->centroid.transpose();
    }
  }
}

TEST(ObstacleMapFusion, OneRobotStaysOneObstacle) {
  // Near and far, the endpoints drawn anew every cycle from their covariance: the bumps of a
  // noisy stamp never split it.
  std::mt19937 noise(7);
  for (const Eigen::Vector2d& robot :
       {Eigen::Vector2d(1.0, 0.3), Eigen::Vector2d(2.0, -0.5), Eigen::Vector2d(2.7, 0.0)}) {
    SCOPED_TRACE(robot.transpose());
    Harness h(kFused, defaultFusion());
    for (int k = 0; k < 60; ++k) {
      h.percept().scanlines = robotSeenFromOrigin(robot, &noise);
      h.cycle(1.0 + 0.033 * k);
      if (k == 0) continue;  // with a freePrior one frame is no obstacle yet
      const std::vector<Obstacle> near = obstaclesNear(h.get<ObstacleList>(), robot, 0.6);
      ASSERT_EQ(near.size(), 1u) << "cycle " << k;
      EXPECT_LT((near[0].centroid - robot).norm(), 0.3);
    }
  }
}

// A robot seen in one frame only (a partial robot at the image's border, a shadow) and then never
// again: its cells lie outside the view, no ray frees them, only the reliability decay lets them go.
TEST(VisionObstacleMapper, OneFrameOfAFalseRobotIsNoObstacle) {
  const Eigen::Vector2d robot(1.2, 0.9);
  auto listedCycles = [&](const Parameters& parameters) {
    Harness h(kFused, parameters);
    int listed = 0;
    for (int k = 0; k < 150; ++k) {
      h.percept().scanlines = k == 0 ? robotSeenFromOrigin(robot) : std::vector<ObstacleScanline>{};
      h.cycle(1.0 + 0.033 * k);
      if (!obstaclesNear(h.get<ObstacleList>(), robot, 0.6).empty()) ++listed;
    }
    return listed;
  };
  // With the free prior c_0 = 0.5: never an obstacle.
  EXPECT_EQ(listedCycles({{"VisionObstacleMapper", {{"freePrior", YAML::Node(0.5)}}}}), 0);
  Parameters prior = defaultFusion();
  prior["VisionObstacleMapper"]["freePrior"] = YAML::Node(0.5);
  EXPECT_EQ(listedCycles(prior), 0);
  // The module's default, the paper's counting model: an obstacle for 2.4 s (until r = 0.4), 73 cycles.
  EXPECT_EQ(listedCycles({}), 73);
}

// A dropped frame hands the pipeline the previous image again, with that image's time: its
// scanlines must not count as a second view (with the prior, a second view would list the robot).
TEST(VisionObstacleMapper, ARepeatedImageIsStampedOnce) {
  const Eigen::Vector2d robot(1.2, 0.9);
  Parameters prior = defaultFusion();
  prior["VisionObstacleMapper"]["freePrior"] = YAML::Node(0.5);
  Harness h(kFused, prior);
  h.percept().scanlines = robotSeenFromOrigin(robot);
  h.cycle(1.0);
  const std::vector<OccupancyCell> once = h.layer("VisionObstacleLayer").cells;
  h.PipelineHarness::cycle(1.033);  // the same percept, still stamped 1.0
  const OccupancyLayer& layer = h.layer("VisionObstacleLayer");
  ASSERT_EQ(layer.cells.size(), once.size());
  for (std::size_t i = 0; i < once.size(); ++i) {
    ASSERT_EQ(layer.cells[i].occupied, once[i].occupied) << "cell " << i;
    ASSERT_EQ(layer.cells[i].free, once[i].free) << "cell " << i;
  }
  EXPECT_TRUE(obstaclesNear(h.get<ObstacleList>(), robot, 0.6).empty());
  h.cycle(1.066);  // the next image sees it again: two views, an obstacle
  EXPECT_FALSE(obstaclesNear(h.get<ObstacleList>(), robot, 0.6).empty());
}

// A robot that is there: listed from the second frame on where the cells were unknown, and
// within 14 frames (0.46 s) where the camera had seen the floor free for seconds (the evidence
// limit of configs/default.yaml; 13 frames without the prior, the default).
TEST(VisionObstacleMapper, ConsistentFramesAreAnObstacleWithinCycles) {
  const Eigen::Vector2d robot(1.5, 0.3);
  auto firstListed = [&](const Parameters& parameters, int freeFrames) {
    Harness h(kFused, parameters);
    const double bearing = std::atan2(robot.y(), robot.x());
    for (int k = 0; k < freeFrames; ++k) {
      h.percept().scanlines.clear();
      for (double b = bearing - 0.15; b < bearing + 0.15; b += 0.01)
        h.percept().scanlines.push_back(
            scanline({0.2 * std::cos(b), 0.2 * std::sin(b)}, {3.0 * std::cos(b), 3.0 * std::sin(b)}));
      h.cycle(1.0 + 0.033 * k);
    }
    for (int k = 0; k < 60; ++k) {
      h.percept().scanlines = robotSeenFromOrigin(robot);
      h.cycle(1.0 + 0.033 * (freeFrames + k));
      const std::vector<Obstacle> near = obstaclesNear(h.get<ObstacleList>(), robot, 0.3);
      if (!near.empty()) return k + 1;
    }
    return -1;
  };
  Parameters prior = defaultFusion();
  prior["VisionObstacleMapper"]["freePrior"] = YAML::Node(0.5);
  EXPECT_EQ(firstListed({{"VisionObstacleMapper", {{"freePrior", YAML::Node(0.5)}}}}, 0), 2);
  EXPECT_EQ(firstListed(prior, 0), 2);
  EXPECT_EQ(firstListed(prior, 60), 14);
  // The module's default, the paper's model (with configs/default.yaml's evidence limit).
  EXPECT_EQ(firstListed(defaultFusion(), 0), 1);
  EXPECT_EQ(firstListed(defaultFusion(), 60), 13);
}

TEST(ObstacleMapFusion, ARobotBesideAPostIsAnObstacleOfItsOwn) {
  // The robot's side 0.04 m from the post at (3, 0.75): the stamps of its near side, 2.9 m away,
  // reach over the post.
  const Eigen::Vector2d post(3.0, 0.75);
  const Eigen::Vector2d robot(2.88, 0.87);
  auto run = [&](const char* separate) {
    Harness h(kFused, defaultFusion({{"separateLayers", YAML::Load(separate)}}));
    h.percept().scanlines = robotSeenFromOrigin(robot);
    for (int k = 0; k < 10; ++k) h.cycle(1.0 + 0.033 * k);
    return obstaclesNear(h.get<ObstacleList>(), post, 0.6);
  };
  const std::vector<Obstacle> joined = run("[]");
  ASSERT_EQ(joined.size(), 1u);
  const std::vector<Obstacle> apart = run("[StaticObstacleLayer]");
  ASSERT_EQ(apart.size(), 2u);
  const auto postFirst = (apart[0].centroid - post).norm() < (apart[1].centroid - post).norm();
  const Obstacle& atPost = apart[postFirst ? 0 : 1];
  const Obstacle& atRobot = apart[postFirst ? 1 : 0];
  // The post exactly as the field has it, its four cells; the robot within its radius (plus a cell).
  EXPECT_LT((atPost.centroid - post).norm(), 1e-9) << atPost.centroid.transpose();
  EXPECT_EQ(atPost.cellCount, 4);
  EXPECT_LT((atRobot.centroid - robot).norm(), 0.12 + 0.05) << atRobot.centroid.transpose();
  EXPECT_EQ(atPost.cellCount + atRobot.cellCount, joined[0].cellCount);
}

TEST(ObstacleMapFusion, SeparateLayersMustBeFused) {
  try {
    Harness h(kFused, {{"ObstacleMapFusion", {{"separateLayers", YAML::Load("[TeammateObstacleLayer]")}}}});
    h.cycle(0.0);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(
        std::string(e.what()).find("'separateLayers' names 'TeammateObstacleLayer', which 'layers' does not fuse"),
        std::string::npos)
        << e.what();
  }
}

TEST(ObstacleMapFusion, RequiresOneGeometry) {
  Harness h(kFused, {{"StaticObstacleMapper", {{"cellSize", YAML::Node(0.1)}}}});
  try {
    h.cycle(0.0);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(
        std::string(e.what()).find("layer 'StaticObstacleLayer' has 74 x 54 cells of 0.1 m from (-3.7, -2.7), but "
                                   "'VisionObstacleLayer' has 148 x 108 cells of 0.05 m from (-3.7, -2.7); fused "
                                   "layers need the same field and cellSize"),
        std::string::npos)
        << e.what();
  }
}

TEST(ObstacleMapFusion, LayersComeFromTheParameter) {
  Harness h(Providers{{"TeammateObstacleLayer", "TeammateObstacleMapper"},
                      {"ObstacleMap", "ObstacleMapFusion"},
                      {"ObstacleList", "ObstacleMapFusion"}},
            {{"ObstacleMapFusion", {{"layers", YAML::Load("[TeammateObstacleLayer]")}}}});
  TeammateData::Teammate t;
  t.poseKnown = true;
  t.x = -1.0;
  t.y = 0.5;
  t.timeOfLastMessage = 0.0;
  h.get<TeammateData>().teammates = {t};
  h.cycle(0.0);
  const ObstacleList& list = h.get<ObstacleList>();
  ASSERT_EQ(list.obstacles.size(), 1u);
  EXPECT_LT((list.obstacles[0].centroid - Eigen::Vector2d(-1.0, 0.5)).norm(), 0.01);
}

}  // namespace
