// VisionDebugImageProvider: the debug image exists only when asked for, and shows the percepts.

#include <gtest/gtest.h>

#include <algorithm>

#include "VisionMeasures.h"

namespace {

TEST(VisionDebugImageProvider, DebugImageOnlyWhenAsked) {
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
  setup.parameters["VisionDebugImageProvider"]["debugImage"] = YAML::Node(true);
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

}  // namespace
