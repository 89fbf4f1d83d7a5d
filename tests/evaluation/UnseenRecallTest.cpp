// The Evaluator's recall outside the own view (UnseenRecall) on hand-made ground truth.

#include <gtest/gtest.h>

#include "UnseenRecall.h"

namespace {

GroundTruthObject object(const std::string& name, Eigen::Vector2d at, bool teammate = false) {
  GroundTruthObject o;
  o.name = name;
  o.position = at;
  o.radius = 0.12;
  o.height = 0.6;
  o.teammate = teammate;
  return o;
}

}  // namespace

TEST(UnseenRecall, CountsOnlyObjectsOutOfSightForTheWindow) {
  GroundTruth truth;
  truth.cameraPose.translation = Eigen::Vector3d(0.0, 0.0, 0.55);
  // In view; hidden behind the first (the camera, 0.55 m up, is below its 0.6 m head); outside
  // the field of view (behind the camera); a teammate outside the view (left out).
  truth.robots = {object("front", {1.0, 0.0}), object("behindFront", {2.0, 0.0}), object("back", {-1.0, 0.0}),
                  object("mate", {-2.0, 0.5}, true)};
  truth.obstacles = {object("pole", {1.5, 0.8})};
  // A wedge ahead of the camera.
  const std::vector<Eigen::Vector2d> view = {{0.1, 0.0}, {4.0, -3.0}, {4.0, 3.0}};
  UnseenRecall recall;
  UnseenMetrics out;
  for (int k = 0; k <= 40; ++k) recall.observe(truth, view, 0.1 * k);
  // At 4 s with a 3 s window: unseen are behindFront and back; front and pole were just seen.
  recall.score(truth, {1, 1, 0, 1, 0}, 4.0, 3.0, out);
  EXPECT_EQ(out.objects, 2U);
  EXPECT_DOUBLE_EQ(out.recall, 0.5);
  EXPECT_DOUBLE_EQ(out.window, 3.0);
  // Pooled over cycles: the next cycle also matches `back`.
  recall.score(truth, {1, 1, 1, 1, 0}, 4.1, 3.0, out);
  EXPECT_EQ(out.objects, 4U);
  EXPECT_DOUBLE_EQ(out.recall, 0.75);
  // Ten seconds later without a look: every non-teammate counts.
  recall.score(truth, {0, 0, 0, 0, 0}, 14.0, 3.0, out);
  EXPECT_EQ(out.objects, 8U);
}
