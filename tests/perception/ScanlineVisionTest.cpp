#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "VisionMeasures.h"
#include "fovea/math/GroundProjection.h"

namespace {

TEST(ScanlineVision, ObstaclePoleAt1To3MetresWithinTheProjectionError) {
  // Limits: a few pixels of foot quantisation and the camera matrix's tilt noise (head joint 0.005
  // and torso IMU 0.01 rad, together 0.011 rad) projected, whose mean magnitude is about
  // 0.8 (h^2 + d^2) / h 0.011 = 0.02, 0.07 and 0.15 m at 1, 2 and 3 m.
  for (const auto& [d, meanLimit, maxLimit] : {std::array{1.0, 0.03, 0.08}, std::array{2.0, 0.09, 0.25}, std::array{3.0, 0.18, 0.5}}) {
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

// The grid itself, seen through an all-green image where every column runs free from its start
// to the horizon: at every row, neighbouring columns are at most a third of the smallest ball of
// that row apart. (On a rendered field, columns legitimately end below a row at a goal post's foot
// or at the carpet's edge, so a gap there says nothing about the grid.) The smallest ball of a row
// is at one of its ends, where the ground is farther than in the image centre.
TEST(ScanlineVision, ScanGridLetsABallSpanEnoughScanlines) {
  for (const double tilt : {0.25, 0.45, 0.7}) {
    VisionRig::Setup setup;
    setup.robot = fovea::Pose2(-3.0, 0.0, 0.0);
    setup.noisy = false;
    VisionRig rig(setup);
    rig.setHead(0.0, tilt);
    rig.frame();
    rig.blackboard().get<CameraImage>().image.setTo(cv::Scalar(50, 140, 40));
    rig.rerun();
    const auto& lines = rig.obstacles().scanlines;
    ASSERT_FALSE(lines.empty());
    const fovea::CameraModel camera(640, 480, 1.1345);
    const fovea::Pose3 pose = rig.cameraMatrix().cameraInRobot;
    int rowsChecked = 0;
    // The top rows lie above the last sample of a column (at most maxSampleStep from the top).
    for (int v = 12; v < 480; v += 5) {
      const double left = fovea::apparentDiameter(camera, pose, {0.5, v + 0.5}, 0.065, 0.0325);
      const double right = fovea::apparentDiameter(camera, pose, {639.5, v + 0.5}, 0.065, 0.0325);
      if (left <= 0.0 || right <= 0.0) continue;
      std::vector<double> columns;
      for (const auto& s : lines)
        if (s.imageStart.y() >= v + 0.5 && s.imageEnd.y() <= v + 0.5) columns.push_back(s.imageStart.x());
      ASSERT_GE(columns.size(), 2u) << "row " << v;
      std::sort(columns.begin(), columns.end());
      double gap = columns.front() + 0.5;
      for (std::size_t i = 1; i < columns.size(); ++i) gap = std::max(gap, columns[i] - columns[i - 1]);
      EXPECT_LE(gap, std::max(2.0, std::min(left, right) / 3.0) + 1e-9) << "tilt " << tilt << " row " << v;
      ++rowsChecked;
    }
    EXPECT_GT(rowsChecked, 40) << tilt;
    // Coarse near the robot: the bottom row is not sampled at the finest spacing.
    const auto bottom = std::count_if(lines.begin(), lines.end(), [](const ObstacleScanline& s) { return s.imageStart.y() > 470; });
    EXPECT_LE(bottom, 640 / 8) << tilt;
  }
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

// Every column through a pole meets it: coarse ones at the bottom band, finer ones (starting
// higher in the image) at a band above, hiding the foot. That is still one pole, with its full
// band order and the foot that is visible.
TEST(ScanlineVision, OnePolePerPoleWhateverBandEachScanlineMet) {
  for (const double dist : {0.8, 1.2, 1.8, 2.5}) {
    for (const double tiltOffset : {0.0, 0.2}) {
      VisionRig::Setup setup;
      setup.robot = fovea::Pose2(0.3, 2.4 - dist, 1.5708);
      VisionRig rig(setup);
      rig.setHead(0.05, tiltToLookAt(dist) + tiltOffset);
      rig.frame();
      const auto& poles = rig.landmarks().poles;
      ASSERT_EQ(poles.size(), 1u) << dist << " " << tiltOffset;
      // Looking down, the top band can leave the image: the bands seen are the bottom ones.
      const std::vector<std::string> all{"yellow", "blue", "yellow"};
      const auto& bands = poles[0].bands;
      ASSERT_GE(bands.size(), tiltOffset == 0.0 ? 3u : 2u) << dist << " " << tiltOffset;
      EXPECT_TRUE(std::equal(bands.begin(), bands.end(), all.begin())) << dist << " " << tiltOffset;
      EXPECT_TRUE(poles[0].observation.footVisible) << dist << " " << tiltOffset;
      const Eigen::Vector2d truth = rig.toRobot({0.0, 2.4});
      EXPECT_LT((poles[0].observation.position - truth).norm(), 0.1 + 0.05 * dist) << dist << " " << tiltOffset;
    }
  }
}

// Two poles in one image (the modern robot's 80 deg field of view, from behind the own goal
// line's end of the field) are two percepts, left to right, each with its own band order.
TEST(ScanlineVision, TwoPolesGiveTwoPercepts) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(-3.5, 0.0, 0.0);
  setup.robotFile = "robots/modern-kidsize.yaml";
  VisionRig rig(setup);
  rig.setHead(0.0, std::atan2(0.74, 4.2));
  rig.frame();
  const auto& poles = rig.landmarks().poles;
  ASSERT_EQ(poles.size(), 2u);
  EXPECT_EQ(poles[0].bands, (std::vector<std::string>{"yellow", "blue", "yellow"}));
  EXPECT_EQ(poles[1].bands, (std::vector<std::string>{"blue", "yellow", "blue"}));
  EXPECT_LT((poles[0].observation.position - rig.toRobot({0.0, 2.4})).norm(), 0.4);
  EXPECT_LT((poles[1].observation.position - rig.toRobot({0.0, -2.4})).norm(), 0.4);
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

// Facing either goal, straight and obliquely, near and far: every post that gets a side gets the
// right one (checked against the post it actually is), and posts seen together get one each.
TEST(ScanlineVision, GoalPostSidesFacingBothGoalsAndObliquely) {
  int posts = 0, withSide = 0;
  for (const bool yellow : {true, false}) {
    const double goalX = yellow ? 3.0 : -3.0;
    for (const double dist : {1.5, 2.5, 4.0}) {
      for (const double y : {-1.2, 0.0, 1.2}) {
        for (const double look : {-0.35, 0.0, 0.35}) {
          VisionRig::Setup setup;
          const double x = yellow ? goalX - dist : goalX + dist;
          const double towards = std::atan2(-y, goalX - x);
          setup.robot = fovea::Pose2(x, y, towards + look);
          VisionRig rig(setup);
          rig.setHead(-look, tiltToLookAt(dist) - 0.1);
          rig.frame();
          const FieldGoal& goal = rig.world().field().goals[yellow ? 1 : 0];
          ASSERT_EQ(goal.colour, yellow ? "yellow" : "blue");
          for (const auto& p : rig.landmarks().goalPosts) {
            ASSERT_EQ(p.colour, goal.colour);
            ++posts;
            // Which post it is, by bearing (reliable also when the foot is hidden).
            const Eigen::Vector2d left = rig.toRobot(goal.leftPost);
            const Eigen::Vector2d right = rig.toRobot(goal.rightPost);
            const double toLeft = std::abs(p.observation.bearing - std::atan2(left.y(), left.x()));
            const double toRight = std::abs(p.observation.bearing - std::atan2(right.y(), right.x()));
            const bool isLeft = toLeft < toRight;
            ASSERT_LT(std::min(toLeft, toRight), 0.03) << x << " " << y << " " << look;
            if (p.side == GoalPostPercept::Side::unknown) continue;
            ++withSide;
            EXPECT_EQ(p.side, isLeft ? GoalPostPercept::Side::left : GoalPostPercept::Side::right)
                << (yellow ? "yellow" : "blue") << " from " << x << " " << y << " look " << look;
          }
          if (rig.landmarks().goalPosts.size() == 2) {
            EXPECT_NE(rig.landmarks().goalPosts[0].side, GoalPostPercept::Side::unknown) << x << " " << y << " " << look;
          }
        }
      }
    }
  }
  EXPECT_GT(posts, 60);
  EXPECT_GT(withSide, 0.8 * posts);
}

// The 2024 field's goals are white, the colour of the lines, which are free on the scanlines: a
// post is the white that rises above the ground up to the horizon.
TEST(ScanlineVision, WhiteGoalPostsOnThe2024Field) {
  for (const auto& [x, y, theta] : {std::array{2.0, 0.0, 0.0}, std::array{2.0, -0.4, 0.0}, std::array{2.5, 1.2, -0.35},
                                    std::array{-2.5, 0.0, 3.14159}}) {
    VisionRig::Setup setup;
    setup.robot = fovea::Pose2(x, y, theta);
    setup.robotFile = "robots/modern-kidsize.yaml";
    setup.fieldFile = "configs/fields/kidsize-2024.yaml";
    VisionRig rig(setup);
    const FieldGoal& goal = rig.world().field().goals[x > 0.0 ? 1 : 0];
    const Eigen::Vector2d centre = 0.5 * (rig.toRobot(goal.leftPost) + rig.toRobot(goal.rightPost));
    rig.setHead(std::atan2(centre.y(), centre.x()), std::atan2(0.74, centre.norm()) - 0.15);
    rig.frame();
    const auto& posts = rig.landmarks().goalPosts;
    ASSERT_EQ(posts.size(), 2u) << x << " " << y;
    EXPECT_EQ(posts[0].side, GoalPostPercept::Side::left) << x << " " << y;
    EXPECT_EQ(posts[1].side, GoalPostPercept::Side::right) << x << " " << y;
    for (const auto& p : posts) {
      EXPECT_EQ(p.colour, "white");
      EXPECT_TRUE(p.observation.footVisible);
      const Eigen::Vector2d truth = rig.toRobot(p.side == GoalPostPercept::Side::left ? goal.leftPost : goal.rightPost);
      EXPECT_LT((p.observation.position - truth).norm(), 0.1 + 0.05 * truth.norm()) << x << " " << y;
    }
    EXPECT_TRUE(rig.landmarks().poles.empty());
  }
}

// Lines, the centre circle and the penalty marks are white too, but lie on the ground.
TEST(ScanlineVision, NoWhitePostsFromFieldLines) {
  for (const auto& [x, y, theta, tilt] : {std::array{-1.0, -2.0, 1.5708, 0.5}, std::array{0.0, 0.0, 1.5708, 0.3},
                                          std::array{0.0, -3.2, 1.5708, 0.3}, std::array{0.0, -1.0, 0.0, 0.8}}) {
    VisionRig::Setup setup;
    setup.robot = fovea::Pose2(x, y, theta);
    setup.robotFile = "robots/modern-kidsize.yaml";
    setup.fieldFile = "configs/fields/kidsize-2024.yaml";
    VisionRig rig(setup);
    rig.setHead(0.0, tilt);
    rig.frame();
    EXPECT_TRUE(rig.landmarks().goalPosts.empty()) << x << " " << y << " " << theta;
  }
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
