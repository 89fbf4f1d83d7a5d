// `fovea perceive` on PNGs the simulator rendered: the same percepts as the pipeline on the same
// frames, bad files reported one line each with exit code 1, debug images written.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "VisionRig.h"
#include "fovea/testing/Program.h"
#include "representations/perception/LinePercept.h"

namespace {

using fovea::testing::ProgramResult;

ProgramResult runFovea(const std::string& arguments) {
  return fovea::testing::runProgram(std::string(FOVEA_EXECUTABLE) + " " + arguments, FOVEA_SOURCE_DIR);
}

std::string number(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::vector<nlohmann::json> jsonLines(const std::string& out) {
  std::vector<nlohmann::json> objects;
  std::istringstream lines(out);
  for (std::string l; std::getline(lines, l);)
    if (!l.empty()) objects.push_back(nlohmann::json::parse(l));
  return objects;
}

// A view of the opponent goal on the 2024 field with the ball and lines in front of it.
struct RenderedFrame {
  std::unique_ptr<VisionRig> rig;
  std::string arguments;  // --robot, --field, --head and --imu as the rig's sensors measured them
};

// hall: in the sports hall of configs/scenarios/kidsize-2024-hall.yaml, looking further up (tilt
// 0.15 rad) and to the right post (pan -0.3 rad), so that the wall and the white door behind the
// goal are in the image too; that post's side towards the camera is in the window light (the left
// post's is in its own shade, grey, and goes unseen: docs/vision.md).
RenderedFrame render(const fovea::testing::TemporaryDirectory& dir, const std::string& name, bool hall = false) {
  const fovea::Pose2 robot(2.2, 0.4, 0.1);
  VisionRig::Setup setup = hall ? hall2024Setup(robot) : field2024Setup(robot);
  setup.ball = {3.2, 0.2};
  RenderedFrame f;
  f.rig = std::make_unique<VisionRig>(setup);
  f.rig->setHead(hall ? -0.3 : 0.0, hall ? 0.15 : 0.3);
  f.rig->frame();
  EXPECT_TRUE(cv::imwrite((dir / name).string(), f.rig->blackboard().get<CameraImage>().image));
  const auto& joints = f.rig->blackboard().get<JointAngles>();
  const auto& imu = f.rig->blackboard().get<InertialData>();
  f.arguments = "--robot " + setup.robotFile + " --field " + setup.fieldFile + " --head " + number(joints.headPan) +
                " " + number(joints.headTilt) + " --imu " + number(imu.roll) + " " + number(imu.pitch);
  return f;
}

void expectThePipelinesPercepts(bool hall) {
  const fovea::testing::TemporaryDirectory dir("fovea-perceive");
  const RenderedFrame f = render(dir, "goal.png", hall);
  const ProgramResult r = runFovea("perceive " + (dir / "goal.png").string() + " " + f.arguments + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto objects = jsonLines(r.out);
  ASSERT_EQ(objects.size(), 1u);
  const nlohmann::json& j = objects[0];
  EXPECT_EQ(j.at("image").get<std::string>(), (dir / "goal.png").string());
  const auto& posts = f.rig->landmarks().goalPosts;
  ASSERT_GE(posts.size(), 1u);
  ASSERT_EQ(j.at("goalPosts").size(), posts.size());
  for (std::size_t i = 0; i < posts.size(); ++i) {
    EXPECT_NEAR(j["goalPosts"][i].at("bearing").get<double>(), posts[i].observation.bearing, 1e-9);
    EXPECT_NEAR(j["goalPosts"][i].at("distance").get<double>(), posts[i].observation.distance, 1e-9);
  }
  const LinePercept& lines = f.rig->blackboard().get<LinePercept>();
  ASSERT_GE(lines.segments.size(), 2u);
  ASSERT_EQ(j.at("lines").size(), lines.segments.size());
  for (std::size_t i = 0; i < lines.segments.size(); ++i)
    EXPECT_NEAR(j["lines"][i]["from"][0].get<double>(), lines.segments[i].from.x(), 1e-9);
  EXPECT_EQ(j.at("intersections").size(), lines.intersections.size());
  EXPECT_EQ(j.at("penaltyMarks").size(), lines.penaltyMarks.size());
  EXPECT_EQ(j.at("centreCircle").is_null(), !lines.circle.seen);
  ASSERT_TRUE(f.rig->ball().seen);
  ASSERT_EQ(j.at("balls").size(), 1u);
  EXPECT_NEAR(j["balls"][0].at("distance").get<double>(), f.rig->ball().distance, 1e-9);
  EXPECT_EQ(j.at("fieldBoundary").size(), f.rig->boundary().points.size());
  for (std::size_t i = 0; i < f.rig->boundary().points.size(); ++i)
    EXPECT_NEAR(j["fieldBoundary"][i][1].get<double>(), f.rig->boundary().points[i].y(), 1e-9);
  EXPECT_TRUE(j.at("obstacles").is_array());
}

TEST(PerceiveCommand, GivesThePipelinesPerceptsOnTheSameFrame) { expectThePipelinesPercepts(false); }

TEST(PerceiveCommand, GivesThePipelinesPerceptsOnTheSameFrameInTheHall) { expectThePipelinesPercepts(true); }

// In the hall, looking at the opponent goal with a white door in the wall behind it: the
// boundary drawn in the debug image follows the carpet's true far edge, and every goal post
// reported is one of the goal's (none on the door, the wall or the white objects).
TEST(PerceiveCommand, InTheHallTheBoundaryHugsTheFieldAndNoPostStandsOnTheDoor) {
  const fovea::testing::TemporaryDirectory dir("fovea-perceive");
  const RenderedFrame f = render(dir, "hall.png", true);
  VisionRig& rig = *f.rig;
  const FieldDimensions& field = rig.world().field();
  const fovea::Lighting lighting = *fovea::loadScenario("configs/scenarios/kidsize-2024-hall.yaml").lighting;
  // The door (the scenario's first, in the wall behind the opponent goal) is in the image.
  const auto door = rig.world().camera(0).project(
      rig.world().cameraPose(0), {field.carpetHalfLength() + lighting.hallMargin, lighting.doors.at(0).position, 1.0});
  ASSERT_TRUE(door && rig.world().camera(0).inImage(*door));
  const ProgramResult r = runFovea("perceive " + (dir / "hall.png").string() + " " + f.arguments + " --json --debug " +
                                   (dir / "debug").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = jsonLines(r.out).at(0);
  const fovea::Pose2 robot = rig.world().robotPose(0);
  const auto& goal = field.goals;
  EXPECT_GE(j.at("goalPosts").size(), 1u);
  for (const auto& post : j["goalPosts"]) {
    const double bearing = post.at("bearing").get<double>();
    const double distance = post.at("distance").get<double>();
    const Eigen::Vector2d at = robot * Eigen::Vector2d(distance * std::cos(bearing), distance * std::sin(bearing));
    double nearest = 1e9;
    for (const auto& g : goal) nearest = std::min({nearest, (at - g.leftPost).norm(), (at - g.rightPost).norm()});
    EXPECT_LT(nearest, 0.3 + 0.15 * distance) << "a goal post at " << at.transpose() << " is none of the goals'";
  }
  // The boundary (yellow, BGR 0 255 255) against the carpet's true far edge per column. The
  // tolerance is FieldBoundaryProviderTest's for flat light: the boundary is sampled on the
  // scanlines' grid (a few px), and between spots the hull runs straight while the true edge
  // curves slightly with the lens.
  const cv::Mat debug = cv::imread((dir / "debug" / "hall.png").string());
  ASSERT_FALSE(debug.empty());
  const std::vector<int> truth = trueFieldBoundary(rig, field);
  std::vector<double> errors;
  int columns = 0;
  for (int u = 0; u < debug.cols; u += 4) {
    if (truth[static_cast<std::size_t>(u)] <= 0) continue;
    ++columns;
    int best = -1;
    for (int v = 0; v < debug.rows; ++v) {
      if (debug.at<cv::Vec3b>(v, u) != cv::Vec3b(0, 255, 255)) continue;
      if (best < 0 ||
          std::abs(v - truth[static_cast<std::size_t>(u)]) < std::abs(best - truth[static_cast<std::size_t>(u)]))
        best = v;
    }
    if (best < 0) continue;  // drawn over by a segment or a detection
    errors.push_back(std::abs(best - truth[static_cast<std::size_t>(u)]));
  }
  ASSERT_GT(columns, 100);
  EXPECT_GT(errors.size(), 0.9 * columns);
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 3.0);
  EXPECT_LT(errors[errors.size() * 95 / 100], 8.0);
}

TEST(PerceiveCommand, BadFilesOneLineEachAndExitCodeOne) {
  const fovea::testing::TemporaryDirectory dir("fovea-perceive");
  const RenderedFrame f = render(dir, "good.png");
  {
    std::FILE* text = std::fopen((dir / "notes.png").string().c_str(), "w");
    std::fputs("not an image\n", text);
    std::fclose(text);
  }
  ASSERT_TRUE(cv::imwrite((dir / "small.png").string(), cv::Mat(120, 160, CV_8UC3, cv::Scalar(0, 128, 0))));
  const ProgramResult r =
      runFovea("perceive " + (dir / "notes.png").string() + " " + (dir / "good.png").string() + " " +
               (dir / "small.png").string() + " " + (dir / "missing.png").string() + " " + f.arguments + " --json");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(jsonLines(r.out).size(), 1u) << r.out;
  std::vector<std::string> errors;
  std::istringstream lines(r.err);
  for (std::string l; std::getline(lines, l);) errors.push_back(l);
  ASSERT_EQ(errors.size(), 3u) << r.err;
  EXPECT_EQ(errors[0], (dir / "notes.png").string() + ": not a readable PNG or JPEG image");
  EXPECT_EQ(errors[1], (dir / "small.png").string() +
                           ": image is 160 x 120 px, robots/modern-kidsize.yaml's camera takes 640 x 480");
  EXPECT_EQ(errors[2], (dir / "missing.png").string() + ": no such file");
}

TEST(PerceiveCommand, DebugImagesShowTheBoundaryOnTheField) {
  const fovea::testing::TemporaryDirectory dir("fovea-perceive");
  const RenderedFrame f = render(dir, "goal.png");
  const ProgramResult r =
      runFovea("perceive " + (dir / "goal.png").string() + " " + f.arguments + " --debug " + (dir / "debug").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("goal.png: "), std::string::npos) << r.out;
  const cv::Mat debug = cv::imread((dir / "debug" / "goal.png").string());
  ASSERT_EQ(debug.cols, 640);
  ASSERT_EQ(debug.rows, 480);
  // The boundary is drawn in yellow (BGR 0, 255, 255) where the carpet ends.
  const FieldBoundary& b = f.rig->boundary();
  const int row = static_cast<int>(b.rowAt(320.5));
  bool yellow = false;
  for (int v = std::max(0, row - 2); v <= std::min(479, row + 2); ++v)
    yellow = yellow || debug.at<cv::Vec3b>(v, 320) == cv::Vec3b(0, 255, 255);
  EXPECT_TRUE(yellow);
}

// --config takes a pipeline's perception providers and parameters: the default pipeline's are the
// built-in chain's, so the percepts agree; a parameter overlay changes them.
TEST(PerceiveCommand, ConfigSuppliesTheChainsParameters) {
  const fovea::testing::TemporaryDirectory dir("fovea-perceive");
  const RenderedFrame f = render(dir, "goal.png");
  const std::string image = (dir / "goal.png").string();
  const ProgramResult builtIn = runFovea("perceive " + image + " " + f.arguments + " --json");
  const ProgramResult withDefault =
      runFovea("perceive " + image + " " + f.arguments + " --json --config configs/paper.yaml");
  ASSERT_EQ(builtIn.status, 0) << builtIn.err;
  ASSERT_EQ(withDefault.status, 0) << withDefault.err;
  EXPECT_EQ(withDefault.out, builtIn.out);
  {
    std::FILE* overlay = std::fopen((dir / "strict.yaml").string().c_str(), "w");
    std::fputs("extends: " FOVEA_SOURCE_DIR
               "/configs/paper.yaml\nparameters:\n  LinePerceptor: { minSegmentLength: 5.0 }\n",
               overlay);
    std::fclose(overlay);
  }
  const ProgramResult strict =
      runFovea("perceive " + image + " " + f.arguments + " --json --config " + (dir / "strict.yaml").string());
  ASSERT_EQ(strict.status, 0) << strict.err;
  EXPECT_TRUE(jsonLines(strict.out).at(0).at("lines").empty());
  EXPECT_FALSE(jsonLines(builtIn.out).at(0).at("lines").empty());
}

TEST(PerceiveCommand, MissingHeadAnglesAreAUsageError) {
  const ProgramResult r =
      runFovea("perceive x.png --robot robots/modern-kidsize.yaml --field configs/fields/kidsize-2024.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--head"), std::string::npos) << r.err;
}

}  // namespace
