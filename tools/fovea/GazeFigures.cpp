#include "GazeFigures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "fovea/math/GaussianStamp.h"
#include "fovea/math/Pose2.h"
#include "representations/behavior/EntropyMap.h"
#include "representations/behavior/GazeCandidates.h"
#include "representations/behavior/HeadMotionRequest.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"

namespace fovea::cli {

namespace {

constexpr int kScale = 3;  // pixels per cell side

/// One panel: values per cell (row-major, y up in the field) coloured on a shared scale.
cv::Mat panel(const GridGeometry& grid, const std::vector<float>& values, double maximum, const std::string& title) {
  cv::Mat grey(grid.rows(), grid.columns(), CV_8UC1);
  for (int row = 0; row < grid.rows(); ++row) {
    // Image rows go down, field y goes up: the top image row is the largest y.
    auto* line = grey.ptr<std::uint8_t>(grid.rows() - 1 - row);
    for (int column = 0; column < grid.columns(); ++column) {
      const double v = values[grid.index(column, row)] / maximum;
      line[column] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5);
    }
  }
  cv::Mat colour, large;
  cv::applyColorMap(grey, colour, cv::COLORMAP_VIRIDIS);
  cv::resize(colour, large, cv::Size(), kScale, kScale, cv::INTER_NEAREST);
  cv::putText(large, title, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return large;
}

cv::Point pixel(const GridGeometry& grid, const Eigen::Vector2d& field) {
  const Eigen::Vector2d cell = (field - grid.origin()) / grid.cellSize();
  return {static_cast<int>(std::lround(cell.x() * kScale)), static_cast<int>(std::lround((grid.rows() - cell.y()) * kScale))};
}

std::vector<float> sourcesLayer(const EntropyMap& map, EntropySource::Kind kind) {
  std::vector<float> layer(map.geometry.cellCount(), 0.0f);
  for (const EntropySource& s : map.sources) {
    if (s.kind != kind) continue;
    const GaussianStamp blob(s.mean, s.covariance, map.stampSigmas);
    blob.visit(map.geometry, [&](int column, int row, double w, double) {
      layer[map.geometry.index(column, row)] += static_cast<float>(s.weight * w);
    });
  }
  return layer;
}

/// The four panels (a) to (d), or none without an EntropyMap provider. `Source` is a Pipeline or
/// the live viewer's BlackboardCopy.
template <class Source>
std::optional<std::array<cv::Mat, 4>> gazePanels(const Source& pipeline) {
  const Blackboard& bb = pipeline.blackboard();
  if (pipeline.providerOf("EntropyMap").empty() || !bb.find("EntropyMap")) return std::nullopt;
  const EntropyMap& map = bb.get<EntropyMap>();
  const GridGeometry& grid = map.geometry;
  if (grid.cellCount() == 0 || map.entropy.size() != grid.cellCount()) return std::nullopt;

  std::vector<float> occupancy(grid.cellCount(), 1.0f);
  if (bb.find("ObstacleMap")) {
    const ObstacleMap& obstacles = bb.get<ObstacleMap>();
    if (obstacles.probability.size() == grid.cellCount()) {
      for (std::size_t i = 0; i < occupancy.size(); ++i) occupancy[i] = static_cast<float>(shannonEntropy(obstacles.probability[i]));
    }
  }
  const std::vector<float> landmarks = sourcesLayer(map, EntropySource::Kind::landmark);
  const std::vector<float> ball = sourcesLayer(map, EntropySource::Kind::ball);
  const double maximum = std::max(1.0, static_cast<double>(*std::max_element(map.entropy.begin(), map.entropy.end())));

  cv::Mat a = panel(grid, occupancy, maximum, "(a) occupancy entropy");
  cv::Mat b = panel(grid, landmarks, maximum, "(b) static knowledge");
  cv::Mat c = panel(grid, ball, maximum, "(c) dynamic knowledge");
  cv::Mat d = panel(grid, map.entropy, maximum, "(d) fused entropy map [" + map.role + "]");

  if (bb.find("GazeCandidates")) {
    for (const GazeCandidate& candidate : bb.get<GazeCandidates>().candidates) {
      cv::circle(d, pixel(grid, candidate.position), 6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  if (bb.find("RobotPose")) {
    const RobotPose& pose = bb.get<RobotPose>();
    const Pose2 robot(pose.x, pose.y, pose.theta);
    const cv::Point at = pixel(grid, robot.translation());
    cv::arrowedLine(d, at, pixel(grid, robot * Eigen::Vector2d(0.4, 0.0)), cv::Scalar(0, 0, 255), 2, cv::LINE_AA, 0, 0.3);
    if (bb.find("HeadMotionRequest") && !pipeline.providerOf("HeadMotionRequest").empty()) {
      const HeadMotionRequest& request = bb.get<HeadMotionRequest>();
      if (request.mode == HeadMotionRequest::Mode::gazePoint) {
        cv::drawMarker(d, pixel(grid, robot * request.gazePoint), cv::Scalar(0, 0, 255), cv::MARKER_CROSS, 16, 2);
      }
    }
  }

  return std::array<cv::Mat, 4>{a, b, c, d};
}

}  // namespace

cv::Mat entropyFigure(const BlackboardCopy& copy) {
  const auto panels = gazePanels(copy);
  return panels ? (*panels)[3] : cv::Mat();
}

std::vector<std::filesystem::path> writeGazeFigures(const Pipeline& pipeline, const std::filesystem::path& dir,
                                                    const std::string& stem) {
  auto computed = gazePanels(pipeline);
  if (!computed) return {};
  auto& [a, b, c, d] = *computed;
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> files;
  const std::pair<const char*, cv::Mat*> panels[] = {{"_a_occupancy", &a}, {"_b_static", &b}, {"_c_dynamic", &c}, {"_d_fused", &d}};
  for (const auto& [suffix, image] : panels) {
    files.push_back(dir / (stem + suffix + ".png"));
    cv::imwrite(files.back().string(), *image);
  }
  cv::Mat top, bottom, all;
  cv::hconcat(a, b, top);
  cv::hconcat(c, d, bottom);
  cv::vconcat(top, bottom, all);
  files.push_back(dir / (stem + ".png"));
  cv::imwrite(files.back().string(), all);
  return files;
}

}  // namespace fovea::cli
