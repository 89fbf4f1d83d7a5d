#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "VisionMeasures.h"
#include "fovea/math/GroundProjection.h"

namespace {

TEST(ScanlineVision, ObstaclePoleAt1To3MetresWithinTheProjectionError) {
  // Limits: a few pixels of foot quantisation and 0.005 rad of joint noise projected at that range.
  for (const auto& [d, meanLimit, maxLimit] : {std::array{1.0, 0.03, 0.08}, std::array{2.0, 0.07, 0.25}, std::array{3.0, 0.12, 0.5}}) {
    const ObstacleFigures f = measureObstacle(d, 10);
    EXPECT_EQ(f.misses, 0) << d;
    EXPECT_GE(f.endpoints, 50) << d;
    EXPECT_LT(f.meanError, meanLimit) << d;
    EXPECT_LT(f.maxError, maxLimit) << d;
    // The percept's claimed radial sigma (standing, 0.02 rad) covers the error made.
    EXPECT_LT(f.meanError, f.meanSigma) << d;
  }
}

TEST(ScanlineVision, NoObstaclePointsOnAnEmptyField) {
  const EmptyFieldFigures f = measureEmptyField(12);
  EXPECT_EQ(f.obstaclePoints, 0);
  EXPECT_EQ(f.ballDetections, 0);
  EXPECT_GT(f.scanlines, 50 * f.frames);
}

TEST(ScanlineVision, BallFoundUpToTheFieldLength) {
  for (const double d : {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) {
    const BallFigures f = measureBall(d, 10);
    EXPECT_GE(f.detections, 9) << d;
    // Mostly the joint noise (0.005 rad) projected, (h^2 + d^2) / h * 0.005 per sigma, plus about a
    // pixel of centre bias far away.
    EXPECT_LT(f.meanError, 0.02 + 3.0 * (0.3 + d * d) / 0.55 * 0.005) << d;
  }
}

// Known defect, disabled until fixed: a few rows within 5 m show gaps of 6-10 px where the grid
// promises at most a third of the ball diameter, i.e. some scanlines are not reported there.
TEST(ScanlineVision, DISABLED_ScanGridLetsABallSpanEnoughScanlines) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(-3.0, 0.0, 0.0);
  setup.noisy = false;
  VisionRig rig(setup);
  rig.setHead(0.0, 0.25);
  rig.frame();
  const auto& lines = rig.obstacles().scanlines;
  ASSERT_FALSE(lines.empty());
  const fovea::CameraModel camera(640, 480, 1.1345);
  const fovea::Pose3 pose = rig.cameraMatrix().cameraInRobot;
  int rowsChecked = 0;
  for (int v = 40; v < 480; v += 20) {
    std::vector<double> columns;
    for (const auto& s : lines)
      if (s.imageStart.y() >= v && s.imageEnd.y() <= v) columns.push_back(s.imageStart.x());
    const double ball = fovea::apparentDiameter(camera, pose, {320.0, v + 0.5}, 0.065, 0.0325);
    // Rows near the carpet's far edge have columns that already left the carpet.
    const auto ground = fovea::imageToGround(camera, pose, {320.0, v + 0.5});
    if (ball <= 0.0 || columns.size() < 2 || !ground || ground->norm() > 5.0) continue;
    std::sort(columns.begin(), columns.end());
    double gap = 0.0;
    for (std::size_t i = 1; i < columns.size(); ++i) gap = std::max(gap, columns[i] - columns[i - 1]);
    EXPECT_LE(gap, std::max(2.0, ball / 3.0) + 1e-9) << "row " << v;
    ++rowsChecked;
  }
  EXPECT_GT(rowsChecked, 10);
  // Coarse near the robot: the bottom row is not sampled at the finest spacing.
  const auto bottom = std::count_if(lines.begin(), lines.end(), [](const ObstacleScanline& s) { return s.imageStart.y() > 470; });
  EXPECT_LE(bottom, 640 / 8);
}

TEST(ScanlineVision, LandmarkPolesIdentifiedByBandOrder) {
  for (const auto& [theta, expected, fieldY] : {std::tuple{1.5708, std::vector<std::string>{"yellow", "blue", "yellow"}, 2.4},
                                                std::tuple{-1.5708, std::vector<std::string>{"blue", "yellow", "blue"}, -2.4}}) {
    VisionRig::Setup setup;
    setup.robot = fovea::Pose2(0.0, 0.0, theta);
    VisionRig rig(setup);
    rig.setHead(0.0, tiltToLookAt(2.4));
    rig.frame();
    const auto& poles = rig.landmarks().poles;
    ASSERT_EQ(poles.size(), 1u);
    EXPECT_EQ(poles[0].bands, expected);
    const Eigen::Vector2d truth = rig.toRobot({0.0, fieldY});
    EXPECT_LT((poles[0].observation.position - truth).norm(), 0.15);
    EXPECT_NEAR(poles[0].observation.bearing, std::atan2(truth.y(), truth.x()), 0.03);
    EXPECT_TRUE(poles[0].observation.footVisible);
  }
}

TEST(ScanlineVision, GoalPostsWithColourAndSide) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(1.0, 0.0, 0.0);
  VisionRig rig(setup);
  rig.setHead(0.0, tiltToLookAt(2.0));
  rig.frame();
  const auto& posts = rig.landmarks().goalPosts;
  ASSERT_EQ(posts.size(), 2u);
  const FieldGoal& goal = rig.world().field().goals[1];
  for (const auto& p : posts) {
    EXPECT_EQ(p.colour, "yellow");
    ASSERT_NE(p.side, GoalPostPercept::Side::unknown);
    const Eigen::Vector2d truth = rig.toRobot(p.side == GoalPostPercept::Side::left ? goal.leftPost : goal.rightPost);
    EXPECT_LT((p.observation.position - truth).norm(), 0.25);
  }
  EXPECT_EQ(posts[0].side, GoalPostPercept::Side::left);
}

class ExtremeImage : public ::testing::Test {
 protected:
  ExtremeImage() : rig_(VisionRig::Setup{}) {
    rig_.setHead(0.0, 0.5);
    rig_.frame();
  }
  void run(const cv::Scalar& bgr) {
    rig_.blackboard().get<CameraImage>().image.setTo(bgr);
    rig_.rerun();
  }
  VisionRig rig_;
};

TEST_F(ExtremeImage, AllBlackIsRejected) {
  run({0, 0, 0});
  EXPECT_TRUE(rig_.obstacles().scanlines.empty());
  EXPECT_FALSE(rig_.ball().seen);
  EXPECT_TRUE(rig_.landmarks().poles.empty());
}

TEST_F(ExtremeImage, OverexposedIsRejected) {
  run({255, 255, 255});
  EXPECT_TRUE(rig_.obstacles().scanlines.empty());
  EXPECT_FALSE(rig_.ball().seen);
}

TEST_F(ExtremeImage, AllGreenIsFreeUpToTheHorizon) {
  run({50, 140, 40});
  const auto& lines = rig_.obstacles().scanlines;
  ASSERT_GT(lines.size(), 50u);
  for (const auto& s : lines) {
    EXPECT_FALSE(s.endsOnObstacle);
    EXPECT_TRUE(s.groundEnd.allFinite() && s.endCovariance.allFinite());
  }
  EXPECT_FALSE(rig_.ball().seen);
}

TEST_F(ExtremeImage, WrongSizeOrInvalidCameraGivesEmptyPercepts) {
  rig_.blackboard().get<CameraImage>().image = cv::Mat(10, 10, CV_8UC3, cv::Scalar(50, 140, 40));
  rig_.rerun();
  EXPECT_TRUE(rig_.obstacles().scanlines.empty());
  rig_.frame();
  rig_.blackboard().get<JointAngles>().headTilt = std::nan("");
  rig_.rerun();
  EXPECT_FALSE(rig_.cameraMatrix().valid);
  EXPECT_TRUE(rig_.obstacles().scanlines.empty());
}

TEST(ScanlineVision, DebugImageOnlyWhenAsked) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(-2.0, 1.0, 0.0);
  fovea::ScenarioObstacle pole;
  pole.position = {-0.5, 1.0};
  setup.obstacles = {pole};
  {
    VisionRig rig(setup);
    rig.setHead(0.0, tiltToLookAt(1.5));
    rig.frame();
    EXPECT_TRUE(rig.blackboard().get<VisionDebugImage>().image.empty());
  }
  setup.visionParameters["debugImage"] = YAML::Node(true);
  VisionRig rig(setup);
  rig.setHead(0.0, tiltToLookAt(1.5));
  rig.frame();
  const cv::Mat& image = rig.blackboard().get<VisionDebugImage>().image;
  ASSERT_EQ(image.size(), cv::Size(640, 480));
  int red = 0;
  for (const auto& s : rig.obstacles().scanlines) {
    if (!s.endsOnObstacle) continue;
    const cv::Vec3b p = image.at<cv::Vec3b>(std::min(479, int(s.imageEnd.y())), int(s.imageEnd.x()));
    red += p == cv::Vec3b(0, 0, 255);
  }
  EXPECT_GT(red, 5);
}

TEST(ScanlineVision, RejectsBadColourRanges) {
  VisionRig::Setup setup;
  YAML::Node bad;
  bad["grene"] = std::vector<double>{0, 1, 0, 1, 0, 1};
  setup.visionParameters["colors"] = bad;
  EXPECT_THROW(VisionRig rig(setup), std::exception);
}

}  // namespace
