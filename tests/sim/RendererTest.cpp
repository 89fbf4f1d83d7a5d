#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "SimTestScene.h"

namespace {

struct Rgb {
  int r, g, b;
};

Rgb pixelAt(const cv::Mat& image, const Eigen::Vector2d& p) {
  const auto& c = image.at<cv::Vec3b>(static_cast<int>(p.y()), static_cast<int>(p.x()));
  return {c[2], c[1], c[0]};
}

bool same(const Rgb& a, const FieldColour& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

std::string show(const Rgb& c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

/// Where a field point appears in robot 0's image; fails the test if it is not in view.
Eigen::Vector2d pixelOf(const fovea::SimulatedWorld& world, const Eigen::Vector3d& point) {
  const auto p = world.camera(0).project(world.cameraPose(0), point);
  EXPECT_TRUE(p && world.camera(0).inImage(*p)) << point.transpose();
  return p ? *p : Eigen::Vector2d(0, 0);
}

cv::Mat cleanImage(const fovea::SimulatedWorld& world) {
  cv::Mat image;
  world.renderer(0).renderClean(world.cameraPose(0), world.dynamicScene(0), image);
  return image;
}

}  // namespace

TEST(Renderer, ProjectedFieldPointsHaveTheirColours) {
  auto world = makeTestWorld();
  const cv::Mat image = cleanImage(*world);
  ASSERT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(image.cols, 640);
  ASSERT_EQ(image.rows, 480);
  const auto& f = world->field();
  // On the halfway line, on the centre circle, between lines, on the goal area's front line.
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {0.0, 0.3, 0.0})), f.colour("line")));
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {0.6, 0.0, 0.0})), f.colour("line")));
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {2.4, 0.5, 0.0})), f.colour("line")));
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {0.3, 0.25, 0.0})), f.colour("carpet")));
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {1.5, -0.4, 0.0})), f.colour("carpet")));
  // 2.5 cm beside the halfway line's 5 cm stroke is carpet again.
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {0.045, 0.3, 0.0})), f.colour("carpet")));
  // The yellow goal's posts and crossbar, and the ball.
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {3.0, 0.8, 0.4})), f.colour("yellow")));
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {3.0, 0.0, 0.87})), f.colour("yellow")));
  world->setBall({0.8, -0.3}, {0.0, 0.0});
  const cv::Mat withBall = cleanImage(*world);
  const double r = 0.5 * f.ballDiameter;
  EXPECT_TRUE(same(pixelAt(withBall, pixelOf(*world, {0.8, -0.3, r})), f.colour("ball")));
}

TEST(Renderer, SkyAboveAndGroundBelowTheHorizonOfALevelCamera) {
  auto world = makeTestWorld();
  world->setHeadAngles(0, 0.0, 0.0);
  const cv::Mat image = cleanImage(*world);
  const auto horizon = world->camera(0).horizon(world->cameraPose(0));
  ASSERT_NEAR(*horizon.rowAt(20.0), 240.0, 1e-9);
  const auto& f = world->field();
  // Pixel rows whose centre is above row 240 look up; the rows below see the far floor, then the carpet.
  EXPECT_TRUE(same(pixelAt(image, {20.0, 239.0}), f.colour("background"))) << show(pixelAt(image, {20.0, 239.0}));
  EXPECT_TRUE(same(pixelAt(image, {20.0, 100.0}), f.colour("background")));
  EXPECT_TRUE(same(pixelAt(image, {20.0, 240.0}), f.colour("floor"))) << show(pixelAt(image, {20.0, 240.0}));
  EXPECT_TRUE(same(pixelAt(image, {20.0, 470.0}), f.colour("carpet")));
}

TEST(Renderer, HorizonFollowsTheHeadTilt) {
  auto world = makeTestWorld();
  world->setHeadAngles(0, 0.0, 0.3);
  const cv::Mat image = cleanImage(*world);
  const auto row = world->camera(0).horizon(world->cameraPose(0)).rowAt(20.5);
  ASSERT_TRUE(row);
  const int above = static_cast<int>(std::floor(*row - 0.5)) - 1;
  const auto& f = world->field();
  EXPECT_TRUE(same(pixelAt(image, {20.0, double(above)}), f.colour("background")));
  EXPECT_FALSE(same(pixelAt(image, {20.0, double(above + 3)}), f.colour("background")));
}

TEST(Renderer, AnObstacleOccludesTheLineBehindIt) {
  const Eigen::Vector3d linePoint(0.0, 0.1, 0.0);
  auto free = makeTestWorld();
  const Eigen::Vector2d pixel = pixelOf(*free, linePoint);
  EXPECT_TRUE(same(pixelAt(cleanImage(*free), pixel), free->field().colour("line")));

  // A pole on the sight line from the camera (at x = -0.97) to the line point, half-way there.
  fovea::ScenarioObstacle pole;
  pole.position = {-0.5, 0.05};
  pole.radius = 0.05;
  pole.height = 0.9;
  auto blocked = makeTestWorld({}, {pole});
  const cv::Mat image = cleanImage(*blocked);
  EXPECT_TRUE(same(pixelAt(image, pixel), blocked->field().colour("robot"))) << show(pixelAt(image, pixel));
  // The line stays visible next to the pole.
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*blocked, {0.0, -0.5, 0.0})), blocked->field().colour("line")));
}

TEST(Renderer, NearerObjectWinsAndOwnBodyIsInvisible) {
  fovea::ScenarioRobot opponent;
  opponent.name = "opponent";
  opponent.opponent = true;
  opponent.start = fovea::Pose2(2.0, 0.6, 0.0);  // on the sight line to the yellow goal's left post
  auto world = makeTestWorld({opponent});
  const cv::Mat image = cleanImage(*world);
  // The post at (3, 0.8) is behind the opponent's body at the same bearing and height.
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {3.0, 0.8, 0.3})), world->field().colour("robot")));
  // The post's upper part above the 0.6 m robot is still seen.
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {3.0, 0.8, 0.8})), world->field().colour("yellow")));
  // Looking straight down at its own feet, the robot sees carpet, not its own body.
  world->setHeadAngles(0, 0.0, 1.2217);
  const cv::Mat down = cleanImage(*world);
  EXPECT_TRUE(same(pixelAt(down, {320.0, 400.0}), world->field().colour("carpet")));
}

TEST(Renderer, LandmarkPoleBandsInOrder) {
  auto world = makeTestWorld();
  world->setRobotPose(0, fovea::Pose2(0.0, 0.5, 1.5707963267948966));  // facing the yellow-blue-yellow pole at (0, 2.4)
  world->setHeadAngles(0, 0.0, 0.0);
  const cv::Mat image = cleanImage(*world);
  const auto& f = world->field();
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {0.0, 2.3, 0.1})), f.colour("yellow")));
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {0.0, 2.3, 0.3})), f.colour("blue")));
  EXPECT_TRUE(same(pixelAt(image, pixelOf(*world, {0.0, 2.3, 0.5})), f.colour("yellow")));
}

TEST(Renderer, PixelNoiseHasTheConfiguredSpreadAndBlurSmearsEdges) {
  auto world = makeTestWorld({}, {}, true, 3);
  cv::Mat noisy;
  world->renderImage(0, noisy);
  const cv::Mat clean = cleanImage(*world);
  cv::Mat diff;
  cv::subtract(noisy, clean, diff, cv::noArray(), CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  EXPECT_NEAR(stddev[0], world->description(0).camera.pixelNoise, 0.5);  // clipping at 0 and 255 trims it a little
  EXPECT_NEAR(mean[0], 0.0, 0.5);

  // A tilt at 3 rad/s during a 10 ms exposure smears by 3 * 0.01 * f = 15 px vertically.
  const fovea::Renderer& r = world->renderer(0);
  std::mt19937_64 rng(1);
  fovea::RenderSettings blurOnly;
  blurOnly.exposureTime = 0.01;
  blurOnly.textureResolution = 0.01;
  fovea::Renderer blurring(world->field(), r.camera(), blurOnly, rng);
  cv::Mat still, moving;
  blurring.render(world->cameraPose(0), world->dynamicScene(0), {0.0, 0.0}, still, rng);
  blurring.render(world->cameraPose(0), world->dynamicScene(0), {0.0, 3.0}, moving, rng);
  EXPECT_EQ(cv::norm(still, clean, cv::NORM_INF), 0.0);
  const Eigen::Vector2d edge = pixelOf(*world, {2.4, 0.5, 0.0});  // a far line, ~2 px tall in the image
  const Rgb line = pixelAt(still, edge);
  const Rgb smeared = pixelAt(moving, edge);
  EXPECT_LT(smeared.r, line.r - 50);  // white mixed with green
  EXPECT_GT(smeared.g, 100);
}

TEST(Renderer, CurrentFieldWithWhiteGoalsAndTheModernRobot) {
  fovea::Scenario s;
  fovea::ScenarioRobot self;
  self.name = "self";
  self.controller = fovea::Controller::cognition;
  self.start = fovea::Pose2(1.0, 0.0, 0.0);
  s.robots = {self};
  s.ball.position = {0.0, 2.0};
  auto robot = fovea::loadRobot("robots/modern-kidsize.yaml");
  robot.camera.pixelNoise = 0.0;
  fovea::SimulatedWorld world(s, fovea::loadField("configs/fields/kidsize-2024.yaml"), {robot}, 1);
  world.setHeadAngles(0, 0.0, 0.2);
  const cv::Mat image = cleanImage(world);
  const auto& f = world.field();
  EXPECT_TRUE(same(pixelAt(image, pixelOf(world, {4.5, 1.35, 0.6})), f.colour("white")));  // left post
  EXPECT_TRUE(same(pixelAt(image, pixelOf(world, {2.5, 0.0, 0.0})), f.colour("line")));    // penalty area front line
  EXPECT_TRUE(same(pixelAt(image, pixelOf(world, {3.0, 0.0, 0.0})), f.colour("line")));    // penalty mark
  EXPECT_TRUE(same(pixelAt(image, pixelOf(world, {2.2, 0.5, 0.0})), f.colour("carpet")));
}
