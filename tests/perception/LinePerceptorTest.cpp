// LinePerceptor on rendered images of the 2024 field: segments, intersections, the centre
// circle and the marks against the field's true markings.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "LineMeasures.h"

namespace {

VisionRig::Setup field2024(const fovea::Pose2& robot) {
  VisionRig::Setup setup;
  setup.robot = robot;
  setup.robotFile = "robots/modern-kidsize.yaml";
  setup.fieldFile = "configs/fields/kidsize-2024.yaml";
  return setup;
}

const LinePercept& lines(VisionRig& rig) { return rig.blackboard().get<LinePercept>(); }

TEST(LinePerceptor, AccuracyPerDistanceBand) {
  const LineFigures f = measureLines(40);
  for (const auto& b : f.bands) {
    std::printf(
        "%.0f-%.0f m: %d ends, mean %.3f max %.3f m; intersections %d visible, %d found, %d false, mean %.3f m\n", b.lo,
        b.hi, b.endpoints, b.meanEndpointError, b.maxEndpointError, b.visibleIntersections, b.found,
        b.falseIntersections, b.meanIntersectionError);
  }
  std::printf("circle %d visible %d found %d false err %.3f; marks %d visible %d found %d false\n", f.circleVisible,
              f.circleFound, f.circleFalse, f.meanCircleError, f.marksVisible, f.marksFound, f.marksFalse);
}

// From the centre mark's side, looking at the circle: one circle around the true centre.
TEST(LinePerceptor, CentreCircleFound) {
  VisionRig rig(field2024(fovea::Pose2(-1.6, 0.2, 0.0)));
  rig.setHead(0.0, 0.35);
  rig.frame();
  const auto& c = lines(rig).circle;
  ASSERT_TRUE(c.seen);
  EXPECT_LT((c.centre - rig.toRobot({0.0, 0.0})).norm(), 0.12);
  EXPECT_NEAR(c.radius, 0.75, 0.08);
}

// The corner of the field: an L at the true corner, opening into the field.
TEST(LinePerceptor, FieldCornerIsAnL) {
  VisionRig rig(field2024(fovea::Pose2(3.3, 1.8, 0.7854)));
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
  VisionRig rig(field2024(fovea::Pose2(1.8, 0.3, 0.0)));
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
  VisionRig rig(field2024(fovea::Pose2(0.0, 1.5, 1.5708)));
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
