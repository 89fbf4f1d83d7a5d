// The ball from the orange samples of the colour scanlines (paper section V-B).
//
// Each orange sample not inside a candidate found already seeds a region grow through the image
// (its row, then the column through the row's centre, then the row through the column's centre);
// the box is accepted if its size is within [minBallSizeRatio, maxBallSizeRatio] of the ball's
// expected size at that pixel, and the largest accepted one is the ball, projected through its
// centre onto the plane at ball-radius height. Only candidates whose bottom lies on the field side of
// the FieldBoundary count: an orange thing above the carpet's end (a shirt in the hall) is no ball.

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/GroundProjection.h"
#include "representations/perception/BallPercept.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/ColorTable.h"
#include "representations/perception/FieldBoundary.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"

struct BallPerceptorParameters {
  double minBallSizeRatio = 0.5;  ///< smallest accepted measured / expected ball diameter
  double maxBallSizeRatio = 1.8;  ///< largest accepted measured / expected ball diameter
  double boundaryMargin = 4.0;    ///< px a ball's bottom may lie above the field boundary
};

class BallPerceptor : public fovea::Module<BallPerceptorParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&BallPerceptor::scanlines_).require(&BallPerceptor::image_).require(&BallPerceptor::info_);
    d.require(&BallPerceptor::matrix_).require(&BallPerceptor::field_).require(&BallPerceptor::table_);
    d.require(&BallPerceptor::boundary_);
    d.provide(&BallPerceptor::percept_);
    d.parameter("minBallSizeRatio", &Params::minBallSizeRatio, "smallest accepted measured / expected ball diameter")
        .range(0.05, 1.0);
    d.parameter("maxBallSizeRatio", &Params::maxBallSizeRatio, "largest accepted measured / expected ball diameter")
        .range(1.0, 10.0);
    d.parameter("boundaryMargin", &Params::boundaryMargin,
                "how far a ball's bottom may lie above the field boundary (the boundary is sampled)")
        .withUnit("px")
        .range(0.0, 100.0);
  }

  void update() override {
    BallPercept& ball = *percept_;
    ball = BallPercept{};
    ball.time = image_->timestamp;
    if (!scanlines_->plausible) return;
    const fovea::CameraModel camera(info_->width, info_->height, info_->horizontalFov);
    const fovea::Pose3& pose = matrix_->cameraInRobot;
    const double diameter = field_->ballDiameter;
    const std::optional<Candidate> best = largestBall(camera, pose, diameter);
    if (!best) return;
    const auto position = fovea::imageToGround(camera, pose, {best->u, best->v}, 0.5 * diameter);
    if (!position) return;
    ball.seen = true;
    ball.position = *position;
    ball.covariance =
        fovea::groundPointCovariance(pose, *position, matrix_->sigmaTilt, matrix_->sigmaPan, 0.5 * diameter);
    ball.imageCentre = {best->u, best->v};
    ball.imageRadius = 0.5 * best->diameter;
    ball.bearing = std::atan2(position->y(), position->x());
    ball.distance = position->norm();
  }

 private:
  struct Candidate {
    double u = 0.0, v = 0.0;  // px, centre
    double diameter = 0.0;    // px
  };

  std::optional<Candidate> largestBall(const fovea::CameraModel& camera, const fovea::Pose3& pose,
                                       double ballDiameter) const {
    const ColorTable& table = *table_;
    const cv::Mat& image = image_->image;
    const auto isOrange = [](ColorClass c) { return c == ColorClass::orange; };
    std::optional<Candidate> best;
    std::vector<Candidate> seen;
    const auto grow = [&](int u, int v) {
      const bool covered = std::any_of(seen.begin(), seen.end(), [&](const Candidate& b) {
        return std::hypot(u + 0.5 - b.u, v + 0.5 - b.v) <= 0.75 * b.diameter + 1.0;
      });
      if (covered) return;
      const double expected0 =
          fovea::apparentDiameter(camera, pose, {u + 0.5, v + 0.5}, ballDiameter, 0.5 * ballDiameter);
      const int maxLength = static_cast<int>(3.0 * std::max(expected0, 4.0));
      const auto [l0, r0] = colorExtent(table, image, u, v, true, maxLength, isOrange);
      const int cu0 = (l0 + r0) / 2;
      const auto [top, bottom] = colorExtent(table, image, cu0, v, false, maxLength, isOrange);
      const int cv = (top + bottom) / 2;
      const auto [l, r] = table.at(image, cu0, cv) == ColorClass::orange
                              ? colorExtent(table, image, cu0, cv, true, maxLength, isOrange)
                              : std::pair{l0, r0};
      const Candidate b{0.5 * (l + r + 1), 0.5 * (top + bottom + 1), double(std::max(r - l + 1, bottom - top + 1))};
      seen.push_back(b);
      const double expected = fovea::apparentDiameter(camera, pose, {b.u, b.v}, ballDiameter, 0.5 * ballDiameter);
      if (expected <= 0.0) return;
      // Very small balls are quantised to whole pixels; allow one pixel either way.
      const double ratioLo = (b.diameter + 1.0) / expected;
      const double ratioHi = std::max(b.diameter - 1.0, 1.0) / expected;
      if (ratioLo < params.minBallSizeRatio || ratioHi > params.maxBallSizeRatio) return;
      if (!boundary_->onField(b.u, b.v + 0.5 * b.diameter, params.boundaryMargin)) return;
      if (!best || b.diameter > best->diameter) best = b;
    };
    const std::vector<int>& step = scanlines_->rowStep;
    for (const ColorScanline& line : scanlines_->scanlines) {
      for (const ColorRun& run : line.runs) {
        if (run.colour != ColorClass::orange) continue;
        for (int k = 0, v = run.bottom; k < run.samples; ++k, v -= step[v]) grow(line.u, v);
      }
    }
    return best;
  }

  fovea::In<ColorScanlines> scanlines_;
  fovea::In<CameraImage> image_;
  fovea::In<CameraInfo> info_;
  fovea::In<CameraMatrix> matrix_;
  fovea::In<FieldDimensions> field_;
  fovea::In<ColorTable> table_;
  fovea::In<FieldBoundary> boundary_;
  fovea::Out<BallPercept> percept_;
};

FOVEA_MODULE(BallPerceptor,
             "The ball: orange regions grown from the colour scanlines, checked against the expected size")
