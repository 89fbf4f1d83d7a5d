// The vision chain's debug image (paper Fig. 3 (b)): the camera image with the scanlines reported
// as obstacle scanlines in cyan, the free samples in white, obstacle points in red, and the ball
// and landmarks in magenta; the field boundary in yellow, line segments in blue with their
// intersections (L, T, X), the centre circle's centre and the marks in orange; "image rejected" on
// an implausible image.

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "fovea/Module.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/GroundProjection.h"
#include "representations/perception/BallPercept.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/FieldBoundary.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/LinePercept.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/perception/VisionDebugImage.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"

struct VisionDebugImageProviderParameters {
  bool debugImage = false;  ///< draw VisionDebugImage
};

class VisionDebugImageProvider : public fovea::Module<VisionDebugImageProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&VisionDebugImageProvider::image_).require(&VisionDebugImageProvider::scanlines_);
    d.require(&VisionDebugImageProvider::obstacles_).require(&VisionDebugImageProvider::ball_);
    d.require(&VisionDebugImageProvider::landmarks_).require(&VisionDebugImageProvider::boundary_);
    d.require(&VisionDebugImageProvider::lines_).require(&VisionDebugImageProvider::matrix_);
    d.require(&VisionDebugImageProvider::info_);
    d.provide(&VisionDebugImageProvider::debug_);
    d.parameter("debugImage", &Params::debugImage, "draw the scan grid, samples and percepts into VisionDebugImage");
  }

  void update() override {
    VisionDebugImage& debug = *debug_;
    debug.timestamp = image_->timestamp;
    if (!params.debugImage) {
      debug.image.release();
      return;
    }
    debug.image = image_->image.empty() ? cv::Mat() : image_->image.clone();
    if (!debug.image.empty() && scanlines_->scanned) draw(debug.image);
  }

 private:
  void draw(cv::Mat& image) const {
    for (const auto& s : obstacles_->scanlines) {
      cv::line(image, cv::Point2d(s.imageStart.x(), s.imageStart.y()), cv::Point2d(s.imageEnd.x(), s.imageEnd.y()),
               cv::Scalar(255, 255, 0), 1);
    }
    const std::vector<int>& step = scanlines_->rowStep;
    for (const ColorScanline& line : scanlines_->scanlines) {
      for (const ColorRun& run : line.runs) {
        if (!isFree(run.colour)) continue;
        for (int k = 0, v = run.bottom; k < run.samples; ++k, v -= step[v])
          image.at<cv::Vec3b>(v, line.u) = cv::Vec3b(255, 255, 255);
      }
    }
    for (const auto& s : obstacles_->scanlines) {
      if (s.endsOnObstacle)
        cv::circle(image, cv::Point2d(s.imageEnd.x(), s.imageEnd.y()), 3, cv::Scalar(0, 0, 255), cv::FILLED);
    }
    const BallPercept& ball = *ball_;
    if (ball.seen) {
      cv::circle(image, cv::Point2d(ball.imageCentre.x(), ball.imageCentre.y()),
                 static_cast<int>(std::lround(ball.imageRadius)) + 2, cv::Scalar(255, 0, 255), 2);
    }
    auto mark = [&](const LandmarkObservation& o, const std::string& label) {
      const cv::Point2d p(o.imageFoot.x(), o.imageFoot.y());
      cv::rectangle(image, p - cv::Point2d(0.5 * o.imageWidth, 0), p + cv::Point2d(0.5 * o.imageWidth, -4),
                    cv::Scalar(255, 0, 255), 2);
      cv::putText(image, label, p + cv::Point2d(-0.5 * o.imageWidth, -10), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  cv::Scalar(255, 0, 255), 1);
    };
    for (const auto& p : landmarks_->goalPosts) {
      const char* side = p.side == GoalPostPercept::Side::left    ? "L"
                         : p.side == GoalPostPercept::Side::right ? "R"
                                                                  : "?";
      mark(p.observation, p.colour + " post " + side);
    }
    for (const auto& p : landmarks_->poles) {
      std::string name;
      for (const auto& b : p.bands) name += b.substr(0, 1);
      mark(p.observation, "pole " + name);
    }
    drawBoundaryAndLines(image);
    if (!scanlines_->plausible)
      cv::putText(image, "image rejected", {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 255), 2);
  }

  void drawBoundaryAndLines(cv::Mat& image) const {
    const FieldBoundary& b = *boundary_;
    for (std::size_t i = 1; i < b.points.size(); ++i) {
      cv::line(image, cv::Point2d(b.points[i - 1].x(), b.points[i - 1].y()),
               cv::Point2d(b.points[i].x(), b.points[i].y()), cv::Scalar(0, 255, 255), 2);
    }
    const LinePercept& lines = *lines_;
    for (const auto& s : lines.segments) {
      cv::line(image, cv::Point2d(s.imageFrom.x(), s.imageFrom.y()), cv::Point2d(s.imageTo.x(), s.imageTo.y()),
               cv::Scalar(255, 80, 0), 2);
    }
    if (!matrix_->valid) return;
    const fovea::CameraModel camera(info_->width, info_->height, info_->horizontalFov);
    const auto mark = [&](const Eigen::Vector2d& ground, const std::string& label) {
      const auto p = fovea::groundToImage(camera, matrix_->cameraInRobot, ground);
      if (!p) return;
      const cv::Point2d c(p->x(), p->y());
      cv::circle(image, c, 4, cv::Scalar(0, 128, 255), cv::FILLED);
      cv::putText(image, label, c + cv::Point2d(5, -5), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 128, 255), 1);
    };
    for (const auto& x : lines.intersections) {
      mark(x.position, x.type == LineIntersection::Type::L ? "L" : x.type == LineIntersection::Type::T ? "T" : "X");
    }
    if (lines.circle.seen) mark(lines.circle.centre, "circle");
    for (const auto& m : lines.penaltyMarks) mark(m.position, "mark");
  }

  fovea::In<CameraImage> image_;
  fovea::In<ColorScanlines> scanlines_;
  fovea::In<ObstaclePercept> obstacles_;
  fovea::In<BallPercept> ball_;
  fovea::In<LandmarkPercept> landmarks_;
  fovea::In<FieldBoundary> boundary_;
  fovea::In<LinePercept> lines_;
  fovea::In<CameraMatrix> matrix_;
  fovea::In<CameraInfo> info_;
  fovea::Out<VisionDebugImage> debug_;
};

FOVEA_MODULE(VisionDebugImageProvider,
             "The vision debug image: scanlines, free samples and percepts drawn on the camera image")
