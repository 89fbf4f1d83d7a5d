#include <cmath>
#include <functional>
#include <string_view>

#include <gtest/gtest.h>

#include "SimTestScene.h"
#include "SimulatorPlatform.h"
#include "fovea/Blackboard.h"
#include "fovea/math/Rotation.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/OdometryData.h"

namespace {

constexpr double kDt = 0.01;

std::size_t imageHash(const cv::Mat& image) {
  return std::hash<std::string_view>{}(
      std::string_view(reinterpret_cast<const char*>(image.data), image.total() * image.elemSize()));
}

HeadJointRequest head(double pan, double tilt) {
  HeadJointRequest h;
  h.pan = pan;
  h.tilt = tilt;
  return h;
}

WalkRequest velocity(double vx, double vy, double vtheta) {
  WalkRequest w;
  w.mode = WalkRequest::Mode::velocity;
  w.vx = vx;
  w.vy = vy;
  w.vtheta = vtheta;
  return w;
}

}  // namespace

TEST(Kinematics, CameraPoseFollowsTheChain) {
  const auto robot = fovea::loadRobot("robots/dd2010.yaml");
  const fovea::Pose3 level = fovea::SimulatedWorld::cameraPose(robot, fovea::Pose2(), 0.0, 0.0, 0.0, 0.0);
  EXPECT_TRUE(level.translation.isApprox(Eigen::Vector3d(0.03, 0.0, 0.55)));
  EXPECT_TRUE(level.rotation.isIdentity(1e-12));
  // Tilted down by 0.3 rad: the camera offset turns with the head.
  const fovea::Pose3 tilted = fovea::SimulatedWorld::cameraPose(robot, fovea::Pose2(), 0.0, 0.0, 0.0, 0.3);
  EXPECT_NEAR(tilted.translation.x(), 0.03 * std::cos(0.3) + 0.05 * std::sin(0.3), 1e-12);
  EXPECT_NEAR(tilted.translation.z(), 0.5 - 0.03 * std::sin(0.3) + 0.05 * std::cos(0.3), 1e-12);
  EXPECT_LT((tilted.rotation * Eigen::Vector3d::UnitX()).z(), 0.0);
  // Robot at (1, 2) facing +y, head panned left by 90 deg: the camera looks along -x.
  const fovea::Pose3 turned =
      fovea::SimulatedWorld::cameraPose(robot, fovea::Pose2(1.0, 2.0, M_PI / 2), 0.0, 0.0, M_PI / 2, 0.0);
  EXPECT_TRUE((turned.rotation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(-1.0, 0.0, 0.0)));
  EXPECT_TRUE(turned.translation.isApprox(Eigen::Vector3d(0.97, 2.0, 0.55)));
  // Torso roll tips the neck sideways: a positive roll lifts the left side, so the head moves right.
  const fovea::Pose3 rolled = fovea::SimulatedWorld::cameraPose(robot, fovea::Pose2(), 0.1, 0.0, 0.0, 0.0);
  EXPECT_LT(rolled.translation.y(), -0.05);
}

TEST(Kinematics, HeadRespectsSpeedAccelerationAndJointLimits) {
  auto world = makeTestWorld();
  world->setHeadAngles(0, 0.0, 0.3);
  world->applyRequests(0, head(1.0, 0.3), WalkRequest{});
  double previous = 0.0;
  double maxSpeed = 0.0;
  double maxAcceleration = 0.0;
  for (int i = 0; i < 100; ++i) {
    world->step(kDt);
    const double v = world->headVelocity(0).x();
    maxSpeed = std::max(maxSpeed, std::abs(v));
    maxAcceleration = std::max(maxAcceleration, std::abs(v - previous) / kDt);
    previous = v;
    // A time-optimal triangle profile over 1 rad at 14 rad/s^2 takes 2 sqrt(1/14) = 0.53 s.
    if (i == 40) {
      EXPECT_LT(world->headPan(0), 1.0);
    }
  }
  EXPECT_NEAR(world->headPan(0), 1.0, 1e-9);
  EXPECT_LE(maxSpeed, 6.0 + 1e-9);
  EXPECT_GT(maxSpeed, 3.0);
  EXPECT_LE(maxAcceleration, 14.0 + 1e-6);

  // A long swing is capped at 6 rad/s; a requested slower speed is honoured.
  world->applyRequests(0, head(-2.0, 0.3), WalkRequest{});
  maxSpeed = 0.0;
  for (int i = 0; i < 100; ++i) {
    world->step(kDt);
    maxSpeed = std::max(maxSpeed, std::abs(world->headVelocity(0).x()));
  }
  EXPECT_NEAR(maxSpeed, 6.0, 1e-9);
  EXPECT_NEAR(world->headPan(0), -2.0, 1e-9);
  HeadJointRequest slow = head(2.0, 0.3);
  slow.maxSpeed = 1.0;
  world->applyRequests(0, slow, WalkRequest{});
  for (int i = 0; i < 200; ++i) world->step(kDt);
  EXPECT_NEAR(std::abs(world->headVelocity(0).x()), 1.0, 1e-9);

  // Beyond the joint limits the head stops at the limit; NaN requests are ignored.
  world->applyRequests(0, head(3.0, 5.0), WalkRequest{});
  for (int i = 0; i < 300; ++i) world->step(kDt);
  EXPECT_NEAR(world->headPan(0), 2.356194490192345, 1e-9);
  EXPECT_NEAR(world->headTilt(0), 1.2217, 1e-9);
  world->applyRequests(0, head(std::nan(""), 0.0), WalkRequest{});
  for (int i = 0; i < 100; ++i) world->step(kDt);
  EXPECT_NEAR(world->headPan(0), 2.356194490192345, 1e-9);
  EXPECT_NEAR(world->headTilt(0), 0.0, 1e-9);
}

TEST(Kinematics, WalkingIsLimitedAndSways) {
  auto world = makeTestWorld();
  EXPECT_DOUBLE_EQ(world->torsoRoll(0), 0.0);
  world->applyRequests(0, head(0.0, 0.3), velocity(1.0, 0.0, 0.0));
  world->step(0.1);
  EXPECT_NEAR(world->robotVelocity(0).x(), 0.04, 1e-12);  // 0.4 m/s^2 for 0.1 s
  double maxRoll = 0.0;
  for (int i = 0; i < 500; ++i) {
    world->step(kDt);
    maxRoll = std::max(maxRoll, std::abs(world->torsoRoll(0)));
  }
  EXPECT_NEAR(world->robotVelocity(0).x(), 0.25, 1e-12);  // the robot's top speed
  EXPECT_TRUE(world->walking(0));
  EXPECT_GT(maxRoll, 0.05);
  EXPECT_LE(maxRoll, 0.06 + 1e-12);
  // 5.1 s, accelerating for 0.625 s: -1 + 0.25 * 5.1 - 0.5 * 0.25 * 0.625 = 0.196875 m.
  EXPECT_NEAR(world->robotPose(0).x, 0.196875, 0.01);
  EXPECT_NEAR(world->robotPose(0).y, 0.0, 1e-12);
  // The odometry saw about the same distance, but not exactly.
  const double walked = world->robotPose(0).x + 1.0;
  EXPECT_NEAR(world->odometry(0).x, walked, 0.15 * walked);
  EXPECT_NE(world->odometry(0).x, walked);

  world->applyRequests(0, head(0.0, 0.3), WalkRequest{});
  for (int i = 0; i < 200; ++i) world->step(kDt);
  EXPECT_FALSE(world->walking(0));
  EXPECT_DOUBLE_EQ(world->torsoRoll(0), 0.0);
}

TEST(Kinematics, WalkToTargetAndScriptedWaypoints) {
  fovea::ScenarioRobot walker;
  walker.name = "walker";
  walker.controller = fovea::Controller::scripted;
  walker.start = fovea::Pose2(1.0, 1.0, 0.0);
  walker.waypoints = {{{1.0, 0.0}, std::nullopt, 0.1}};
  auto world = makeTestWorld({walker});
  WalkRequest target;
  target.mode = WalkRequest::Mode::target;
  target.target = fovea::Pose2(0.5, 0.0, 0.0);
  world->applyRequests(0, head(0.0, 0.3), target);
  for (int i = 0; i < 1500; ++i) world->step(kDt);
  EXPECT_NEAR(world->robotPose(0).x, -0.5, 0.02);  // 0.5 m ahead of the start at x = -1
  EXPECT_NEAR(world->robotPose(1).y, 0.0, 0.06);
  EXPECT_NEAR(world->robotPose(1).x, 1.0, 1e-6);
  EXPECT_LT(std::abs(world->robotVelocity(1).y()), 0.05);
}

TEST(World, BallRollsWithFrictionAndBouncesAtTheBorder) {
  auto world = makeTestWorld();
  world->setBall({0.0, -1.0}, {1.0, 0.0});
  for (int i = 0; i < 400; ++i) world->step(kDt);
  // v^2 / (2 a) = 1 / 0.8 = 1.25 m, then it lies still.
  EXPECT_NEAR(world->ballPosition().x(), 1.25, 0.01);
  EXPECT_EQ(world->ballVelocity().norm(), 0.0);
  world->setBall({3.5, -1.0}, {2.0, 0.0});
  world->step(0.1);
  EXPECT_LT(world->ballVelocity().x(), 0.0);  // came back off the carpet's edge at 3.7 m
  EXPECT_LE(world->ballPosition().x(), 3.7 - 0.0325 + 1e-12);
}

TEST(World, FillInputsWritesEveryPlatformRepresentation) {
  auto world = fovea::SimulatedWorld::fromFiles("configs/scenarios/fig2.yaml", 1);
  ASSERT_EQ(world->cognitionRobots(), (std::vector<std::size_t>{0, 1, 2}));
  fovea::Blackboard bb;
  world->step(0.033);
  world->fillInputs(0, bb);
  const fovea::PlatformSpec spec = fovea::simulatorPlatformSpec();
  ASSERT_EQ(spec.provides.size(), 9u);
  for (const auto& d : spec.provides) EXPECT_NE(bb.find(d.name), nullptr) << d.name;
  EXPECT_EQ(spec.reads.size(), 2u);
  EXPECT_EQ(spec.restrictedTo.at("GroundTruth"), "evaluation");
  EXPECT_EQ(bb.get<FrameInfo>().cycle, 1u);
  EXPECT_DOUBLE_EQ(bb.get<FrameInfo>().time, 0.033);
  EXPECT_EQ(bb.get<CameraImage>().image.cols, 640);
  EXPECT_EQ(bb.get<CameraInfo>().width, 640);
  EXPECT_NEAR(bb.get<JointAngles>().headTilt, 0.3, 0.03);
  EXPECT_NEAR(bb.get<InertialData>().acc.z(), 9.81, 0.5);
  const auto& truth = bb.get<GroundTruth>();
  EXPECT_EQ(truth.robotName, "self");
  EXPECT_EQ(truth.robots.size(), 6u);  // everyone but self
  EXPECT_TRUE(truth.robots[0].teammate);
  EXPECT_TRUE(truth.robots[1].teammate);
  EXPECT_FALSE(truth.robots[2].teammate);
  EXPECT_TRUE(truth.cameraPose.translation.isApprox(world->cameraPose(0).translation));
  EXPECT_EQ(bb.get<FieldDimensions>().name, "kidsize-2011");
  EXPECT_EQ(bb.get<RobotDescription>().name, "DD2010");
  EXPECT_THROW(world->fillInputs(3, bb), std::logic_error);  // a static robot has no camera
}

TEST(World, CameraImageSurvivesABinaryRoundTrip) {
  auto world = makeTestWorld({}, {}, true);
  CameraImage image;
  world->renderImage(0, image.image);
  image.timestamp = 1.5;
  std::stringstream buffer;
  fovea::typeOps<CameraImage>().saveBinary(&image, buffer);
  CameraImage loaded;
  fovea::typeOps<CameraImage>().loadBinary(&loaded, buffer);
  EXPECT_EQ(loaded.timestamp, 1.5);
  ASSERT_EQ(loaded.image.size(), image.image.size());
  EXPECT_EQ(cv::norm(loaded.image, image.image, cv::NORM_INF), 0.0);
}

TEST(Determinism, SameSeedSameImagesDifferentSeedDifferentNoise) {
  auto run = [](std::uint64_t seed) {
    auto world = fovea::SimulatedWorld::fromFiles("configs/scenarios/fig2.yaml", seed);
    fovea::Blackboard bb;
    std::size_t hash = 0;
    for (int cycle = 0; cycle < 20; ++cycle) {
      world->fillInputs(0, bb);
      hash = hash * 31 + imageHash(bb.get<CameraImage>().image);
      world->applyRequests(0, head(0.05 * cycle, 0.3), velocity(0.2, 0.0, 0.1));
      world->step(0.033);
    }
    return std::make_pair(hash, bb.get<OdometryData>().pose.x);
  };
  const auto a = run(7);
  const auto b = run(7);
  const auto c = run(8);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(World, SeveralCognitionRobotsSeeEachOtherButNotThemselves) {
  fovea::ScenarioRobot other;
  other.name = "other";
  other.opponent = true;
  other.controller = fovea::Controller::cognition;
  other.start = fovea::Pose2(1.0, 0.0, M_PI);
  auto world = makeTestWorld({other});
  ASSERT_EQ(world->cognitionRobots(), (std::vector<std::size_t>{0, 1}));
  fovea::Blackboard a, b;
  world->fillInputs(0, a);
  world->fillInputs(1, b);
  const FieldColour black = world->field().colour("robot");
  for (std::size_t i : {0u, 1u}) {
    const std::size_t seen = 1 - i;
    const cv::Mat& image = (i == 0 ? a : b).get<CameraImage>().image;
    const Eigen::Vector2d xy = world->robotPose(seen).translation();
    const auto pixel = world->camera(i).project(world->cameraPose(i), Eigen::Vector3d(xy.x(), xy.y(), 0.3));
    ASSERT_TRUE(pixel && world->camera(i).inImage(*pixel));
    const cv::Vec3b c = image.at<cv::Vec3b>(static_cast<int>(pixel->y()), static_cast<int>(pixel->x()));
    // Pixel noise of a few levels around the robots' black.
    EXPECT_NEAR(c[2], black.r, 20);
    EXPECT_NEAR(c[1], black.g, 20);
    EXPECT_NEAR(c[0], black.b, 20);
    const auto& truth = (i == 0 ? a : b).get<GroundTruth>();
    ASSERT_EQ(truth.robots.size(), 1u);
    EXPECT_FALSE(truth.robots[0].teammate);
  }
}
