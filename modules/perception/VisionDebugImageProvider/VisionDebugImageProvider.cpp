// The vision chain's debug image (paper Fig. 3 (b)): the camera image with the scanlines reported
// as obstacle scanlines in cyan, the free samples in white, obstacle points in red, and the ball
// and landmarks in magenta; "image rejected" on an implausible image.

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "fovea/Module.h"
#include "representations/perception/BallPercept.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/perception/VisionDebugImage.h"
#include "representations/platform/CameraImage.h"

struct VisionDebugImageProviderParameters {
  bool debugImage = false;  ///< draw VisionDebugImage
};

class VisionDebugImageProvider : public fovea::Module<VisionDebugImageProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&VisionDebugImageProvider::image_).require(&VisionDebugImageProvider::scanlines_);
    d.require(&VisionDebugImageProvider::obstacles_).require(&VisionDebugImageProvider::ball_);
    d.require(&VisionDebugImageProvider::landmarks_);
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
    if (!scanlines_->plausible)
      cv::putText(image, "image rejected", {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 255), 2);
  }

  fovea::In<CameraImage> image_;
  fovea::In<ColorScanlines> scanlines_;
  fovea::In<ObstaclePercept> obstacles_;
  fovea::In<BallPercept> ball_;
  fovea::In<LandmarkPercept> landmarks_;
  fovea::Out<VisionDebugImage> debug_;
};

FOVEA_MODULE(VisionDebugImageProvider,
             "The vision debug image: scanlines, free samples and percepts drawn on the camera image")
