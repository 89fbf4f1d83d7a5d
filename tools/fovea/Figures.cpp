#include "Figures.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <sstream>

#include "GazeFigures.h"
#include "representations/behavior/HeadMotionRequest.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/perception/VisionDebugImage.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/GroundTruth.h"

namespace fovea::cli {

namespace {

// Colours (BGR). Red is the camera's view as in the paper's Fig. 3 (c), blue the estimated pose.
const cv::Scalar kFieldOfView(40, 40, 230);
const cv::Scalar kEstimate(255, 90, 0);
const cv::Scalar kTruth(255, 255, 255);
const cv::Scalar kTrueObstacle(0, 140, 255);
const cv::Scalar kMapObstacle(255, 0, 255);
const cv::Scalar kTeammate(255, 255, 0);
const cv::Scalar kFreeRay(255, 230, 170);
const cv::Scalar kEndpoint(255, 0, 255);
const cv::Scalar kBall(0, 120, 255);
const cv::Scalar kBallEstimate(255, 255, 255);
const cv::Scalar kRobotBody(20, 20, 20);
const cv::Scalar kMapLine(90, 170, 90);
const cv::Scalar kTitleBar(45, 45, 45);
const cv::Scalar kLegendBar(235, 235, 235);

constexpr double kTopScale = 100.0;     // px per m of the whole-field views
constexpr double kSensorScale = 120.0;  // px per m of the sensor-model view
constexpr double kSensorWindow = 5.0;   // m, side of the sensor-model view
constexpr double kSensorAhead = 1.6;    // m, the sensor view's centre ahead of the robot
constexpr double kViewDistance =
    6.0;  // m, the field of view is clipped here: beyond, ground points are too uncertain to matter
constexpr double kEllipseSigmas = 2.0;  // 95 % ellipses (for 2D Gaussians 2 sigma hold 86 %); the legend says "2-sigma"
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar bgr(const FieldColour& c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

/// A representation the pipeline computes: on the blackboard under `name` with type T and
/// produced by a module (a representation nobody provides holds only its defaults).
/// `Source` is a Pipeline or the live viewer's BlackboardCopy of one.
template <class T, class Source>
const T* provided(const Source& pipeline, const std::string& name) {
  const Blackboard::Entry* entry = pipeline.blackboard().find(name);
  if (!entry || entry->type->name != RepresentationTraits<T>::name || pipeline.providerOf(name).empty()) return nullptr;
  return static_cast<const T*>(entry->data.get());
}

/// A representation the platform writes (the simulator's GroundTruth, FieldDimensions, ...).
template <class T, class Source>
const T* platformInput(const Source& pipeline, const std::string& name) {
  const Blackboard::Entry* entry = pipeline.blackboard().find(name);
  if (!entry || entry->type->name != RepresentationTraits<T>::name) return nullptr;
  return static_cast<const T*>(entry->data.get());
}

std::string fixed(double value, int decimals) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << value;
  return s.str();
}

std::string numberedStem(const std::string& stem, std::uint64_t cycle) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06llu", stem.c_str(), static_cast<unsigned long long>(cycle));
  return name;
}

std::string numbered(const std::string& stem, std::uint64_t cycle) { return numberedStem(stem, cycle) + ".png"; }

/// Everything a figure may show of one cycle, each piece null when the pipeline lacks it.
struct Scene {
  const FieldDimensions* field = nullptr;
  const GroundTruth* truth = nullptr;
  const RobotPose* pose = nullptr;
  const BallModel* ball = nullptr;
  const ObstacleList* obstacles = nullptr;
  const ObstaclePercept* percept = nullptr;
  const CameraMatrix* cameraMatrix = nullptr;
  const HeadMotionRequest* head = nullptr;
  CameraModel camera;
  bool hasCamera = false;  ///< the platform wrote CameraInfo, so `camera` is the robot's
  double time = 0.0;       ///< s
  std::string robot;

  template <class Source>
  explicit Scene(const Source& p) {
    field = platformInput<FieldDimensions>(p, "FieldDimensions");
    truth = platformInput<GroundTruth>(p, "GroundTruth");
    pose = provided<RobotPose>(p, "RobotPose");
    ball = provided<BallModel>(p, "BallModel");
    obstacles = provided<ObstacleList>(p, "ObstacleList");
    percept = provided<ObstaclePercept>(p, "ObstaclePercept");
    cameraMatrix = provided<CameraMatrix>(p, "CameraMatrix");
    head = provided<HeadMotionRequest>(p, "HeadMotionRequest");
    if (const auto* info = platformInput<CameraInfo>(p, "CameraInfo")) {
      camera = CameraModel(info->width, info->height, info->horizontalFov);
      hasCamera = true;
    }
    if (const auto* frame = platformInput<FrameInfo>(p, "FrameInfo")) time = frame->time;
    robot = truth ? truth->robotName : std::string("robot");
  }

  std::optional<Pose2> estimatedPose() const {
    if (!pose) return std::nullopt;
    return Pose2(pose->x, pose->y, pose->theta);
  }
  /// The pose the robot acts on: its estimate, else (no self-localization) the true pose.
  std::optional<Pose2> workingPose() const {
    if (auto estimate = estimatedPose()) return estimate;
    if (truth) return truth->robotPose;
    return std::nullopt;
  }
};

void drawTrueObjects(cv::Mat& image, const FieldView& view, const GroundTruth& truth, bool filled) {
  for (const auto* list : {&truth.robots, &truth.obstacles}) {
    for (const GroundTruthObject& o : *list) {
      const cv::Point at = view.pixel(o.position);
      const int radius = view.pixels(o.radius);
      if (filled) {
        cv::circle(image, at, radius, kRobotBody, cv::FILLED, cv::LINE_AA);
        cv::circle(image, at, radius, o.teammate ? kTeammate : kTrueObstacle, 2, cv::LINE_AA);
      } else {
        cv::circle(image, at, radius, o.teammate ? kTeammate : kTrueObstacle, 2, cv::LINE_AA);
      }
    }
  }
}

void drawPoses(cv::Mat& image, const FieldView& view, const Scene& scene, bool withEllipse) {
  if (scene.truth) view.drawPose(image, scene.truth->robotPose, kTruth, 0.35, 3);
  if (auto estimate = scene.estimatedPose()) {
    if (withEllipse)
      view.drawEllipse(image, estimate->translation(), scene.pose->covariance.topLeftCorner<2, 2>(), kEllipseSigmas,
                       kEstimate, 2);
    view.drawPose(image, *estimate, kEstimate, 0.35, 3);
  }
}

std::vector<LegendEntry> poseLegend(const Scene& scene) {
  std::vector<LegendEntry> legend;
  if (scene.pose) legend.push_back({"estimated pose (RobotPose)", kEstimate});
  if (scene.truth) legend.push_back({"true pose", kTruth});
  return legend;
}

cv::Mat sensorView(const Scene& scene) {
  const Pose2 robot = *scene.workingPose();
  const Eigen::Vector2d centre = robot * Eigen::Vector2d(kSensorAhead, 0.0);
  const Eigen::Vector2d half = Eigen::Vector2d::Constant(0.5 * kSensorWindow);
  const FieldView view(centre - half, centre + half, kSensorScale);
  cv::Mat image = view.canvas(bgr(scene.field->colour("floor")));
  view.drawField(image, *scene.field, true, bgr(scene.field->colour("line")));
  if (scene.truth) drawTrueObjects(image, view, *scene.truth, true);

  std::vector<LegendEntry> legend = {{"robot pose", kEstimate}};
  if (scene.percept) {
    const Eigen::Matrix2d rotation = robot.rotation();
    int hits = 0;
    // Half transparent: hundreds of scanlines would otherwise hide the field lines beneath them.
    cv::Mat rays = image.clone();
    for (const ObstacleScanline& s : scene.percept->scanlines) {
      cv::line(rays, view.pixel(robot * s.groundStart), view.pixel(robot * s.groundEnd), kFreeRay, 1, cv::LINE_AA);
    }
    cv::addWeighted(rays, 0.6, image, 0.4, 0.0, image);
    for (const ObstacleScanline& s : scene.percept->scanlines) {
      if (!s.endsOnObstacle) continue;
      ++hits;
      const Eigen::Vector2d end = robot * s.groundEnd;
      view.drawEllipse(image, end, rotation * s.endCovariance * rotation.transpose(), kEllipseSigmas, kEndpoint, 1);
      cv::circle(image, view.pixel(end), 3, kEndpoint, cv::FILLED, cv::LINE_AA);
    }
    legend.push_back({"free scanline (" + std::to_string(scene.percept->scanlines.size()) + ")", kFreeRay});
    legend.push_back({"obstacle point, 2-sigma (" + std::to_string(hits) + ")", kEndpoint});
  }
  if (scene.cameraMatrix && scene.cameraMatrix->valid) {
    drawFieldOfView(image, view, scene.camera, cameraInField(robot, scene.cameraMatrix->cameraInRobot), kViewDistance);
    legend.push_back({"field of view / optical axis on the ground", kFieldOfView});
  }
  if (scene.truth) legend.push_back({"true robots", kTrueObstacle});
  view.drawPose(image, robot, kEstimate, 0.35, 3);
  const std::string frame = scene.pose ? "estimated pose" : "true pose (no RobotPose)";
  return framed(image, "Sensor model (Fig. 3c), " + scene.robot + ", t = " + fixed(scene.time, 2) + " s, " + frame,
                legend);
}

/// One Fig. 4 panel: a layer in grey with poses and true obstacles on top.
cv::Mat mapPanel(cv::Mat grey, const FieldView& view, const Scene& scene, const std::string& title) {
  view.drawField(grey, *scene.field, false, kMapLine);
  if (scene.truth) drawTrueObjects(grey, view, *scene.truth, false);
  drawPoses(grey, view, scene, false);
  std::vector<LegendEntry> legend = {
      {"free", cv::Scalar(255, 255, 255)}, {"unknown", cv::Scalar(128, 128, 128)}, {"occupied", cv::Scalar(0, 0, 0)}};
  for (const LegendEntry& e : poseLegend(scene)) legend.push_back(e);
  if (scene.truth) {
    legend.push_back({"true robots/obstacles", kTrueObstacle});
    legend.push_back({"true teammate", kTeammate});
  }
  return framed(grey, title + ", t = " + fixed(scene.time, 2) + " s", legend);
}

/// The occupancy layers and the fused map of the paper's Fig. 4.
struct MapLayer {
  const char* name;
  const char* file;
  const char* title;
};
const MapLayer kMapLayers[] = {{"VisionObstacleLayer", "fig4_a_vision.png", "(a) vision layer"},
                               {"StaticObstacleLayer", "fig4_b_static.png", "(b) static layer"},
                               {"TeammateObstacleLayer", "fig4_c_teammate.png", "(c) teammate layer"},
                               {"ObstacleMap", "fig4_d_fused.png", "(d) fused map"}};

cv::Mat unavailablePanel(const FieldView& view, const Scene& scene, const std::string& title, const std::string& name) {
  cv::Mat grey = view.canvas(cv::Scalar(128, 128, 128));
  cv::putText(grey, "no provider for " + name, {view.pixels(0.8), view.pixels(0.45)}, kFont, 0.6,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return mapPanel(grey, view, scene, title);
}

template <class Source>
cv::Mat topView(const Scene& scene, const Source& pipeline, std::uint64_t cycle, double scale = kTopScale) {
  const FieldView view = FieldView::wholeField(*scene.field, scale);
  cv::Mat image = view.canvas(bgr(scene.field->colour("floor")));
  view.drawField(image, *scene.field, true, bgr(scene.field->colour("line")));
  std::vector<LegendEntry> legend;

  if (scene.truth) {
    const GroundTruth& truth = *scene.truth;
    if (scene.hasCamera) {
      drawFieldOfView(image, view, scene.camera, truth.cameraPose, kViewDistance);
      legend.push_back({"true field of view / optical axis", kFieldOfView});
    }
    drawTrueObjects(image, view, truth, true);
    for (const GroundTruthObject& r : truth.robots)
      view.drawPose(image, Pose2(r.position, r.theta), r.teammate ? kTeammate : kTrueObstacle, 0.2, 2);
    legend.push_back({"opponents/obstacles", kTrueObstacle});
    legend.push_back({"teammates", kTeammate});
    // Drawn larger than its 6.5 cm so that it shows at the scale of the field.
    const int ballRadius = std::max(6, view.pixels(truth.ballRadius));
    cv::circle(image, view.pixel(truth.ballPosition), ballRadius + 1, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_AA);
    cv::circle(image, view.pixel(truth.ballPosition), ballRadius, kBall, cv::FILLED, cv::LINE_AA);
    legend.push_back({"true ball", kBall});
  }
  if (scene.obstacles) {
    for (const Obstacle& o : scene.obstacles->obstacles) {
      view.drawEllipse(image, o.centroid, o.covariance, kEllipseSigmas, kMapObstacle, 2);
      cv::drawMarker(image, view.pixel(o.centroid), kMapObstacle, cv::MARKER_CROSS, 10, 2);
    }
    legend.push_back(
        {"ObstacleList, 2-sigma (" + std::to_string(scene.obstacles->obstacles.size()) + ")", kMapObstacle});
  }
  if (scene.ball && scene.ball->everSeen) {
    // A ball estimate the filter no longer trusts is drawn dashed-thin, so that it does not read as a belief.
    const int thickness = scene.ball->valid ? 2 : 1;
    view.drawEllipse(image, scene.ball->position, scene.ball->covariance.topLeftCorner<2, 2>(), kEllipseSigmas,
                     kBallEstimate, thickness);
    cv::drawMarker(image, view.pixel(scene.ball->position), kBallEstimate, cv::MARKER_TILTED_CROSS, 12, thickness);
    legend.push_back(
        {std::string("estimated ball, 2-sigma") + (scene.ball->valid ? "" : " (not valid)"), kBallEstimate});
  }
  if (scene.head && scene.head->mode == HeadMotionRequest::Mode::gazePoint) {
    if (auto robot = scene.workingPose()) {
      cv::drawMarker(image, view.pixel(*robot * scene.head->gazePoint), kFieldOfView, cv::MARKER_CROSS, 18, 3);
      legend.push_back({"gaze target (" + pipeline.providerOf("HeadMotionRequest") + ")", kFieldOfView});
    }
  }
  drawPoses(image, view, scene, true);
  if (scene.pose) legend.push_back({"estimated pose, 2-sigma", kEstimate});
  if (scene.truth) legend.push_back({"true pose", kTruth});

  std::string title =
      "Top view of " + scene.robot + ", t = " + fixed(scene.time, 2) + " s (cycle " + std::to_string(cycle) + ")";
  if (scene.pose && scene.truth) {
    const double error = (scene.estimatedPose()->translation() - scene.truth->robotPose.translation()).norm();
    title += ", pose error " + fixed(error, 2) + " m";
  }
  return framed(image, title, legend);
}

}  // namespace

FieldView::FieldView(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double pixelsPerMetre)
    : min_(min), scale_(pixelsPerMetre) {
  width_ = std::max(1, static_cast<int>(std::lround((max.x() - min.x()) * scale_)));
  height_ = std::max(1, static_cast<int>(std::lround((max.y() - min.y()) * scale_)));
}

FieldView FieldView::wholeField(const FieldDimensions& field, double pixelsPerMetre) {
  const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
  return FieldView(-half, half, pixelsPerMetre);
}

cv::Point2d FieldView::pixelExact(const Eigen::Vector2d& field) const {
  return {(field.x() - min_.x()) * scale_, height_ - (field.y() - min_.y()) * scale_};
}

cv::Point FieldView::pixel(const Eigen::Vector2d& field) const {
  const cv::Point2d p = pixelExact(field);
  // Clamped far outside the image: OpenCV clips lines itself, but not coordinates beyond int range.
  const double limit = 1e6;
  return {static_cast<int>(std::floor(std::clamp(p.x, -limit, limit))),
          static_cast<int>(std::floor(std::clamp(p.y, -limit, limit)))};
}

Eigen::Vector2d FieldView::fieldAt(int column, int row) const {
  return {min_.x() + (column + 0.5) / scale_, min_.y() + (height_ - row - 0.5) / scale_};
}

int FieldView::pixels(double metres) const { return std::max(1, static_cast<int>(std::lround(metres * scale_))); }

cv::Mat FieldView::canvas(const cv::Scalar& colour) const { return cv::Mat(height_, width_, CV_8UC3, colour); }

void FieldView::drawField(cv::Mat& image, const FieldDimensions& field, bool carpet,
                          const cv::Scalar& lineColour) const {
  if (carpet) {
    const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
    cv::rectangle(image, pixel(Eigen::Vector2d(-half.x(), half.y())), pixel(Eigen::Vector2d(half.x(), -half.y())),
                  bgr(field.colour("carpet")), cv::FILLED);
  }
  const int lineWidth = carpet ? pixels(field.lineWidth) : 1;
  for (const FieldLine& line : field.lines)
    cv::line(image, pixel(line.from), pixel(line.to), lineColour, lineWidth, cv::LINE_AA);
  cv::circle(image, pixel(Eigen::Vector2d::Zero()), pixels(0.5 * field.centreCircleDiameter), lineColour, lineWidth,
             cv::LINE_AA);
  for (const FieldMark& mark : field.marks) {
    const Eigen::Vector2d dx(0.5 * mark.size, 0.0);
    const Eigen::Vector2d dy(0.0, 0.5 * mark.size);
    cv::line(image, pixel(mark.position - dx), pixel(mark.position + dx), lineColour, lineWidth, cv::LINE_AA);
    cv::line(image, pixel(mark.position - dy), pixel(mark.position + dy), lineColour, lineWidth, cv::LINE_AA);
  }
  // On the carpet goals and poles are solid; on a map only outlined, so that the static layer's
  // occupied cells beneath them stay visible.
  const int solid = carpet ? cv::FILLED : 1;
  for (const FieldGoal& goal : field.goals) {
    const cv::Scalar colour = bgr(field.colour(goal.colour));
    // The frame behind the goal line: away from the field centre.
    const double outward = goal.leftPost.x() >= 0.0 ? 1.0 : -1.0;
    const Eigen::Vector2d back(outward * goal.depth, 0.0);
    const std::vector<Eigen::Vector2d> frame = {goal.leftPost, goal.leftPost + back, goal.rightPost + back,
                                                goal.rightPost};
    const int thickness = carpet ? 2 : 1;
    for (std::size_t i = 0; i + 1 < frame.size(); ++i)
      cv::line(image, pixel(frame[i]), pixel(frame[i + 1]), colour, thickness, cv::LINE_AA);
    if (carpet)
      cv::line(image, pixel(goal.leftPost), pixel(goal.rightPost), colour, std::max(2, pixels(0.5 * goal.postDiameter)),
               cv::LINE_AA);
    for (const Eigen::Vector2d& post : {goal.leftPost, goal.rightPost}) {
      cv::circle(image, pixel(post), pixels(0.5 * goal.postDiameter) + 2, colour, solid, cv::LINE_AA);
    }
  }
  for (const FieldPole& pole : field.poles) {
    const int radius = pixels(0.5 * pole.diameter) + 2;
    if (carpet) {
      // Bands as rings from the outside (bottom band) in, so that every band shows from above.
      for (std::size_t i = 0; i < pole.bands.size(); ++i) {
        const int r = std::max(2, static_cast<int>(radius * (pole.bands.size() - i) / pole.bands.size()));
        cv::circle(image, pixel(pole.position), r, bgr(field.colour(pole.bands[i])), cv::FILLED, cv::LINE_AA);
      }
    }
    cv::circle(image, pixel(pole.position), radius, carpet ? cv::Scalar(0, 0, 0) : lineColour, 1, cv::LINE_AA);
  }
  for (const FieldObstacle& o : field.obstacles)
    cv::circle(image, pixel(o.position), pixels(o.radius), carpet ? kRobotBody : lineColour, solid, cv::LINE_AA);
}

void FieldView::drawPose(cv::Mat& image, const Pose2& pose, const cv::Scalar& colour, double length,
                         int thickness) const {
  const cv::Point from = pixel(pose.translation());
  const cv::Point to = pixel(pose * Eigen::Vector2d(length, 0.0));
  // A dark outline keeps light arrows apart from the white field lines.
  cv::circle(image, from, thickness + 3, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_AA);
  cv::arrowedLine(image, from, to, cv::Scalar(0, 0, 0), thickness + 2, cv::LINE_AA, 0, 0.3);
  cv::circle(image, from, thickness + 2, colour, cv::FILLED, cv::LINE_AA);
  cv::arrowedLine(image, from, to, colour, thickness, cv::LINE_AA, 0, 0.3);
}

void FieldView::drawEllipse(cv::Mat& image, const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance,
                            double sigmas, const cv::Scalar& colour, int thickness) const {
  if (!mean.allFinite() || !covariance.allFinite()) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(0.5 * (covariance + covariance.transpose()));
  const Eigen::Vector2d values = solver.eigenvalues().cwiseMax(0.0);
  const Eigen::Vector2d major = solver.eigenvectors().col(1);
  const cv::Size axes(std::max(1, static_cast<int>(std::lround(sigmas * std::sqrt(values(1)) * scale_))),
                      std::max(1, static_cast<int>(std::lround(sigmas * std::sqrt(values(0)) * scale_))));
  // Beyond the image an ellipse says nothing: such a covariance means "unknown".
  if (axes.width > 4 * (width_ + height_)) return;
  // Image rows grow downwards, so angles turn the other way.
  const double angle = -std::atan2(major.y(), major.x()) * 180.0 / std::numbers::pi;
  cv::ellipse(image, pixel(mean), axes, angle, 0.0, 360.0, colour, thickness, cv::LINE_AA);
}

void FieldView::drawPolygon(cv::Mat& image, const std::vector<Eigen::Vector2d>& polygon, const cv::Scalar& colour,
                            int thickness) const {
  std::vector<cv::Point> points;
  points.reserve(polygon.size());
  for (const Eigen::Vector2d& p : polygon) points.push_back(pixel(p));
  cv::polylines(image, points, true, colour, thickness, cv::LINE_AA);
}

cv::Mat framed(const cv::Mat& view, const std::string& title, const std::vector<LegendEntry>& legend) {
  constexpr int kTitleHeight = 32;
  constexpr int kRowHeight = 22;
  constexpr int kSwatch = 14;
  constexpr double kLegendFont = 0.45;
  // Lay the legend out first to know how many rows it needs.
  std::vector<std::pair<cv::Point, const LegendEntry*>> placed;
  int x = 8;
  int row = 0;
  for (const LegendEntry& e : legend) {
    int baseline = 0;
    const int width = kSwatch + 6 + cv::getTextSize(e.text, kFont, kLegendFont, 1, &baseline).width + 18;
    if (x > 8 && x + width > view.cols) {
      x = 8;
      ++row;
    }
    placed.push_back({{x, row}, &e});
    x += width;
  }
  const int legendHeight = legend.empty() ? 0 : (row + 1) * kRowHeight + 6;
  cv::Mat out(kTitleHeight + view.rows + legendHeight, view.cols, CV_8UC3, kLegendBar);
  out.rowRange(0, kTitleHeight).setTo(kTitleBar);
  cv::putText(out, title, {8, 22}, kFont, 0.55, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  view.copyTo(out.rowRange(kTitleHeight, kTitleHeight + view.rows));
  for (const auto& [at, e] : placed) {
    const int top = kTitleHeight + view.rows + 6 + at.y * kRowHeight;
    const cv::Rect swatch(at.x, top + 2, kSwatch, kSwatch);
    cv::rectangle(out, swatch, e->colour, cv::FILLED);
    cv::rectangle(out, swatch, cv::Scalar(60, 60, 60), 1);
    cv::putText(out, e->text, {at.x + kSwatch + 6, top + 14}, kFont, kLegendFont, cv::Scalar(20, 20, 20), 1,
                cv::LINE_AA);
  }
  return out;
}

namespace {

/// Grey level of an occupancy probability: 255 free .. 0 occupied.
template <class Probability>
cv::Mat greyImage(const GridGeometry& grid, const FieldView& view, Probability&& probability) {
  cv::Mat image(view.height(), view.width(), CV_8UC3);
  for (int row = 0; row < view.height(); ++row) {
    auto* line = image.ptr<cv::Vec3b>(row);
    for (int column = 0; column < view.width(); ++column) {
      const CellIndex cell = grid.cellOf(view.fieldAt(column, row));
      const double p = grid.contains(cell) ? probability(grid.index(cell)) : 0.5;
      const auto grey = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - std::clamp(p, 0.0, 1.0))));
      line[column] = cv::Vec3b(grey, grey, grey);
    }
  }
  return image;
}

}  // namespace

cv::Mat occupancyImage(const OccupancyLayer& layer, double now, const FieldView& view) {
  const bool complete = layer.cells.size() == layer.geometry.cellCount();
  return greyImage(layer.geometry, view, [&](std::size_t i) { return complete ? layer.probability(i, now) : 0.5; });
}

cv::Mat occupancyImage(const ObstacleMap& map, const FieldView& view) {
  const bool complete = map.probability.size() == map.geometry.cellCount();
  return greyImage(map.geometry, view,
                   [&](std::size_t i) { return complete ? static_cast<double>(map.probability[i]) : 0.5; });
}

Pose3 cameraInField(const Pose2& robot, const Pose3& cameraInRobot) {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  rotation.topLeftCorner<2, 2>() = robot.rotation();
  return Pose3(rotation, Eigen::Vector3d(robot.x, robot.y, 0.0)) * cameraInRobot;
}

void drawFieldOfView(cv::Mat& image, const FieldView& view, const CameraModel& camera, const Pose3& cameraInField,
                     double maxDistance) {
  const std::vector<Eigen::Vector2d> polygon = camera.fieldOfViewPolygon(cameraInField, maxDistance);
  if (polygon.size() >= 3) view.drawPolygon(image, polygon, kFieldOfView, 2);
  if (auto axis = camera.groundPoint(cameraInField, Eigen::Vector2d(camera.cx(), camera.cy()))) {
    if ((*axis - cameraInField.translation.head<2>()).norm() <= maxDistance) {
      cv::circle(image, view.pixel(*axis), 6, kFieldOfView, cv::FILLED, cv::LINE_AA);
    }
  }
}

namespace {

/// The four Fig. 4 panels (file name, image) and their 2 x 2 mosaic; false if no map is provided.
bool mapFigures(const Pipeline& pipeline, const Scene& scene, std::vector<std::pair<std::string, cv::Mat>>& panels,
                cv::Mat& mosaic) {
  const FieldView view = FieldView::wholeField(*scene.field, kTopScale);
  panels.clear();
  bool anyMap = false;
  for (const MapLayer& layer : kMapLayers) {
    cv::Mat panel;
    if (const auto* map = provided<ObstacleMap>(pipeline, layer.name)) {
      panel = mapPanel(occupancyImage(*map, view), view, scene, layer.title);
    } else if (const auto* occupancy = provided<OccupancyLayer>(pipeline, layer.name)) {
      panel = mapPanel(occupancyImage(*occupancy, occupancy->time, view), view, scene, layer.title);
    } else {
      panel = unavailablePanel(view, scene, layer.title, layer.name);
      panels.emplace_back(layer.file, panel);
      continue;
    }
    anyMap = true;
    panels.emplace_back(layer.file, panel);
  }
  if (!anyMap) return false;
  cv::Mat top, bottom;
  cv::hconcat(panels[0].second, panels[1].second, top);
  cv::hconcat(panels[2].second, panels[3].second, bottom);
  cv::vconcat(top, bottom, mosaic);
  return true;
}

}  // namespace

struct RunFigures::Video {
  cv::VideoWriter writer;
  bool failed = false;
};

RunFigures::RunFigures(std::filesystem::path dir, double framesPerSecond, std::string title)
    : dir_(std::move(dir)),
      framesPerSecond_(framesPerSecond),
      title_(std::move(title)),
      video_(std::make_unique<Video>()) {
  std::filesystem::create_directories(dir_);
}

RunFigures::~RunFigures() = default;

void RunFigures::write(const std::string& kind, const std::string& name, const cv::Mat& image) {
  std::filesystem::create_directories(dir_ / kind);
  cv::imwrite((dir_ / kind / name).string(), image);
  auto& figures = records_.back().figures;
  auto it = std::find_if(figures.begin(), figures.end(), [&](const auto& f) { return f.kind == kind; });
  if (it == figures.end()) it = figures.insert(figures.end(), {kind, {}, {}});
  it->shown.push_back(kind + "/" + name);
}

void RunFigures::snapshot(std::uint64_t cycle, const Pipeline& pipeline) {
  const Scene scene(pipeline);
  records_.push_back({cycle, scene.time, scene.robot, {}});
  if (const auto* image = platformInput<CameraImage>(pipeline, "CameraImage"); image && !image->image.empty()) {
    write("camera", numbered("camera", cycle), image->image);
  }
  if (const auto* debug = provided<VisionDebugImage>(pipeline, "VisionDebugImage"); debug && !debug->image.empty()) {
    write("vision", numbered("vision", cycle), debug->image);
  }
  if (scene.field && scene.workingPose() && scene.hasCamera)
    write("vision", numbered("sensor", cycle), sensorView(scene));
  std::vector<std::pair<std::string, cv::Mat>> panels;
  if (cv::Mat mosaic; scene.field && mapFigures(pipeline, scene, panels, mosaic)) {
    write("maps", numbered("fig4", cycle), mosaic);
    lastPanels_ = std::move(panels);
  }

  const std::vector<std::filesystem::path> gaze =
      writeGazeFigures(pipeline, dir_ / "gaze", numberedStem("gaze", cycle));
  if (!gaze.empty()) {
    // writeGazeFigures lists the four panels, then the composite of all four.
    SnapshotRecord::Figures figures{"gaze", {"gaze/" + gaze.back().filename().string()}, {}};
    for (std::size_t i = 0; i + 1 < gaze.size(); ++i) figures.linked.push_back("gaze/" + gaze[i].filename().string());
    records_.back().figures.push_back(figures);
  }
  if (!scene.field) return;

  const cv::Mat frame = topView(scene, pipeline, cycle);
  write("top", numbered("top", cycle), frame);
  if (video_->failed) return;
  if (!video_->writer.isOpened()) {
    const bool opened = video_->writer.open((dir_ / "run.avi").string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                                            framesPerSecond_, frame.size(), true);
    if (!opened) {
      video_->failed = true;
      return;
    }
  }
  video_->writer.write(frame);
}

std::string RunFigures::finish() {
  SnapshotIndexInfo info{title_, {}, {}};
  if (!lastPanels_.empty()) std::filesystem::create_directories(dir_ / "maps");
  for (const auto& [file, image] : lastPanels_) {
    cv::imwrite((dir_ / "maps" / file).string(), image);
    info.lastPanels.push_back("maps/" + file);
  }
  const bool video = video_->writer.isOpened();
  video_->writer.release();
  if (video) info.video = "run.avi";
  std::ofstream(dir_ / "index.html") << snapshotIndexHtml(records_, info);
  std::string folders;
  for (const auto& kind : snapshotKinds()) {
    const bool written = std::any_of(records_.begin(), records_.end(), [&](const SnapshotRecord& r) {
      return std::any_of(r.figures.begin(), r.figures.end(), [&](const auto& f) { return f.kind == kind.first; });
    });
    if (written) folders += (folders.empty() ? "" : ", ") + kind.first + "/";
  }
  std::string summary = "figures: " + (dir_ / "index.html").string() + " (" + std::to_string(records_.size()) +
                        " snapshots in " + (folders.empty() ? std::string("no folder") : folders);
  summary += video ? "; animation run.avi)" : "; animation as top/top_*.png: this OpenCV cannot write MJPG video)";
  return summary;
}

std::vector<Figure> viewFigures(const BlackboardCopy& copy, std::uint64_t cycle, double pixelsPerMetre) {
  std::vector<Figure> figures;
  if (const auto* image = platformInput<CameraImage>(copy, "CameraImage"); image && !image->image.empty()) {
    figures.push_back({"camera", image->image});
  }
  if (const auto* debug = provided<VisionDebugImage>(copy, "VisionDebugImage"); debug && !debug->image.empty()) {
    figures.push_back({"vision", debug->image});
  }
  const Scene scene(copy);
  if (!scene.field) return figures;
  figures.push_back({"top", topView(scene, copy, cycle, pixelsPerMetre)});
  const FieldView view = FieldView::wholeField(*scene.field, pixelsPerMetre);
  for (const MapLayer& layer : kMapLayers) {
    if (const auto* map = provided<ObstacleMap>(copy, layer.name)) {
      figures.push_back({layer.name, mapPanel(occupancyImage(*map, view), view, scene, layer.title)});
    } else if (const auto* occupancy = provided<OccupancyLayer>(copy, layer.name)) {
      figures.push_back(
          {layer.name, mapPanel(occupancyImage(*occupancy, occupancy->time, view), view, scene, layer.title)});
    }
  }
  return figures;
}

}  // namespace fovea::cli
