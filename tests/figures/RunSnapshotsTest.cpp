#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "fovea/testing/Program.h"

namespace {

namespace fs = std::filesystem;

/// Runs `fovea run CONFIG --snapshots DIR` for `cycles` cycles, a snapshot every 30, into a
/// directory of its own that goes with the returned object.
std::unique_ptr<fovea::testing::TemporaryDirectory> runWithSnapshots(const std::string& config, int cycles) {
  auto dir = std::make_unique<fovea::testing::TemporaryDirectory>("fovea-figures");
  const fovea::testing::ProgramResult r = fovea::testing::runProgram(
      std::string(FOVEA_EXECUTABLE) + " run " + config + " --cycles " + std::to_string(cycles) +
      " --snapshot-every 30 --snapshots " + (*dir / "out").string());
  EXPECT_EQ(r.status, 0) << r.err;
  return dir;
}

cv::Mat readPng(const fs::path& file) {
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
  EXPECT_FALSE(image.empty()) << file;
  return image;
}

TEST(RunSnapshots, FullPipelineWritesEveryFigureAndTheAnimation) {
  const auto run = runWithSnapshots("tests/figures/figures.yaml", 61);
  const fs::path dir = *run / "out";
  // Each kind in its folder: camera/, vision/ (Fig. 3 (b) and (c)), maps/ (Fig. 4), top/.
  const std::pair<const char*, const char*> figures[] = {
      {"camera", "camera"}, {"vision", "vision"}, {"vision", "sensor"}, {"maps", "fig4"}, {"top", "top"}};
  for (const char* cycle : {"000000", "000030", "000060"}) {
    for (const auto& [kind, stem] : figures) {
      const fs::path file = dir / kind / (std::string(stem) + "_" + cycle + ".png");
      EXPECT_TRUE(fs::exists(file)) << file;
    }
  }
  EXPECT_FALSE(fs::exists(dir / "top" / "top_000090.png"));
  EXPECT_FALSE(fs::exists(dir / "gaze")) << "no EntropyMap provider, no gaze figures";
  for (const char* panel : {"fig4_a_vision.png", "fig4_b_static.png", "fig4_c_teammate.png", "fig4_d_fused.png"}) {
    EXPECT_TRUE(fs::exists(dir / "maps" / panel)) << panel;
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_TRUE(entry.is_directory() || entry.path().filename() == "index.html" || entry.path().filename() == "run.avi")
        << "no figure left at the top: " << entry.path();
  }

  const cv::Mat camera = readPng(dir / "camera" / "camera_000060.png");
  const cv::Mat vision = readPng(dir / "vision" / "vision_000060.png");
  EXPECT_EQ(camera.size(), vision.size());
  // The mosaic is the four panels, two by two.
  const cv::Mat panel = readPng(dir / "maps" / "fig4_a_vision.png");
  const cv::Mat mosaic = readPng(dir / "maps" / "fig4_000060.png");
  EXPECT_EQ(mosaic.cols, 2 * panel.cols);
  EXPECT_EQ(mosaic.rows, 2 * panel.rows);
  // The static layer knows the goal posts: some black (occupied) pixels.
  cv::Mat grey;
  cv::cvtColor(readPng(dir / "maps" / "fig4_b_static.png"), grey, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey == 0), 0);

  const cv::Mat top = readPng(dir / "top" / "top_000060.png");
  cv::VideoCapture video((dir / "run.avi").string());
  ASSERT_TRUE(video.isOpened()) << "no readable run.avi";
  EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_COUNT)), 3);
  cv::Mat frame;
  ASSERT_TRUE(video.read(frame));
  EXPECT_EQ(frame.size(), top.size());

  // The index shows every snapshot's figures, labelled, by links that resolve in DIR.
  const std::string index = fovea::testing::readFile(dir / "index.html");
  ASSERT_FALSE(index.empty());
  EXPECT_NE(index.find("3 snapshots of self, cycles 0 to 60"), std::string::npos) << index;
  for (const auto& [kind, stem] : figures) {
    for (const char* cycle : {"000000", "000030", "000060"}) {
      const std::string file = std::string(kind) + "/" + stem + "_" + cycle + ".png";
      EXPECT_NE(index.find("<img src=\"" + file + "\""), std::string::npos) << file;
    }
  }
  EXPECT_NE(index.find("cycle 60, t = 1.98 s, self"), std::string::npos) << index;
  EXPECT_NE(index.find("<a href=\"run.avi\">"), std::string::npos);
  for (std::size_t at = index.find("src=\""); at != std::string::npos; at = index.find("src=\"", at + 1)) {
    const std::string file = index.substr(at + 5, index.find('"', at + 5) - at - 5);
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
}

TEST(RunSnapshots, AreDeterministic) {
  const auto firstRun = runWithSnapshots("tests/figures/figures.yaml", 31);
  const auto secondRun = runWithSnapshots("tests/figures/figures.yaml", 31);
  const fs::path first = *firstRun / "out";
  const fs::path second = *secondRun / "out";
  for (const char* file : {"vision/sensor_000030.png", "maps/fig4_000030.png", "top/top_000030.png"}) {
    const cv::Mat a = readPng(first / file);
    const cv::Mat b = readPng(second / file);
    ASSERT_EQ(a.size(), b.size()) << file;
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << file;
  }
}

TEST(RunSnapshots, PipelineWithoutMapsGetsCameraAndTopViewsOnly) {
  const auto run = runWithSnapshots("tests/figures/camera-only.yaml", 31);
  const fs::path dir = *run / "out";
  EXPECT_TRUE(fs::exists(dir / "camera" / "camera_000030.png"));
  EXPECT_TRUE(fs::exists(dir / "top" / "top_000030.png"));
  EXPECT_TRUE(fs::exists(dir / "vision" / "sensor_000030.png"));  // true pose and camera matrix suffice
  EXPECT_FALSE(fs::exists(dir / "vision" / "vision_000030.png"));
  EXPECT_FALSE(fs::exists(dir / "maps"));
  // The index has no column for what the run did not draw.
  const std::string index = fovea::testing::readFile(dir / "index.html");
  EXPECT_NE(index.find("<th class=\"k-camera\">"), std::string::npos) << index;
  EXPECT_EQ(index.find("k-maps"), std::string::npos) << index;
}

}  // namespace
