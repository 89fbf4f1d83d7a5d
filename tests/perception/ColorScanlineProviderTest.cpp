// ColorScanlineProvider: the scan grid laid out for the ball, the runs of each scanline, and the
// images it rejects (then every perceptor reports nothing).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "VisionMeasures.h"
#include "fovea/math/GroundProjection.h"

namespace {

// The grid itself, seen through an all-green image where every column runs free from its start
// to the horizon: at every row, neighbouring columns are at most a third of the smallest ball of
// that row apart. (On a rendered field, columns legitimately end below a row at a goal post's foot
// or at the carpet's edge, so a gap there says nothing about the grid.) The smallest ball of a row
// is at one of its ends, where the ground is farther than in the image centre.
TEST(ColorScanlineProvider, ScanGridLetsABallSpanEnoughScanlines) {
  for (const double tilt : {0.25, 0.45, 0.7}) {
    VisionRig::Setup setup;
    setup.robot = fovea::Pose2(-3.0, 0.0, 0.0);
    setup.noisy = false;
    VisionRig rig(setup);
    rig.setHead(0.0, tilt);
    rig.frame();
    rig.blackboard().get<CameraImage>().image.setTo(cv::Scalar(50, 140, 40));
    rig.rerun();
    const auto& lines = rig.scanlines().scanlines;
    ASSERT_FALSE(lines.empty());
    ASSERT_TRUE(rig.scanlines().plausible);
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
        if (!s.runs.empty() && s.runs.front().bottom >= v && s.runs.back().top <= v) columns.push_back(s.u + 0.5);
      ASSERT_GE(columns.size(), 2u) << "row " << v;
      std::sort(columns.begin(), columns.end());
      double gap = columns.front() + 0.5;
      for (std::size_t i = 1; i < columns.size(); ++i) gap = std::max(gap, columns[i] - columns[i - 1]);
      EXPECT_LE(gap, std::max(2.0, std::min(left, right) / 3.0) + 1e-9) << "tilt " << tilt << " row " << v;
      ++rowsChecked;
    }
    EXPECT_GT(rowsChecked, 40) << tilt;
    // Coarse near the robot: the bottom row is not sampled at the finest spacing.
    const auto bottom =
        std::count_if(lines.begin(), lines.end(), [](const ColorScanline& s) { return s.bottom > 470; });
    EXPECT_LE(bottom, 640 / 8) << tilt;
  }
}

// What the perceptors (and the coming line and field-boundary ones) rely on: a scanline's runs
// follow each other sample by sample up the column, change colour from run to run, and the last
// one holds the sample that ended the scan, as many of its kind since the last free sample as
// the stop rule asks; the obstacle perceptor's points come from scanlines that ended on black.
TEST(ColorScanlineProvider, RunsFollowTheColumnUpToWhereTheGroundEnds) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(-2.0, 1.0, 0.0);
  fovea::ScenarioObstacle robot;
  robot.position = {-0.5, 1.0};
  setup.obstacles = {robot};
  VisionRig rig(setup);
  rig.setHead(0.0, tiltToLookAt(1.5));
  rig.frame();
  const ColorScanlines& c = rig.scanlines();
  ASSERT_TRUE(c.plausible);
  std::map<ColorScanline::End, int> ends;
  for (const ColorScanline& s : c.scanlines) {
    if (s.runs.empty()) continue;
    ++ends[s.end];
    EXPECT_EQ(s.runs.front().bottom, s.bottom);
    const ColorClass last = s.runs.back().colour;
    int countSinceFree = 0;  // samples of the last run's class since the last free one
    for (std::size_t i = 0; i < s.runs.size(); ++i) {
      const ColorRun& r = s.runs[i];
      int v = r.bottom;
      for (int k = 1; k < r.samples; ++k) v -= c.rowStep[v];
      EXPECT_EQ(v, r.top) << "column " << s.u;
      if (i + 1 < s.runs.size()) {
        EXPECT_NE(r.colour, s.runs[i + 1].colour);
        EXPECT_EQ(s.runs[i + 1].bottom, r.top - c.rowStep[r.top]) << "column " << s.u;
      }
      countSinceFree = isFree(r.colour) ? 0 : countSinceFree + (r.colour == last ? r.samples : 0);
    }
    if (s.end == ColorScanline::End::obstacle) {
      EXPECT_EQ(last, ColorClass::black);
      EXPECT_GE(countSinceFree, c.obstacleRun);
      EXPECT_LE(s.objectBottom, s.bottom);
    } else if (s.end == ColorScanline::End::carpetEnd) {
      EXPECT_EQ(last, ColorClass::unknown);
    } else if (s.end == ColorScanline::End::horizon) {
      EXPECT_EQ(s.objectBottom, -1);
    }
  }
  EXPECT_GT(ends[ColorScanline::End::obstacle], 5);
  EXPECT_GT(ends[ColorScanline::End::carpetEnd] + ends[ColorScanline::End::horizon], 50);
  int pointsOnObstacles = 0;
  for (const auto& s : rig.obstacles().scanlines) pointsOnObstacles += s.endsOnObstacle;
  EXPECT_GT(pointsOnObstacles, 5);
  EXPECT_LE(pointsOnObstacles, ends[ColorScanline::End::obstacle]);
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
  EXPECT_TRUE(rig_.scanlines().scanned);
  EXPECT_FALSE(rig_.scanlines().plausible);
  EXPECT_TRUE(rig_.obstacles().scanlines.empty());
  EXPECT_FALSE(rig_.ball().seen);
  EXPECT_TRUE(rig_.landmarks().poles.empty());
}

TEST_F(ExtremeImage, OverexposedIsRejected) {
  run({255, 255, 255});
  EXPECT_FALSE(rig_.scanlines().plausible);
  EXPECT_TRUE(rig_.obstacles().scanlines.empty());
  EXPECT_FALSE(rig_.ball().seen);
}

TEST_F(ExtremeImage, AllGreenIsFreeUpToTheHorizon) {
  run({50, 140, 40});
  EXPECT_TRUE(rig_.scanlines().plausible);
  for (const auto& s : rig_.scanlines().scanlines) EXPECT_EQ(s.end, ColorScanline::End::horizon);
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
  EXPECT_FALSE(rig_.scanlines().scanned);
  EXPECT_TRUE(rig_.scanlines().scanlines.empty());
  EXPECT_TRUE(rig_.obstacles().scanlines.empty());
  rig_.frame();
  rig_.blackboard().get<JointAngles>().headTilt = std::nan("");
  rig_.rerun();
  EXPECT_FALSE(rig_.cameraMatrix().valid);
  EXPECT_TRUE(rig_.obstacles().scanlines.empty());
}

}  // namespace
