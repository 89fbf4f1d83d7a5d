// ColorTableProvider's per-image adaptation: rendered images under a colour cast and exposure
// change (applied here, as a camera's white balance would, clipping last) give the percepts of
// the unshifted image; without the adaptation they do not.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "VisionRig.h"
#include "representations/perception/LinePercept.h"

namespace {

struct Percepts {
  bool boundary = false;
  std::vector<double> boundaryRows;  // px, per 8th column
  int segments = 0;
  int goalPosts = 0;
  bool ball = false;
  Eigen::Vector2d ballPosition = Eigen::Vector2d::Zero();
};

Percepts percepts(VisionRig& rig) {
  Percepts p;
  p.boundary = rig.boundary().valid;
  for (int u = 4; u < 640; u += 8) p.boundaryRows.push_back(rig.boundary().rowAt(u));
  p.segments = static_cast<int>(rig.blackboard().get<LinePercept>().segments.size());
  p.goalPosts = static_cast<int>(rig.landmarks().goalPosts.size());
  p.ball = rig.ball().seen;
  p.ballPosition = rig.ball().position;
  return p;
}

// Per-channel gains (b, g, r) then clipping to 0-255, as a sensor would.
void cast(cv::Mat& image, const std::array<double, 3>& gains) {
  for (int v = 0; v < image.rows; ++v) {
    auto* px = image.ptr<cv::Vec3b>(v);
    for (int u = 0; u < image.cols; ++u)
      for (int c = 0; c < 3; ++c)
        px[u][c] = static_cast<std::uint8_t>(std::clamp(std::lround(px[u][c] * gains[c]), 0L, 255L));
  }
}

double medianBoundaryDifference(const Percepts& a, const Percepts& b) {
  std::vector<double> d;
  for (std::size_t i = 0; i < a.boundaryRows.size(); ++i) d.push_back(std::abs(a.boundaryRows[i] - b.boundaryRows[i]));
  std::sort(d.begin(), d.end());
  return d[d.size() / 2];
}

Percepts underCast(const std::array<double, 3>& gains, bool adapt, Percepts* original) {
  VisionRig::Setup setup = field2024Setup(fovea::Pose2(2.0, 0.6, 0.0));
  setup.ball = {3.0, 0.3};
  setup.parameters["ColorTableProvider"]["adaptToImage"] = YAML::Node(adapt);
  VisionRig rig(setup);
  rig.setHead(0.3, 0.4);
  rig.frame();
  if (original) *original = percepts(rig);
  cast(rig.blackboard().get<CameraImage>().image, gains);
  rig.rerun();
  return percepts(rig);
}

// Warm and a stop darker: whites turn beige and dim, no longer white to the calibrated table.
// Strong blue cast: the carpet turns cyan and the whites' blue clips.
TEST(ColorAdaptation, CastImagesGiveTheUnshiftedPercepts) {
  for (const auto& gains : {std::array{0.49, 0.665, 0.875}, std::array{2.0, 0.8, 0.6}}) {
    Percepts original;
    const Percepts adapted = underCast(gains, true, &original);
    ASSERT_TRUE(original.boundary && original.ball && original.segments >= 3 && original.goalPosts >= 1)
        << original.boundary << original.ball << " " << original.segments << " " << original.goalPosts;
    ASSERT_TRUE(adapted.boundary) << gains[0];
    EXPECT_LT(medianBoundaryDifference(adapted, original), 3.0) << gains[0];
    EXPECT_GE(adapted.segments, original.segments - 1) << gains[0];
    EXPECT_EQ(adapted.goalPosts, original.goalPosts) << gains[0];
    ASSERT_TRUE(adapted.ball) << gains[0];
    EXPECT_LT((adapted.ballPosition - original.ballPosition).norm(), 0.03) << gains[0];
    // The calibrated table alone loses the lines (and under the blue cast the carpet).
    const Percepts fixed = underCast(gains, false, nullptr);
    EXPECT_LT(fixed.segments, original.segments / 2) << gains[0];
  }
}

}  // namespace
