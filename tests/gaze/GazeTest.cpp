#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "FieldLoader.h"
#include "SimulatedWorld.h"
#include "fovea/math/Angle.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/HeadKinematics.h"
#include "fovea/testing/Harness.h"
#include "representations/behavior/EntropyMap.h"
#include "representations/behavior/GazeCandidates.h"
#include "representations/behavior/HeadMotionRequest.h"
#include "representations/behavior/Path.h"
#include "representations/behavior/RobotRole.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/RobotDescription.h"
#include "representations/platform/WalkRequest.h"

namespace {

using fovea::testing::ModuleHarness;
using fovea::testing::Platform;
using Values = std::map<std::string, YAML::Node>;

/// The test sets FrameInfo's time each cycle, as the platform would.
Platform clocked() { return Platform().clock(&FrameInfo::time); }

/// A 9 x 6 m field's carpet (1 m border) at 5 cm, every cell at probability p.
ObstacleMap uniformMap(float p) {
  ObstacleMap m;
  m.geometry = fovea::GridGeometry({-5.5, -4.0}, 0.05, 220, 160);
  m.probability.assign(m.geometry.cellCount(), p);
  m.known.assign(m.geometry.cellCount(), p == 0.5f ? 0 : 1);
  return m;
}

RobotPose certainPose(double x = 0.0, double y = 0.0, double theta = 0.0) {
  RobotPose pose;
  pose.x = x;
  pose.y = y;
  pose.theta = theta;
  pose.covariance = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
  pose.positionEigenvalues = {1e-4, 1e-4};
  pose.valid = true;
  return pose;
}

/// Beyond what EntropyMapProvider requires, the camera's size it uses.
Platform entropyInputs() { return clocked().provide<CameraInfo>(); }

TEST(Entropy, EquationTwo) {
  EXPECT_DOUBLE_EQ(shannonEntropy(0.5), 1.0);
  EXPECT_DOUBLE_EQ(shannonEntropy(0.0), 0.0);
  EXPECT_DOUBLE_EQ(shannonEntropy(1.0), 0.0);
  EXPECT_NEAR(shannonEntropy(0.25), shannonEntropy(0.75), 1e-12);
  EXPECT_NEAR(shannonEntropy(0.25), 0.8112781244591328, 1e-12);
  EXPECT_DOUBLE_EQ(shannonEntropy(std::nan("")), 0.0);
}

/// The occupancy entropy alone: striker factors 1 and no path term.
Values occupancyOnly() {
  return {{"pathGain", YAML::Node(0.0)},
          {"roleFactors", YAML::Load("{goalie: [0.6, 0.6, 1.5], striker: [1, 1, 1], defender: [1.2, 0.8, 0.8]}")}};
}

TEST(EntropyMapProvider, OccupancyEntropyPerCell) {
  ModuleHarness h("EntropyMapProvider", occupancyOnly(), entropyInputs());
  ObstacleMap map = uniformMap(0.5f);
  const fovea::CellIndex free(10, 10), occupied(20, 10), quarter(30, 10), corrupt(40, 10);
  map.probability[map.geometry.index(free)] = 0.0f;
  map.probability[map.geometry.index(occupied)] = 1.0f;
  map.probability[map.geometry.index(quarter)] = 0.25f;
  map.probability[map.geometry.index(corrupt)] = std::nanf("");
  h.get<ObstacleMap>() = map;
  h.get<RobotPose>() = certainPose();
  h.cycle(0.0);
  const EntropyMap& e = h.get<EntropyMap>();
  ASSERT_EQ(e.entropy.size(), map.geometry.cellCount());
  EXPECT_EQ(e.role, "striker");
  EXPECT_NEAR(e.entropyAt({100, 100}), 1.0, 1e-6);
  EXPECT_NEAR(e.entropyAt(free), 0.0, 1e-6);
  EXPECT_NEAR(e.entropyAt(occupied), 0.0, 1e-6);
  EXPECT_NEAR(e.entropyAt(quarter), 0.8113, 0.005);
  EXPECT_NEAR(e.entropyAt(corrupt), 1.0, 1e-6);  // unknown, not NaN
  EXPECT_TRUE(e.sources.empty());                // no landmarks on this field, no ball provider
}

TEST(EntropyMapProvider, LandmarksAlongTheUncertainAxisWeighMost) {
  ModuleHarness h("EntropyMapProvider", {}, entropyInputs());
  h.get<ObstacleMap>() = uniformMap(0.0f);
  FieldDimensions field;
  FieldPole ahead, aside;
  ahead.position = {3.0, 0.0};
  aside.position = {0.0, 2.5};
  field.poles = {ahead, aside};
  h.get<FieldDimensions>() = field;
  RobotPose pose = certainPose();
  // 0.4 m sigma along x, 0.05 m along y, a well-known heading.
  pose.covariance = Eigen::Vector3d(0.16, 0.0025, 1e-4).asDiagonal();
  pose.positionEigenvalues = {0.16, 0.0025};
  pose.positionEigenvectors = Eigen::Matrix2d::Identity();
  h.get<RobotPose>() = pose;
  h.cycle(0.0);
  const EntropyMap& e = h.get<EntropyMap>();
  ASSERT_EQ(e.sources.size(), 2u);
  EXPECT_GT(e.sources[0].weight, 3.0 * e.sources[1].weight);
  const fovea::CellIndex aheadCell = e.geometry.cellOf(ahead.position);
  const fovea::CellIndex asideCell = e.geometry.cellOf(aside.position);
  EXPECT_GT(e.entropyAt(aheadCell), 3.0 * e.entropyAt(asideCell));
  EXPECT_GT(e.entropyAt(asideCell), 0.0);

  // The same covariance turned by 90 degrees reverses the order.
  pose.positionEigenvectors << 0.0, 1.0, 1.0, 0.0;
  h.get<RobotPose>() = pose;
  h.cycle(0.033);
  EXPECT_LT(h.get<EntropyMap>().sources[0].weight, h.get<EntropyMap>().sources[1].weight);
}

const FieldDimensions& field2024() {
  static const FieldDimensions field = fovea::loadField("configs/fields/kidsize-2024.yaml");
  return field;
}

/// A pose at (x, y) facing +x with position sigmas sx, sy (along the field axes) and heading sigma st.
RobotPose uncertainPose(double x, double y, double sx, double sy, double st) {
  RobotPose pose = certainPose(x, y);
  pose.covariance = Eigen::Vector3d(sx * sx, sy * sy, st * st).asDiagonal();
  pose.positionEigenvalues = {sx * sx, sy * sy};
  pose.positionEigenvectors = Eigen::Matrix2d::Identity();
  return pose;
}

/// The weight of the source at `at` (-1: none there).
double sourceAt(const EntropyMap& e, const Eigen::Vector2d& at) {
  for (const EntropySource& s : e.sources)
    if ((s.mean - at).norm() < 1e-9) return s.weight;
  return -1.0;
}

TEST(EntropyMapProvider, LineIntersectionsAndTheCircleWeighByThePoseUncertainty) {
  ModuleHarness h("EntropyMapProvider", {{"lineFeatureGain", YAML::Node(1.5)}}, entropyInputs());
  h.get<ObstacleMap>() = uniformMap(0.0f);  // no occupancy entropy: only the blobs show
  h.get<FieldDimensions>() = field2024();
  // Half a metre of position sigma and 0.3 rad of heading: every target weighs fully.
  h.get<RobotPose>() = uncertainPose(3.0, 1.0, 0.5, 0.5, 0.3);
  h.cycle(0.0);
  const EntropyMap& e = h.get<EntropyMap>();
  const auto at = [&](double x, double y) { return e.entropyAt(e.geometry.cellOf({x, y})); };
  // The goal area's corner 0.7 m away: the full gain (the cell's centre lies 0.035 m off the corner).
  EXPECT_NEAR(at(3.5, 1.5), 1.5, 0.03);
  EXPECT_DOUBLE_EQ(sourceAt(e, {3.5, 1.5}), 1.5);
  EXPECT_DOUBLE_EQ(sourceAt(e, {4.5, 1.5}), 1.5);  // the T where the goal area meets the goal line
  // Beyond lineFeatureRange (3 m): the own half's corners, the circle 3.2 m away.
  EXPECT_EQ(at(-3.5, 1.5), 0.0f);
  EXPECT_LT(sourceAt(e, {0.0, 0.0}), 0.0);
  // A line's middle, 0.7 m from the nearest intersection, is no target.
  EXPECT_EQ(at(2.0, 3.0), 0.0f);

  // Near the centre the circle is one.
  h.get<RobotPose>() = uncertainPose(-1.0, 0.5, 0.5, 0.5, 0.3);
  h.cycle(0.033);
  EXPECT_NEAR(h.get<EntropyMap>().entropyAt(h.get<EntropyMap>().geometry.cellOf({0.0, 0.0})), 1.5, 0.03);

  // A well-localized robot (1 cm, 0.01 rad) gets little from them: 1.5 * (0.01 / 0.3 + 0.01 / 0.3).
  h.get<RobotPose>() = uncertainPose(3.0, 1.0, 0.01, 0.01, 0.01);
  h.cycle(0.066);
  EXPECT_NEAR(sourceAt(h.get<EntropyMap>(), {3.5, 1.5}), 0.1, 1e-9);
}

TEST(EntropyMapProvider, AnIntersectionFixesBothAxesAPostOnlyItsDirection) {
  ModuleHarness h("EntropyMapProvider", {{"lineFeatureGain", YAML::Node(1.5)}, {"landmarkGain", YAML::Node(1.5)}},
                  entropyInputs());
  h.get<ObstacleMap>() = uniformMap(0.0f);
  h.get<FieldDimensions>() = field2024();
  // Uncertain across the field (0.4 m along y), certain along it (0.05 m) and in heading; the
  // post (4.5, 1.35) straight ahead mostly tells the distance along x, which is known.
  h.get<RobotPose>() = uncertainPose(3.0, 1.35, 0.05, 0.4, 0.01);
  h.cycle(0.0);
  const EntropyMap& e = h.get<EntropyMap>();
  const double post = sourceAt(e, {4.5, 1.35});
  const double corner = sourceAt(e, {3.5, 1.5});
  ASSERT_GT(post, 0.0);
  EXPECT_DOUBLE_EQ(corner, 1.5);
  EXPECT_GT(corner, 3.0 * post);
}

TEST(EntropyMapProvider, LineFeatureGainZeroLeavesTheMapAsWithoutLines) {
  FieldDimensions bare = field2024();
  bare.lines.clear();
  bare.centreCircleDiameter = 0.0;
  const RobotPose pose = uncertainPose(3.0, 1.0, 0.5, 0.5, 0.3);
  std::vector<float> withoutLines;
  {
    ModuleHarness h("EntropyMapProvider", {}, entropyInputs());
    h.get<ObstacleMap>() = uniformMap(0.3f);
    h.get<FieldDimensions>() = bare;
    h.get<RobotPose>() = pose;
    h.cycle(0.0);
    withoutLines = h.get<EntropyMap>().entropy;
    EXPECT_EQ(h.get<EntropyMap>().sources.size(), 4u);  // the four goal posts
  }
  ModuleHarness h("EntropyMapProvider", {{"lineFeatureGain", YAML::Node(0.0)}}, entropyInputs());
  h.get<ObstacleMap>() = uniformMap(0.3f);
  h.get<FieldDimensions>() = field2024();
  h.get<RobotPose>() = pose;
  h.cycle(0.0);
  EXPECT_EQ(h.get<EntropyMap>().sources.size(), 4u);
  EXPECT_EQ(h.get<EntropyMap>().entropy, withoutLines);
}

/// A ball just seen at (1, 0.5) with a 0.1 m position sigma.
BallModel seenBall() {
  BallModel ball;
  ball.everSeen = true;
  ball.valid = true;
  ball.position = {1.0, 0.5};
  ball.covariance = Eigen::Vector4d(0.01, 0.01, 0.1, 0.1).asDiagonal();
  ball.timeSinceLastSeen = 0.0;
  return ball;
}

TEST(EntropyMapProvider, BallWeightGrowsWithAgeAndRoleFactorsApply) {
  ModuleHarness h("EntropyMapProvider", {}, entropyInputs().provide<BallModel>().provide<RobotRole>());
  h.get<ObstacleMap>() = uniformMap(0.0f);
  h.get<RobotPose>() = certainPose();
  BallModel ball = seenBall();
  h.get<BallModel>() = ball;
  h.cycle(0.0);
  const double fresh = h.get<EntropyMap>().sources.at(0).weight;
  ball.timeSinceLastSeen = 1.0;
  h.get<BallModel>() = ball;
  h.cycle(0.033);
  const double older = h.get<EntropyMap>().sources.at(0).weight;
  EXPECT_GT(older, 2.0 * fresh);
  EXPECT_GT(h.get<EntropyMap>().entropyAt(h.get<EntropyMap>().geometry.cellOf(ball.position)), 0.9 * older);

  h.get<RobotRole>().role = RobotRole::Role::goalie;
  h.cycle(0.066);
  EXPECT_EQ(h.get<EntropyMap>().role, "goalie");
  EXPECT_NEAR(h.get<EntropyMap>().sources.at(0).weight, 1.5 * older, 1e-9);  // default factors 1.5 vs 1.0
  EXPECT_NEAR(h.get<EntropyMap>().occupancyFactor, 0.6, 1e-12);

  ball.everSeen = false;
  h.get<BallModel>() = ball;
  h.cycle(0.1);
  EXPECT_TRUE(h.get<EntropyMap>().sources.empty());
}

TEST(EntropyMapProvider, CellsAlongThePathGainBitsUntilTheCameraSeesThem) {
  ModuleHarness h("EntropyMapProvider",
                  {{"pathGain", YAML::Node(1.0)},
                   {"pathWindow", YAML::Node(2.0)},
                   {"pathLength", YAML::Node(2.0)},
                   {"pathCorridor", YAML::Node(0.3)}},
                  entropyInputs().provide<CameraMatrix>().provide<Path>());
  h.get<ObstacleMap>() = uniformMap(0.0f);  // all free: every bit below comes from the path term
  h.get<RobotPose>() = certainPose();
  h.get<RobotDescription>().body.radius = 0.12;
  h.get<CameraInfo>().width = 640;
  h.get<CameraInfo>().height = 480;
  h.get<CameraInfo>().horizontalFov = 1.1345;
  const fovea::HeadChain chain = RobotDescription{}.head.chain();
  auto look = [&](double pan, double tilt) {
    h.get<CameraMatrix>().cameraInRobot = fovea::cameraInRobot(chain, 0.0, 0.0, pan, tilt);
    h.get<CameraMatrix>().valid = true;
  };
  // The way ahead bends: 1 m straight on, then 2 m to the left.
  Path& path = h.get<Path>();
  path.valid = true;
  path.waypoints = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 2.0}};
  const EntropyMap& e = h.get<EntropyMap>();
  const fovea::GridGeometry g = uniformMap(0.0f).geometry;
  const fovea::CellIndex ahead = g.cellOf({0.6, 0.1});
  const fovea::CellIndex round = g.cellOf({1.1, 0.8});       // on the second leg, within 2 m of path
  const fovea::CellIndex beyond = g.cellOf({1.0, 1.5});      // 2.5 m along: past pathLength
  const fovea::CellIndex aside = g.cellOf({0.6, -0.5});      // 0.5 m off the path
  const fovea::CellIndex under = g.cellOf({0.05, 0.0});      // under the robot
  const fovea::CellIndex straightOn = g.cellOf({1.8, 0.0});  // where a fixed front would be

  look(-2.0, 0.5);  // behind to the right: nothing of the way in view
  h.cycle(0.0);
  EXPECT_NEAR(e.entropyAt(ahead), 1.0, 1e-6) << "never seen: the full gain";
  EXPECT_NEAR(e.entropyAt(round), 1.0, 1e-6) << "round the corner, on the path";
  EXPECT_NEAR(e.entropyAt(beyond), 0.0, 1e-6) << "beyond pathLength";
  EXPECT_NEAR(e.entropyAt(aside), 0.0, 1e-6) << "outside the corridor";
  EXPECT_NEAR(e.entropyAt(under), 0.0, 1e-6) << "under the robot";
  EXPECT_NEAR(e.entropyAt(straightOn), 0.0, 1e-6) << "straight on, but not on the path";

  look(0.0, 0.6);  // straight ahead: the optical axis meets the ground about 0.8 m away
  h.cycle(1.0);
  EXPECT_NEAR(e.entropyAt(ahead), 0.0, 1e-6) << "in view now";

  look(-2.0, 0.5);
  h.cycle(2.0);
  EXPECT_NEAR(e.entropyAt(ahead), 0.5, 1e-3) << "out of view for 1 s of the 2 s window";

  path.valid = false;  // the robot stops: no way ahead, no gain
  h.cycle(3.0);
  EXPECT_NEAR(e.entropyAt(ahead), 0.0, 1e-6);
  EXPECT_NEAR(e.entropyAt(round), 0.0, 1e-6);
}

TEST(EntropyMapProvider, RejectsIncompleteRoleFactors) {
  YAML::Node factors;
  factors["goalie"] = std::vector<double>{1.0, 1.0, 1.0};
  EXPECT_EQ(fovea::testing::configError([&] {
              ModuleHarness("EntropyMapProvider", {{"roleFactors", factors}}, entropyInputs());
            }),
            "test: module 'EntropyMapProvider': roleFactors: no entry for role 'striker'");
}

TEST(GazeCandidates, WeightsPreferAheadAtThePreferredDistanceAndTheCurrentHead) {
  ModuleHarness h("EntropyMapProvider", occupancyOnly(), entropyInputs());
  h.get<ObstacleMap>() = uniformMap(0.5f);
  h.get<RobotPose>() = certainPose(0.0, 0.0, 0.0);
  h.get<JointAngles>().headPan = 0.0;
  h.get<JointAngles>().headTilt = std::atan2(0.55, 0.8);
  h.cycle(0.0);
  const auto& list = h.get<GazeCandidates>().candidates;
  ASSERT_GE(list.size(), 8u);  // the best-K list and the best cells of the pan sectors it leaves out
  const GazeCandidate& best = list.front();
  EXPECT_NEAR(best.relative.norm(), 0.8, 0.15);  // preferredDistance
  EXPECT_NEAR(std::atan2(best.relative.y(), best.relative.x()), 0.0, 0.1);
  EXPECT_NEAR(best.entropy, 1.0, 1e-6);
  EXPECT_NEAR(best.score, best.weight * best.entropy, 1e-12);

  // With the head turned left the best candidate moves to the left.
  h.get<JointAngles>().headPan = 1.2;
  h.cycle(0.033);
  const GazeCandidate& left = h.get<GazeCandidates>().candidates.front();
  EXPECT_GT(std::atan2(left.relative.y(), left.relative.x()), 0.25);  // optimum of the two triangles: 0.35 rad
}

TEST(GazeCandidates, SortedSuppressedAndInsideTheFeasibleArea) {
  Values p;
  p["candidates"] = YAML::Node(6);
  p["suppressionDistance"] = YAML::Node(0.8);
  p["maxDistance"] = YAML::Node(3.0);
  p["panSectorWidth"] = YAML::Node(0.0);  // the paper's list alone
  ModuleHarness h("EntropyMapProvider", p, entropyInputs());
  ObstacleMap map = uniformMap(0.0f);
  // Unknown patches: a ring of small blobs, some closer to each other than the suppression distance.
  for (const Eigen::Vector2d& centre :
       {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.3, 0.2), Eigen::Vector2d(2.0, 1.5), Eigen::Vector2d(-1.0, 1.0),
        Eigen::Vector2d(0.5, -2.0), Eigen::Vector2d(4.0, 0.0)}) {
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const fovea::CellIndex c = map.geometry.cellOf(centre) + fovea::CellIndex(dx, dy);
        map.probability[map.geometry.index(c)] = 0.5f;
      }
  }
  h.get<ObstacleMap>() = map;
  h.get<RobotPose>() = certainPose();
  h.cycle(0.0);
  const auto& list = h.get<GazeCandidates>().candidates;
  ASSERT_GE(list.size(), 4u);
  ASSERT_LE(list.size(), 6u);
  for (std::size_t i = 0; i < list.size(); ++i) {
    EXPECT_LE(list[i].relative.norm(), 3.0 + 1e-9);
    EXPECT_GE(list[i].relative.norm(), 0.3 - 1e-9);
    if (i > 0) {
      EXPECT_GE(list[i - 1].score, list[i].score);
    }
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((list[i].position - list[j].position).norm(), 0.8);
  }
  // The blob at 4 m is beyond maxDistance; the patches at (1, 0) and (1.3, 0.2) give one candidate.
  for (const auto& c : list) EXPECT_GT((c.position - Eigen::Vector2d(4.0, 0.0)).norm(), 0.5);
  int nearPair = 0;
  for (const auto& c : list) nearPair += (c.position - Eigen::Vector2d(1.15, 0.1)).norm() < 0.4;
  EXPECT_EQ(nearPair, 1);
}

EntropyMap halfKnownMap(bool leftUnknown) {
  EntropyMap e;
  e.geometry = fovea::GridGeometry({-5.5, -4.0}, 0.05, 220, 160);
  e.entropy.assign(e.geometry.cellCount(), 0.0f);
  for (int row = 0; row < e.geometry.rows(); ++row)
    for (int column = 0; column < e.geometry.columns(); ++column)
      if ((e.geometry.centreOf({column, row}).y() > 0.0) == leftUnknown)
        e.entropy[e.geometry.index(column, row)] = 1.0f;
  return e;
}

/// Two candidates of equal score at (1.5, +-1.2), mirror images of each other: only the FOVE can
/// tell them apart.
GazeCandidates mirroredCandidates() {
  GazeCandidates candidates;
  for (const double y : {1.2, -1.2}) {
    GazeCandidate c;
    c.position = {1.5, y};
    c.relative = c.position;
    c.entropy = 1.0;
    c.weight = 0.5;
    c.score = 0.5;
    candidates.candidates.push_back(c);
  }
  return candidates;
}

TEST(ActiveGazeControl, FieldOfViewEntropyPrefersTheUnknownSideWithHysteresis) {
  ModuleHarness h("ActiveGazeControl", {}, clocked());
  h.get<RobotPose>() = certainPose();
  h.get<GazeCandidates>() = mirroredCandidates();
  h.get<EntropyMap>() = halfKnownMap(false);  // the right (y < 0) is unknown
  h.cycle(0.0);
  ASSERT_EQ(h.get<HeadMotionRequest>().mode, HeadMotionRequest::Mode::gazePoint);
  EXPECT_NEAR(h.get<HeadMotionRequest>().gazePoint.y(), -1.2, 1e-9);

  h.get<EntropyMap>() = halfKnownMap(true);
  h.cycle(0.1);
  EXPECT_NEAR(h.get<HeadMotionRequest>().gazePoint.y(), -1.2, 1e-9) << "kept before minHoldTime";
  h.cycle(0.4);
  EXPECT_NEAR(h.get<HeadMotionRequest>().gazePoint.y(), 1.2, 1e-9);

  // The target is kept in the field frame: when the robot turns, the robot-frame gaze point turns back.
  RobotPose turned = certainPose(0.0, 0.0, std::numbers::pi / 2.0);
  h.get<RobotPose>() = turned;
  h.cycle(0.5);
  EXPECT_NEAR(h.get<HeadMotionRequest>().gazePoint.x(), 1.2, 1e-9);
  EXPECT_NEAR(h.get<HeadMotionRequest>().gazePoint.y(), -1.5, 1e-9);
}

/// The map of a robot that has looked everywhere but behind its left shoulder: the quarter x < 0,
/// y > 0 never seen (1 bit), the rest seen free a few seconds ago (p = 0.25, 0.81 bit: on its way
/// back to unknown, as cells are within the mapper's reliability timeout).
ObstacleMap leftRearUnseen() {
  ObstacleMap map = uniformMap(0.25f);
  for (int row = 0; row < map.geometry.rows(); ++row)
    for (int column = 0; column < map.geometry.columns(); ++column) {
      const Eigen::Vector2d c = map.geometry.centreOf({column, row});
      if (c.x() < 0.0 && c.y() > 0.0) {
        map.probability[map.geometry.index(column, row)] = 0.5f;
        map.known[map.geometry.index(column, row)] = 0;
      }
    }
  return map;
}

TEST(GazeCandidates, PanSectorsReachAnUnseenAreaFarFromTheGazeAndFoveTurnsThere) {
  // Head turned right (pan -1 rad). A cell to the left is 2-3 rad of pan away: its pan-change
  // weight is near the floor (0.05), so even at 1 bit it scores below the seen cells near the
  // gaze, and the best-K list of equation (6) holds nothing beyond 1.2 rad to the left. The pan sectors add the best
  // cell of each sector of the reachable range; FOVE (equation 7), which integrates the footprint's entropy, then turns
  // the head to the unseen area.
  for (const double sectorWidth : {1.1, 0.0}) {
    Values p = occupancyOnly();
    p["panSectorWidth"] = YAML::Node(sectorWidth);
    ModuleHarness entropy("EntropyMapProvider", p, entropyInputs());
    entropy.get<ObstacleMap>() = leftRearUnseen();
    entropy.get<RobotPose>() = certainPose();
    entropy.get<JointAngles>().headPan = -1.0;
    entropy.get<JointAngles>().headTilt = std::atan2(0.55, 0.8);
    entropy.cycle(0.0);
    const auto& list = entropy.get<GazeCandidates>().candidates;
    ASSERT_FALSE(list.empty());
    // The reachable +-135 deg in five sectors of 0.94 rad.
    std::vector<int> perSector(5, 0);
    for (const GazeCandidate& c : list) {
      const double pan = std::atan2(c.relative.y(), c.relative.x());
      ASSERT_LE(std::abs(pan), 2.3562 + 1e-3);
      ++perSector[std::min(4, static_cast<int>((pan + 2.3562) / 0.94248))];
    }
    for (std::size_t i = 1; i < list.size(); ++i) EXPECT_GE(list[i - 1].score, list[i].score);

    ModuleHarness gaze("ActiveGazeControl", {}, clocked());
    gaze.get<RobotPose>() = certainPose();
    gaze.get<GazeCandidates>() = entropy.get<GazeCandidates>();
    gaze.get<EntropyMap>() = entropy.get<EntropyMap>();
    gaze.cycle(0.0);
    ASSERT_EQ(gaze.get<HeadMotionRequest>().mode, HeadMotionRequest::Mode::gazePoint);
    const Eigen::Vector2d target = gaze.get<HeadMotionRequest>().gazePoint;
    const double targetBearing = std::atan2(target.y(), target.x());
    if (sectorWidth == 0.0) {
      // Without the sectors (the paper's list): nothing there to choose, the gaze stays in the seen area.
      EXPECT_EQ(perSector[4], 0);
      EXPECT_LT(targetBearing, 1.2) << target.transpose();
      continue;
    }
    for (int i = 0; i < 5; ++i) EXPECT_GE(perSector[i], 1) << "sector " << i;
    // The footprint of the leftmost sector's cell reaches into the unseen quarter: FOVE turns there.
    EXPECT_GT(targetBearing, 1.2) << target.transpose();
  }
}

TEST(EntropyMapProvider, BallAgeFullZeroSwitchesTheAgeTermOff) {
  // The paper's method weighs the ball by its estimate only (docs/experiments.md, PaperActiveGaze).
  ModuleHarness h("EntropyMapProvider", {{"ballAgeFull", YAML::Node(0.0)}, {"ballMinWeight", YAML::Node(0.0)}},
                  entropyInputs().provide<BallModel>());
  h.get<ObstacleMap>() = uniformMap(0.0f);
  h.get<RobotPose>() = certainPose();
  BallModel ball = seenBall();
  h.get<BallModel>() = ball;
  h.cycle(0.0);
  const double fresh = h.get<EntropyMap>().sources.at(0).weight;
  EXPECT_GT(fresh, 0.0);  // sigma 0.1 m of 0.5 m: a fifth of the gain
  ball.timeSinceLastSeen = 10.0;
  h.get<BallModel>() = ball;
  h.cycle(0.033);
  EXPECT_DOUBLE_EQ(h.get<EntropyMap>().sources.at(0).weight, fresh);
}

TEST(ActiveGazeControl, MaxHoldTimeGivesTheTargetUpUnlessZero) {
  for (const double hold : {1.0, 0.0}) {
    ModuleHarness h("ActiveGazeControl", {{"maxHoldTime", YAML::Node(hold)}}, clocked());
    h.get<RobotPose>() = certainPose();
    h.get<GazeCandidates>() = mirroredCandidates();
    h.get<EntropyMap>() = halfKnownMap(false);  // the right (y < 0) is unknown: its FOVE wins
    h.cycle(0.0);
    EXPECT_NEAR(h.get<HeadMotionRequest>().gazePoint.y(), -1.2, 1e-9);
    h.cycle(1.2);
    // After maxHoldTime the target is given up for the other region; with 0 it is kept.
    EXPECT_NEAR(h.get<HeadMotionRequest>().gazePoint.y(), hold > 0.0 ? 1.2 : -1.2, 1e-9) << hold;
  }
}

TEST(ActiveGazeControl, WithoutCandidatesLooksAhead) {
  ModuleHarness h("ActiveGazeControl", {}, clocked());
  h.cycle(0.0);
  EXPECT_EQ(h.get<HeadMotionRequest>().mode, HeadMotionRequest::Mode::panTilt);
  EXPECT_DOUBLE_EQ(h.get<HeadMotionRequest>().pan, 0.0);
}

TEST(HeadKinematics, LookAtRoundTripsThroughTheSimulatorsCameraChain) {
  RobotDescription robot;
  robot.head.neckOffset = {0.01, 0.0, 0.5};
  robot.head.cameraOffset = {0.03, 0.0, 0.05};
  robot.head.cameraPitch = 0.1;
  const fovea::CameraModel camera(640, 480, 1.1345);
  for (const Eigen::Vector2d& target :
       {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.4, 0.3), Eigen::Vector2d(3.0, -2.0), Eigen::Vector2d(-0.5, 1.5),
        Eigen::Vector2d(4.5, 0.2)}) {
    for (const double sway : {0.0, 0.04}) {
      const fovea::HeadAngles a =
          fovea::lookAt(robot.head.chain(), Eigen::Vector3d(target.x(), target.y(), 0.0), sway, -sway / 2.0);
      const fovea::Pose3 sim =
          fovea::SimulatedWorld::cameraPose(robot, fovea::Pose2(), sway, -sway / 2.0, a.pan, a.tilt);
      const fovea::Pose3 own = fovea::cameraInRobot(robot.head.chain(), sway, -sway / 2.0, a.pan, a.tilt);
      EXPECT_TRUE(sim.rotation.isApprox(own.rotation, 1e-12));
      EXPECT_TRUE(sim.translation.isApprox(own.translation, 1e-12));
      const auto ground = camera.groundPoint(sim, {camera.cx(), camera.cy()});
      ASSERT_TRUE(ground.has_value());
      EXPECT_NEAR((*ground - target).norm(), 0.0, 1e-3) << target.transpose() << " sway " << sway;
    }
  }
}

TEST(HeadMotionController, LimitsSpeedAccelerationAndJointRange) {
  ModuleHarness h("HeadMotionController", {}, clocked());
  RobotDescription& robot = h.get<RobotDescription>();
  robot.head.maxSpeed = 6.0;
  robot.head.maxAcceleration = 14.0;
  h.get<FrameInfo>().cycleTime = 0.033;
  HeadMotionRequest& request = h.get<HeadMotionRequest>();
  request.mode = HeadMotionRequest::Mode::panTilt;
  request.pan = 2.0;
  request.tilt = 0.3;
  double previousPan = 0.0, previousSpeed = 0.0;
  double maxSpeed = 0.0;
  for (int i = 0; i < 60; ++i) {
    h.cycle(0.033 * i);
    const HeadJointRequest& out = h.get<HeadJointRequest>();
    const double speed = (out.pan - previousPan) / 0.033;
    EXPECT_LE(std::abs(speed), 6.0 + 1e-9);
    EXPECT_LE(std::abs(speed - previousSpeed), 14.0 * 0.033 + 1e-9);
    maxSpeed = std::max(maxSpeed, std::abs(speed));
    previousPan = out.pan;
    previousSpeed = speed;
    h.get<JointAngles>().headPan = out.pan;  // an ideal servo
    h.get<JointAngles>().headTilt = out.tilt;
  }
  EXPECT_NEAR(h.get<HeadJointRequest>().pan, 2.0, 1e-9);
  EXPECT_NEAR(h.get<HeadJointRequest>().tilt, 0.3, 1e-9);
  EXPECT_GT(maxSpeed, 5.0);

  // A request beyond the joint range ends at the limit and never passes it.
  request.pan = 5.0;
  for (int i = 60; i < 90; ++i) {
    h.cycle(0.033 * i);
    EXPECT_LE(h.get<HeadJointRequest>().pan, robot.head.panMax);
    h.get<JointAngles>().headPan = h.get<HeadJointRequest>().pan;
  }
  EXPECT_DOUBLE_EQ(h.get<HeadJointRequest>().pan, robot.head.panMax);

  // A gaze point: the command converges on the inverse kinematics' angles.
  request.mode = HeadMotionRequest::Mode::gazePoint;
  request.gazePoint = {1.0, -1.0};
  for (int i = 90; i < 180; ++i) {
    h.cycle(0.033 * i);
    h.get<JointAngles>().headPan = h.get<HeadJointRequest>().pan;
    h.get<JointAngles>().headTilt = h.get<HeadJointRequest>().tilt;
  }
  const fovea::HeadAngles expected = fovea::lookAt(robot.head.chain(), Eigen::Vector3d(1.0, -1.0, 0.0));
  EXPECT_NEAR(h.get<HeadJointRequest>().pan, expected.pan, 1e-9);
  EXPECT_NEAR(h.get<HeadJointRequest>().tilt, expected.tilt, 1e-9);
  EXPECT_NEAR(expected.pan, -std::numbers::pi / 4.0, 0.01);
}

TEST(LookAtBall, PointsAtTheBallKeepsLookingThenSweepsWhenItIsLost) {
  ModuleHarness h("LookAtBall", {}, clocked());
  BallModel& ball = h.get<BallModel>();
  ball.valid = true;
  ball.everSeen = true;
  ball.relativePosition = {2.0, 0.7};
  h.cycle(0.0);
  ASSERT_EQ(h.get<HeadMotionRequest>().mode, HeadMotionRequest::Mode::gazePoint);
  EXPECT_EQ(h.get<HeadMotionRequest>().gazePoint, Eigen::Vector2d(2.0, 0.7));

  // Invalid (too uncertain), but seen 1.5 s ago: the head stays on the estimate (keepLooking 2 s).
  ball.valid = false;
  ball.timeSinceLastSeen = 1.5;
  h.cycle(0.033);
  ASSERT_EQ(h.get<HeadMotionRequest>().mode, HeadMotionRequest::Mode::gazePoint);
  EXPECT_EQ(h.get<HeadMotionRequest>().gazePoint, Eigen::Vector2d(2.0, 0.7));

  // Not seen for longer: sweep, first towards the estimate's side (left), though the head points right.
  ball.timeSinceLastSeen = 2.5;
  double pan = -0.3;
  std::vector<double> targets;
  for (int i = 0; i < 200; ++i) {
    h.get<JointAngles>().headPan = pan;
    h.cycle(0.033 * (i + 2));
    const HeadMotionRequest& r = h.get<HeadMotionRequest>();
    ASSERT_EQ(r.mode, HeadMotionRequest::Mode::panTilt);
    if (targets.empty() || targets.back() != r.pan) targets.push_back(r.pan);
    pan += std::clamp(r.pan - pan, -1.5 * 0.033, 1.5 * 0.033);  // a servo at the search speed
  }
  ASSERT_GE(targets.size(), 3u);
  EXPECT_DOUBLE_EQ(targets[0], 2.0);
  EXPECT_DOUBLE_EQ(targets[1], -2.0);
  EXPECT_DOUBLE_EQ(targets[2], 2.0);
}

TEST(ScanPattern, VisitsThePointsInOrder) {
  Values p;
  p["pan"] = std::vector<double>{0.5, -0.5};
  p["tilt"] = std::vector<double>{0.2, 0.6};
  p["dwellTime"] = YAML::Node(0.1);
  ModuleHarness h("ScanPattern", p, clocked());
  std::vector<std::pair<double, double>> visited;
  for (int i = 0; i < 100; ++i) {
    h.cycle(0.033 * i);
    const HeadMotionRequest& r = h.get<HeadMotionRequest>();
    if (visited.empty() || visited.back().first != r.pan) visited.emplace_back(r.pan, r.tilt);
    h.get<JointAngles>().headPan = r.pan;  // jumps there at once
    h.get<JointAngles>().headTilt = r.tilt;
  }
  ASSERT_GE(visited.size(), 4u);
  EXPECT_EQ(visited[0], std::make_pair(0.5, 0.2));
  EXPECT_EQ(visited[1], std::make_pair(-0.5, 0.6));
  EXPECT_EQ(visited[2], std::make_pair(0.5, 0.2));

  EXPECT_EQ(fovea::testing::configError([] {
              ModuleHarness("ScanPattern", {{"tilt", YAML::Node(std::vector<double>{0.2})}});
            }),
            "test: module 'ScanPattern': tilt has 1 values but pan has 6; give one tilt per pan");
}

TEST(RoleProvider, SwitchesFromGoalieToStrikerAtTheConfiguredTime) {
  Values p;
  p["initialRole"] = YAML::Node("goalie");
  p["switchTime"] = YAML::Node(160.0);
  p["laterRole"] = YAML::Node("striker");
  ModuleHarness h("RoleProvider", p, clocked());
  h.cycle(0.0);
  EXPECT_EQ(h.get<RobotRole>().role, RobotRole::Role::goalie);
  h.cycle(159.9);
  EXPECT_EQ(h.get<RobotRole>().role, RobotRole::Role::goalie);
  h.cycle(160.0);
  EXPECT_EQ(h.get<RobotRole>().role, RobotRole::Role::striker);
  EXPECT_DOUBLE_EQ(h.get<RobotRole>().since, 160.0);

  EXPECT_EQ(fovea::testing::configError([] {
              ModuleHarness("RoleProvider", {{"initialRole", YAML::Node("keeper")}});
            }),
            "test: module 'RoleProvider': initialRole: unknown role 'keeper' (expected goalie, striker or defender)");
}

TEST(RoleProvider, TheRoleReachesTheEntropyMap) {
  fovea::testing::Parameters p;
  p["EntropyMapProvider"] = occupancyOnly();
  p["RoleProvider"]["initialRole"] = YAML::Node("goalie");
  p["RoleProvider"]["switchTime"] = YAML::Node(1.0);
  fovea::testing::PipelineHarness h(
      fovea::testing::makeConfig({{"RobotRole", "RoleProvider"}, {"EntropyMap", "EntropyMapProvider"}}, p),
      entropyInputs()
          .provide<ObstacleMap>()
          .provide<RobotPose>()
          .provide<FieldDimensions>()
          .provide<RobotDescription>()
          .provide<JointAngles>());
  h.get<ObstacleMap>() = uniformMap(0.5f);
  h.get<RobotPose>() = certainPose();
  // EntropyMapProvider USES RobotRole (a role provider is optional), so a new role shows a cycle later.
  h.cycle(0.5);
  h.cycle(0.533);
  EXPECT_EQ(h.get<EntropyMap>().role, "goalie");
  EXPECT_NEAR(h.get<EntropyMap>().entropyAt({5, 5}), 0.6, 1e-6);
  h.cycle(1.5);
  h.cycle(1.533);
  EXPECT_EQ(h.get<EntropyMap>().role, "striker");
  EXPECT_NEAR(h.get<EntropyMap>().entropyAt({5, 5}), 1.0, 1e-6);
}

TEST(TrajectoryWalker, WalksTowardsTheWaypointsInTurn) {
  Values p;
  p["x"] = std::vector<double>{1.0, 1.0};
  p["y"] = std::vector<double>{0.0, 1.0};
  ModuleHarness h("TrajectoryWalker", p, clocked());
  h.get<RobotPose>() = certainPose(0.0, 0.0, 0.0);
  h.cycle(0.0);
  const WalkRequest& w = h.get<WalkRequest>();
  EXPECT_EQ(w.mode, WalkRequest::Mode::velocity);
  EXPECT_GT(w.vx, 0.15);
  EXPECT_NEAR(w.vy, 0.0, 1e-9);
  h.get<RobotPose>() = certainPose(0.95, 0.0, 0.0);  // first waypoint reached
  h.cycle(0.033);
  // The second lies to the left: sideways at the engine's limit while turning to face it.
  EXPECT_NEAR(h.get<WalkRequest>().vy, h.get<RobotDescription>().walk.maxSidewaysSpeed, 1e-9);
  EXPECT_GT(h.get<WalkRequest>().vtheta, 1.0);
}

TEST(TrajectoryWalker, FacesTheGivenPointAndKeepsToTheLineWithinTheWalkLimits) {
  Values p;
  p["x"] = std::vector<double>{1.0};
  p["y"] = std::vector<double>{1.0};
  p["face"] = std::vector<double>{0.0, 2.0};
  p["speed"] = 0.2;
  ModuleHarness h("TrajectoryWalker", p, clocked());
  RobotDescription& robot = h.get<RobotDescription>();
  robot.walk.maxForwardSpeed = 0.25;
  robot.walk.maxSidewaysSpeed = 0.1;
  h.get<RobotPose>() = certainPose(0.0, 0.0, 0.0);
  h.cycle(0.0);
  const WalkRequest& w = h.get<WalkRequest>();
  // The waypoint lies at 45 deg: 0.2 m/s along the diagonal needs 0.141 m/s sideways, more than
  // the engine's 0.1, so both axes are scaled to 0.1 and the robot stays on the diagonal.
  EXPECT_NEAR(w.vx, 0.1, 1e-9);
  EXPECT_NEAR(w.vy, 0.1, 1e-9);
  // It turns towards (0, 2), straight to its left, not towards the waypoint.
  EXPECT_NEAR(w.vtheta, 1.5 * M_PI / 2.0, 1e-9);
  h.get<RobotPose>() = certainPose(0.5, 0.5, M_PI / 2.0);  // now facing +y: the waypoint is ahead-right
  h.cycle(0.033);
  EXPECT_NEAR(h.get<WalkRequest>().vx, 0.1, 1e-9);
  EXPECT_NEAR(h.get<WalkRequest>().vy, -0.1, 1e-9);
  EXPECT_NEAR(h.get<WalkRequest>().vtheta, 1.5 * (std::atan2(1.5, -0.5) - M_PI / 2.0), 1e-9);
}

TEST(TrajectoryWalker, RejectsAFacePointWithoutTwoCoordinates) {
  EXPECT_EQ(fovea::testing::configError([] {
              ModuleHarness("TrajectoryWalker", {{"face", YAML::Node(std::vector<double>{1.0})}});
            }),
            "test: module 'TrajectoryWalker': face has 1 values; give none (face the direction of travel) or [x, y]");
}

}  // namespace
