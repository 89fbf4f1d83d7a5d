#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "BlackboardCopy.h"
#include "fovea/Pipeline.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/Pose2.h"
#include "fovea/math/Pose3.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/platform/FieldDimensions.h"

namespace fovea::cli {

/// A top view of a rectangle of the field frame: metres to pixels, x to the right, y up (image
/// rows grow downwards, so row 0 is the largest y).
class FieldView {
 public:
  /// The rectangle from `min` to `max`, m, at `pixelsPerMetre`.
  FieldView(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double pixelsPerMetre);
  /// The whole carpet (field plus border strip).
  static FieldView wholeField(const FieldDimensions& field, double pixelsPerMetre);

  int width() const { return width_; }     ///< px
  int height() const { return height_; }   ///< px
  double scale() const { return scale_; }  ///< px per m
  cv::Point pixel(const Eigen::Vector2d& field) const;
  /// Sub-pixel position, for OpenCV's fixed-point drawing.
  cv::Point2d pixelExact(const Eigen::Vector2d& field) const;
  /// The field-frame point at the centre of pixel (column, row), m.
  Eigen::Vector2d fieldAt(int column, int row) const;
  int pixels(double metres) const;  ///< a length in whole pixels, at least 1

  /// A BGR image of the view filled with `colour`.
  cv::Mat canvas(const cv::Scalar& colour) const;
  /// Carpet (floor beyond it), field lines, centre circle, marks, goals in their colours and the
  /// landmark poles with their bands. `lineColour` draws the lines (white on the carpet; a
  /// colour on occupancy maps, where white means free).
  void drawField(cv::Mat& image, const FieldDimensions& field, bool carpet, const cv::Scalar& lineColour) const;
  /// An arrow from the pose along its heading, `length` m long.
  void drawPose(cv::Mat& image, const Pose2& pose, const cv::Scalar& colour, double length = 0.35,
                int thickness = 2) const;
  /// The `sigmas`-sigma ellipse of a 2D Gaussian; nothing if the covariance is not finite.
  void drawEllipse(cv::Mat& image, const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, double sigmas,
                   const cv::Scalar& colour, int thickness = 1) const;
  void drawPolygon(cv::Mat& image, const std::vector<Eigen::Vector2d>& polygon, const cv::Scalar& colour,
                   int thickness = 2) const;

 private:
  Eigen::Vector2d min_;
  double scale_;
  int width_;
  int height_;
};

/// One line of a legend: a colour swatch and what it means.
struct LegendEntry {
  std::string text;
  cv::Scalar colour;
};

/// `view` with a title bar above and the legend below (entries wrapped to the image width).
cv::Mat framed(const cv::Mat& view, const std::string& title, const std::vector<LegendEntry>& legend);

/// Grey-scale occupancy like the paper's Fig. 4: p = 0 (free) white, p = 0.5 (unknown) mid-grey
/// 128, p = 1 (occupied) black; pixels outside the grid are unknown.
cv::Mat occupancyImage(const OccupancyLayer& layer, double now, const FieldView& view);
cv::Mat occupancyImage(const ObstacleMap& map, const FieldView& view);

/// The camera pose in the field frame from a robot pose and the camera in the robot frame.
Pose3 cameraInField(const Pose2& robot, const Pose3& cameraInRobot);
/// The camera's ground field of view (clipped at `maxDistance` m from its foot point) as a red
/// polygon and the optical axis' ground point as a red dot (none above the horizon).
void drawFieldOfView(cv::Mat& image, const FieldView& view, const CameraModel& camera, const Pose3& cameraInField,
                     double maxDistance);

/// The figures of one snapshot, for DIR/index.html.
struct SnapshotRecord {
  std::uint64_t cycle = 0;
  double time = 0.0;  ///< s, simulated (FrameInfo)
  std::string robot;
  struct Figures {
    std::string kind;                 ///< a subfolder of DIR: camera, vision, maps, gaze, top
    std::vector<std::string> shown;   ///< files relative to DIR, shown as pictures
    std::vector<std::string> linked;  ///< files relative to DIR, linked by name (a figure's panels)
  };
  std::vector<Figures> figures;  ///< in the order of snapshotKinds()
};

/// What DIR/index.html says about the run besides its snapshots.
struct SnapshotIndexInfo {
  std::string title;                    ///< e.g. the configuration and seed
  std::string video;                    ///< the animation's file relative to DIR, "" if none was written
  std::vector<std::string> lastPanels;  ///< the Fig. 4 panels of the last snapshot, relative to DIR
};

/// The kinds of figure in the order index.html shows them, with a line each on what they are.
const std::vector<std::pair<std::string, std::string>>& snapshotKinds();

/// DIR/index.html for `records`: one self-contained page (no network, no script library) with a
/// row per snapshot (cycle, simulated time, robot) and a column per kind, thumbnails linking to
/// the figures, and switches for the kinds shown.
std::string snapshotIndexHtml(const std::vector<SnapshotRecord>& records, const SnapshotIndexInfo& info);

/// Writes the figures of a `fovea run --snapshots DIR` for the first robot's pipeline, sorted into
/// subfolders by kind (file names in docs/figures.md): per snapshot camera/ the camera image,
/// vision/ the vision chain's debug image and the Fig. 3 (c) sensor-model view, maps/ the Fig. 4
/// mosaic, gaze/ the Fig. 5 entropy-map panels and top/ the field's top view, which is also a
/// frame of DIR/run.avi (MJPG). At the end DIR/index.html shows them all. Each figure is drawn
/// only from representations the pipeline provides; the simulator's GroundTruth adds the true
/// poses and obstacles.
class RunFigures {
 public:
  /// `framesPerSecond` of the animation (1 / (snapshot interval in s) plays it in real time);
  /// `title` heads index.html.
  RunFigures(std::filesystem::path dir, double framesPerSecond, std::string title = {});
  ~RunFigures();
  RunFigures(const RunFigures&) = delete;
  RunFigures& operator=(const RunFigures&) = delete;

  void snapshot(std::uint64_t cycle, const Pipeline& pipeline);
  /// Writes the four Fig. 4 panels of the last snapshot, closes the video and writes index.html.
  /// Returns a line for the run's output saying what was written.
  std::string finish();

 private:
  /// Writes `image` as DIR/kind/name and records it in the current snapshot.
  void write(const std::string& kind, const std::string& name, const cv::Mat& image);

  std::filesystem::path dir_;
  double framesPerSecond_;
  std::string title_;
  struct Video;
  std::unique_ptr<Video> video_;
  std::vector<std::pair<std::string, cv::Mat>> lastPanels_;  ///< file name, image
  std::vector<SnapshotRecord> records_;
};

/// A named image of one cycle.
struct Figure {
  std::string name;
  cv::Mat image;  ///< BGR
};

/// What the live viewer shows of one cycle (docs/viewer.md), drawn as --snapshots draws it:
/// "camera" and "vision" (the vision chain's debug image) when present, then, if the copy has the
/// field, "top" and each Fig. 4 layer the pipeline provides under its blackboard name
/// (VisionObstacleLayer, StaticObstacleLayer, TeammateObstacleLayer, ObstacleMap), whole-field
/// views at `pixelsPerMetre`.
std::vector<Figure> viewFigures(const BlackboardCopy& copy, std::uint64_t cycle, double pixelsPerMetre);

}  // namespace fovea::cli
