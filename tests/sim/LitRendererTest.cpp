// The renderer's lighting (a scenario's `lighting:`): deterministic, the light where the
// lighting section puts it (gradient, shadows, colour cast, vignetting), the hall's walls, doors
// and clutter beyond the carpet, and flat light without it.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "FieldLoader.h"
#include "RobotLoader.h"
#include "Scenario.h"
#include "SimulatedWorld.h"

namespace {

std::unique_ptr<fovea::SimulatedWorld> litWorld(const std::optional<fovea::Lighting>& lighting,
                                                const fovea::Pose2& pose, std::uint64_t seed = 1,
                                                double whiteBalance = 0.0,
                                                std::vector<fovea::ScenarioObstacle> obstacles = {}) {
  fovea::Scenario s;
  fovea::ScenarioRobot self;
  self.name = "self";
  self.controller = fovea::Controller::cognition;
  self.start = pose;
  s.robots = {self};
  s.ball.position = {20.0, 20.0};
  s.obstacles = std::move(obstacles);
  s.lighting = lighting;
  auto robot = fovea::loadRobot("robots/modern-kidsize.yaml");
  robot.camera.pixelNoise = 0.0;
  robot.camera.exposureTime = 0.0;
  fovea::RobotErrors errors;
  errors.whiteBalance = whiteBalance;
  return std::make_unique<fovea::SimulatedWorld>(s, fovea::loadField("configs/fields/kidsize-2024.yaml"),
                                                 std::vector<RobotDescription>{robot}, seed,
                                                 std::vector<fovea::RobotErrors>{errors});
}

/// A 0.9 m pole at (1.2, 0) seen from (-2.5, 0) looking along +x, the light 45 deg high with
/// shadows; `l` sets the rest.
std::unique_ptr<fovea::SimulatedWorld> poleWorld(fovea::Lighting l) {
  l.elevation = M_PI / 4;
  l.shadows = true;
  fovea::ScenarioObstacle pole;
  pole.position = {1.2, 0.0};
  pole.radius = 0.1;
  pole.height = 0.9;
  auto world = litWorld(l, fovea::Pose2(-2.5, 0.0, 0.0), 1, 0.0, {pole});
  world->setHeadAngles(0, 0.0, 0.35);
  return world;
}

fovea::Lighting hall() { return *fovea::loadScenario("configs/scenarios/kidsize-2024-hall.yaml").lighting; }

cv::Mat image(fovea::SimulatedWorld& world) {
  cv::Mat m;
  world.renderImage(0, m);
  return m.clone();
}

cv::Vec3b at(fovea::SimulatedWorld& world, const cv::Mat& m, const Eigen::Vector3d& point) {
  const auto p = world.camera(0).project(world.cameraPose(0), point);
  EXPECT_TRUE(p && world.camera(0).inImage(*p)) << point.transpose();
  if (!p || !world.camera(0).inImage(*p)) return {};
  return m.at<cv::Vec3b>(static_cast<int>(p->y()), static_cast<int>(p->x()));
}

int sum(const cv::Vec3b& c) { return c[0] + c[1] + c[2]; }

}  // namespace

TEST(LitRenderer, SameSeedSamePixelsOtherSeedOtherHall) {
  fovea::Lighting l = hall();
  auto a = litWorld(l, fovea::Pose2(2.0, 0.0, 0.0), 3, 5500.0);
  auto b = litWorld(l, fovea::Pose2(2.0, 0.0, 0.0), 3, 5500.0);
  for (auto* w : {a.get(), b.get()}) w->setHeadAngles(0, 0.4, 0.1);
  const cv::Mat ia = image(*a);
  EXPECT_EQ(cv::norm(ia, image(*b), cv::NORM_INF), 0.0);
  l.seed += 1;  // other people, furniture and white objects
  l.people = 30;
  auto c = litWorld(l, fovea::Pose2(2.0, 0.0, 0.0), 3, 5500.0);
  c->setHeadAngles(0, 0.4, 0.1);
  EXPECT_GT(cv::norm(ia, image(*c), cv::NORM_L1), 0.0);
}

TEST(LitRenderer, WithoutLightingTheCarpetIsFlat) {
  auto world = litWorld(std::nullopt, fovea::Pose2(-2.0, 0.0, 0.0), 1, 5500.0);
  world->setHeadAngles(0, 0.0, 0.5);
  const cv::Mat m = image(*world);
  const FieldColour carpet = world->field().colour("carpet");
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(-1.2, 0.4, 0.0), Eigen::Vector3d(-0.8, -0.6, 0.0)}) {
    const cv::Vec3b c = at(*world, m, p);
    EXPECT_EQ(c, cv::Vec3b(carpet.b, carpet.g, carpet.r));
  }
}

TEST(LitRenderer, GradientTowardsTheWindowsAndShadowAwayFromThem) {
  fovea::Lighting l;
  l.gradient = 0.6;
  l.azimuth = M_PI / 2;  // light from the left (+y)
  auto world = poleWorld(l);
  const cv::Mat m = image(*world);
  // The gradient: 1 m further to the left is 0.6 * 1 / extent brighter.
  EXPECT_GT(sum(at(*world, m, {-0.5, 1.0, 0.0})), sum(at(*world, m, {-0.5, -1.0, 0.0})) + 10);
  // The pole's shadow falls to the right (-y), 0.9 m long at 45 deg: dark at y = -0.5, not at +0.5.
  const int shadow = sum(at(*world, m, {1.2, -0.5, 0.0}));
  const int mirror = sum(at(*world, m, {1.2, 0.5, 0.0}));
  const int besideShadow = sum(at(*world, m, {1.5, -0.5, 0.0}));
  EXPECT_LT(shadow, 0.8 * besideShadow);
  EXPECT_GT(mirror, besideShadow);  // the gradient again
  // The pole's lit side (towards +y) is brighter than the side away from the light.
  const cv::Vec3b lit = at(*world, m, {1.13, 0.07, 0.5});
  const cv::Vec3b dark = at(*world, m, {1.13, -0.07, 0.5});
  EXPECT_GT(sum(lit), 1.3 * sum(dark));
}

TEST(LitRenderer, WhiteBalanceCastAndVignetting) {
  fovea::Lighting l;
  l.colourTemperature = 3500.0;  // warm light, camera balanced for daylight: everything reddish
  l.vignetting = 0.4;
  auto world = litWorld(l, fovea::Pose2(-2.0, 0.0, 0.0), 1, 6500.0);
  world->setHeadAngles(0, 0.0, 1.2);  // at the carpet before the feet: no lines
  const cv::Mat m = image(*world);
  const cv::Vec3b centre = m.at<cv::Vec3b>(240, 320);
  const cv::Vec3b corner = m.at<cv::Vec3b>(2, 2);
  const FieldColour carpet = world->field().colour("carpet");
  EXPECT_GT(centre[2], carpet.r + 10);  // red up
  EXPECT_LT(centre[0], carpet.b - 5);   // blue down
  EXPECT_NEAR(centre[1], carpet.g, 2);  // green is the reference
  // 0.4 of the brightness lost in the very corner.
  EXPECT_NEAR(corner[1], 0.6 * centre[1], 3.0);
}

TEST(LitRenderer, HallWallsDoorsAndClutterBeyondTheCarpet) {
  fovea::Lighting l = hall();
  l.people = l.furniture = l.whiteObjects = 0;  // nothing in front of the wall
  auto world = litWorld(l, fovea::Pose2(2.0, 0.3, 0.0), 1, 0.0);
  world->setHeadAngles(0, 0.0, 0.05);
  const cv::Mat m = image(*world);
  const double wallX = world->field().carpetHalfLength() + l.hallMargin;
  // The door behind the opponent goal (the scenario's, at y = 0.3, seen over the crossbar) is
  // whiter than the wall beside it; the floor between carpet and wall is the floor's colour.
  const cv::Vec3b door = at(*world, m, {wallX - 0.01, 0.3, 1.9});
  const cv::Vec3b wall = at(*world, m, {wallX - 0.01, 1.6, 1.9});
  EXPECT_GT(sum(door), sum(wall) + 15);
  EXPECT_GT(std::min({door[0], door[1], door[2]}), 150);
  const cv::Vec3b floor = at(*world, m, {6.5, -1.0, 0.0});
  EXPECT_LT(sum(floor), sum(wall) - 100);
  // With people and white objects placed, some of the wall's pixels change, none of the carpet's.
  l.people = 20;
  l.whiteObjects = 20;
  auto crowded = litWorld(l, fovea::Pose2(2.0, 0.3, 0.0), 1, 0.0);
  crowded->setHeadAngles(0, 0.0, 0.05);
  const cv::Mat c = image(*crowded);
  cv::Mat changed;
  cv::compare(m, c, changed, cv::CMP_NE);
  EXPECT_GT(cv::countNonZero(changed.reshape(1)), 500);
  const cv::Vec3b carpetBefore = at(*world, m, {4.0, -0.5, 0.0});
  EXPECT_EQ(carpetBefore, at(*crowded, c, {4.0, -0.5, 0.0}));
}

TEST(LitRenderer, ShadowsTurnWithTheLightsDrift) {
  fovea::Lighting l;
  l.azimuth = M_PI / 2;           // from the left at time 0 ...
  l.drift = -(M_PI / 2) / 100.0;  // ... from +x (azimuth 0) after 100 s
  auto world = poleWorld(l);
  fovea::RenderScene scene = world->dynamicScene(0);
  cv::Mat early, late;
  world->renderer(0).renderClean(world->cameraPose(0), scene, early);
  scene.time = 100.0;
  world->renderer(0).renderClean(world->cameraPose(0), scene, late);
  // At time 0 the shadow points to -y; after 100 s the light comes from +x: the shadow points to
  // -x, towards the camera.
  const Eigen::Vector3d right(1.2, -0.5, 0.0);
  const Eigen::Vector3d beside(1.5, -0.5, 0.0);
  EXPECT_LT(sum(at(*world, early, right)), 0.8 * sum(at(*world, early, beside)));
  EXPECT_NEAR(sum(at(*world, late, right)), sum(at(*world, late, beside)), 12);
  const Eigen::Vector3d front(0.9, 0.0, 0.0);
  const Eigen::Vector3d frontSide(0.9, 0.4, 0.0);
  EXPECT_LT(sum(at(*world, late, front)), 0.8 * sum(at(*world, late, frontSide)));
  EXPECT_NEAR(sum(at(*world, early, front)), sum(at(*world, early, frontSide)), 12);
}
