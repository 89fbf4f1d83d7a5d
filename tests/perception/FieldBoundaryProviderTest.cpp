// FieldBoundaryProvider on rendered images of the 2024 field: the boundary against the carpet's
// true far edge, with robots standing at the edge, and what the perceptors ignore above it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "VisionRig.h"
#include "fovea/math/GroundProjection.h"

namespace {

struct BoundaryError {
  int columns = 0;      // columns whose carpet edge lies inside the image
  double median = 0.0;  // px, |boundary - true edge|
  double p95 = 0.0;     // px
};

BoundaryError boundaryError(VisionRig& rig) {
  const auto truth = trueFieldBoundary(rig, rig.world().field());
  const FieldBoundary& b = rig.boundary();
  std::vector<double> errors;
  for (std::size_t u = 0; u < truth.size(); ++u) {
    if (truth[u] <= 0) continue;  // carpet above the image or not in view: nothing to compare
    errors.push_back(std::abs(b.rowAt(u + 0.5) - truth[u]));
  }
  BoundaryError e;
  e.columns = static_cast<int>(errors.size());
  if (errors.empty()) return e;
  std::sort(errors.begin(), errors.end());
  e.median = errors[errors.size() / 2];
  e.p95 = errors[std::min(errors.size() - 1, errors.size() * 95 / 100)];
  return e;
}

// Views of the goal, the touch line and a corner (where the boundary bends), from inside the field;
// in flat light and in the sports hall (shadows, the light's gradient, white walls, doors, people
// and white objects just beyond the carpet), with the same tolerance.
void expectBoundaryOnTheCarpetsEdge(bool hall) {
  for (const auto& [pose, pan, tilt] :
       {std::tuple{fovea::Pose2(2.5, 0.5, 0.0), 0.0, 0.15}, std::tuple{fovea::Pose2(0.0, 1.5, 1.5708), 0.3, 0.2},
        std::tuple{fovea::Pose2(3.0, 1.5, 0.7854), 0.0, 0.12},
        std::tuple{fovea::Pose2(-3.5, -2.0, -2.3), -0.4, 0.25}}) {
    VisionRig rig(hall ? hall2024Setup(pose) : field2024Setup(pose));
    rig.setHead(pan, tilt);
    rig.frame();
    ASSERT_TRUE(rig.boundary().valid);
    const BoundaryError e = boundaryError(rig);
    ASSERT_GT(e.columns, 320) << pose.x << " " << pose.y;
    EXPECT_LT(e.median, 3.0) << pose.x << " " << pose.y;
    EXPECT_LT(e.p95, 8.0) << pose.x << " " << pose.y;
  }
}

TEST(FieldBoundaryProvider, BoundaryFollowsTheCarpetsTrueEdge) { expectBoundaryOnTheCarpetsEdge(false); }

TEST(FieldBoundaryProvider, BoundaryFollowsTheCarpetsTrueEdgeInTheHall) { expectBoundaryOnTheCarpetsEdge(true); }

// Robots standing on the carpet's edge hide the edge behind them; the convex hull spans them.
TEST(FieldBoundaryProvider, RobotsAtTheEdgeDoNotPullTheBoundaryDown) {
  auto setup = field2024Setup(fovea::Pose2(0.0, 1.5, 1.5708));
  for (const double x : {-0.6, 0.4}) {
    fovea::ScenarioObstacle robot;
    robot.position = {x, 3.85};
    robot.radius = 0.12;
    robot.height = 0.7;
    setup.obstacles.push_back(robot);
  }
  VisionRig rig(setup);
  rig.setHead(0.0, 0.2);
  rig.frame();
  ASSERT_TRUE(rig.boundary().valid);
  const BoundaryError e = boundaryError(rig);
  ASSERT_GT(e.columns, 320);
  EXPECT_LT(e.median, 3.0);
  EXPECT_LT(e.p95, 8.0);
}

// Looking at the sky there is no carpet, so no boundary and nothing counts as field.
TEST(FieldBoundaryProvider, NoCarpetNoBoundary) {
  VisionRig rig(field2024Setup(fovea::Pose2(0.0, 0.0, 0.0)));
  rig.setHead(0.0, -0.9);
  rig.frame();
  EXPECT_FALSE(rig.boundary().valid);
  EXPECT_FALSE(rig.boundary().onField(320.0, 479.0));
}

// A white wall (skirting board) right at the carpet's edge lets the scanlines run on above the
// carpet (white is free), so an orange disc on it is met; it lies above the boundary and is no ball.
// The same scene with the boundary's margin opened wide (the check off) does give a ball there.
TEST(FieldBoundaryProvider, NothingAboveTheBoundaryIsABall) {
  for (const double margin : {4.0, 100.0}) {
    auto setup = field2024Setup(fovea::Pose2(0.0, 1.5, 1.5708));
    setup.parameters["BallPerceptor"]["boundaryMargin"] = YAML::Node(margin);
    VisionRig rig(setup);
    rig.setHead(0.0, 0.2);
    rig.frame();
    ASSERT_TRUE(rig.boundary().valid);
    const auto truth = trueFieldBoundary(rig, rig.world().field());
    cv::Mat& image = rig.blackboard().get<CameraImage>().image;
    for (int u = 0; u < image.cols; ++u) {
      const int edge = truth[static_cast<std::size_t>(u)];
      for (int v = std::max(0, edge - 40); v < edge; ++v) image.at<cv::Vec3b>(v, u) = {245, 245, 245};
    }
    const int edge = truth[320];
    ASSERT_GT(edge, 50);
    // As large as a ball at the carpet's edge, and at the spot on the carpet it is drawn on later.
    const auto ballRadius = [&](int v) {
      const double d = fovea::apparentDiameter(rig.world().camera(0), rig.cameraMatrix().cameraInRobot,
                                               {320.5, v + 0.5}, 0.15, 0.075);
      return static_cast<int>(std::lround(0.5 * d));
    };
    cv::circle(image, {320, edge - 24}, ballRadius(edge), cv::Scalar(0, 120, 255), cv::FILLED);
    rig.rerun();
    ASSERT_TRUE(rig.scanlines().plausible);
    EXPECT_EQ(rig.ball().seen, margin > 50.0) << margin;
    EXPECT_TRUE(rig.landmarks().goalPosts.empty());
    if (margin > 50.0) continue;
    // The same disc on the carpet is a ball: the wall did not blind the perceptor.
    cv::circle(image, {320, edge + 60}, ballRadius(edge + 60), cv::Scalar(0, 120, 255), cv::FILLED);
    rig.rerun();
    EXPECT_TRUE(rig.ball().seen);
  }
}

}  // namespace
