// LinePerceptor on rendered images of the 2024 field: segments, intersections, the centre
// circle and the marks against the field's true markings.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "LineMeasures.h"

namespace {

const LinePercept& lines(VisionRig& rig) { return rig.blackboard().get<LinePercept>(); }

// 100 random views (fovea-vision-report prints the same table). The thresholds were set from the
// measured figures with a margin (docs/experiments.md, fitted values); a change that makes the
// perceptor worse than that fails here.
TEST(LinePerceptor, AccuracyPerDistanceBand) {
  const LineFigures f = measureLines(100);
  const auto& near = f.bands[0];
  const auto& mid = f.bands[1];
  const auto& far = f.bands[2];
  for (const auto& b : f.bands) ASSERT_GT(b.endpoints, 20) << b.lo;
  EXPECT_LT(near.meanEndpointError, 0.02);
  EXPECT_LT(mid.meanEndpointError, 0.03);
  EXPECT_LT(far.meanEndpointError, 0.08);
  EXPECT_LT(near.maxEndpointError, 0.15);
  EXPECT_LT(mid.maxEndpointError, 0.15);
  ASSERT_GT(mid.visibleIntersections, 20);
  ASSERT_GT(far.visibleIntersections, 80);
  EXPECT_GE(mid.found, 0.7 * mid.visibleIntersections);
  EXPECT_GE(far.found, 0.45 * far.visibleIntersections);
  EXPECT_LT(mid.meanIntersectionError, 0.05);
  EXPECT_LT(far.meanIntersectionError, 0.15);
  for (const auto& b : f.bands) EXPECT_LE(b.falseIntersections, std::max(3, b.found / 4)) << b.lo;
  EXPECT_GE(f.circleFound, f.circleVisible / 2);
  EXPECT_LE(f.circleFalse, std::max(2, f.circleFound / 4));
  EXPECT_LT(f.meanCircleError, 0.1);
  EXPECT_GE(f.marksFound, 0.3 * f.marksVisible);
  EXPECT_LE(f.marksFalse, 1);
}

// From the centre mark's side, looking at the circle: one circle around the true centre.
TEST(LinePerceptor, CentreCircleFound) {
  VisionRig rig(field2024Setup(fovea::Pose2(-1.6, 0.2, 0.0)));
  rig.setHead(0.0, 0.35);
  rig.frame();
  const auto& c = lines(rig).circle;
  ASSERT_TRUE(c.seen);
  EXPECT_LT((c.centre - rig.toRobot({0.0, 0.0})).norm(), 0.12);
  EXPECT_NEAR(c.radius, 0.75, 0.08);
}

// The corner of the field: an L at the true corner, opening into the field.
TEST(LinePerceptor, FieldCornerIsAnL) {
  VisionRig rig(field2024Setup(fovea::Pose2(3.3, 1.8, 0.7854)));
  rig.setHead(0.0, 0.35);
  rig.frame();
  const Eigen::Vector2d corner = rig.toRobot({4.5, 3.0});
  int found = 0;
  for (const auto& x : lines(rig).intersections) {
    if ((x.position - corner).norm() > 0.25) continue;
    ++found;
    EXPECT_EQ(x.type, LineIntersection::Type::L);
    // The opening points back into the field: towards -x, -y in the field, i.e. about pi in the robot frame.
    EXPECT_LT(std::abs(std::remainder(x.orientation - 3.14159, 2 * 3.14159)), 0.2);
  }
  EXPECT_EQ(found, 1);
}

// In front of the penalty mark: one mark at its true place.
TEST(LinePerceptor, PenaltyMarkFound) {
  VisionRig rig(field2024Setup(fovea::Pose2(1.8, 0.3, 0.0)));
  rig.setHead(0.0, 0.5);
  rig.frame();
  const Eigen::Vector2d mark = rig.toRobot({3.0, 0.0});
  int found = 0;
  for (const auto& m : lines(rig).penaltyMarks) found += (m.position - mark).norm() < 0.08;
  EXPECT_EQ(found, 1);
}

// A green curtain with white stripes in the hall, beyond a strip of floor, is no field: the
// scanlines stop on the floor, so the boundary stays at the carpet's edge, and the row scans for
// lines, which would find the stripes, stay below it.
TEST(LinePerceptor, NothingAboveTheBoundary) {
  VisionRig rig(field2024Setup(fovea::Pose2(0.0, 1.5, 1.5708)));
  rig.setHead(0.0, 0.2);
  rig.frame();
  const std::size_t before = lines(rig).segments.size();
  const double boundary = rig.boundary().rowAt(320);
  const auto truth = trueFieldBoundary(rig, rig.world().field());
  cv::Mat& image = rig.blackboard().get<CameraImage>().image;
  for (int u = 0; u < image.cols; ++u) {
    for (int v = 0; v < truth[static_cast<std::size_t>(u)] - 80; ++v) {
      image.at<cv::Vec3b>(v, u) = u % 12 < 3 ? cv::Vec3b(245, 245, 245) : cv::Vec3b(50, 140, 40);
    }
  }
  rig.rerun();
  ASSERT_NEAR(rig.boundary().rowAt(320), boundary, 2.0);
  for (const auto& s : lines(rig).segments) {
    EXPECT_GE(s.imageFrom.y(), rig.boundary().rowAt(s.imageFrom.x()) - 3.0);
    EXPECT_GE(s.imageTo.y(), rig.boundary().rowAt(s.imageTo.x()) - 3.0);
  }
  EXPECT_EQ(lines(rig).segments.size(), before);
}

}  // namespace
