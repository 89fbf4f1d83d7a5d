// Obstacle points from the colour scanlines (paper section V-B, Fig. 3 (b)).
//
// A scanline that stopped on black ends on an obstacle: its end is the foot, the lowest black
// pixel found by walking pixel by pixel up from the last free sample (a column that meets the
// obstacle's steep side instead of its foot ends free at its last carpet sample). Every other
// scanline ends free at its last free sample: the carpet's end, a goal post's or pole's foot (the
// space behind it is hidden, and static obstacles have their own map) or the horizon. Only
// scanlines that start on the ground (a free first sample) are reported, except coarsest ones that
// start at the image bottom already on black: an obstacle at the robot's feet. Both ends are
// projected onto the ground, the end with the covariance of the camera's angular uncertainty.
//
// A scanline on black from the bottom row up does not show the foot: it is below the image,
// anywhere on the line of sight's ground trace between the bottom row's ground point and the
// robot's own body (RobotDescription's body radius: nothing else stands there). The percept says
// so (footBelowImage, groundNear .. groundEnd) instead of putting the foot at the bottom row, the
// far end of that interval: a walker 0.3 m away would be mapped about 0.25 m too far along the line of
// sight (docs/navigation.md "Feet below the image").

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fovea/Module.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/GroundProjection.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/ColorTable.h"
#include "representations/perception/FieldBoundary.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/RobotDescription.h"

class ObstaclePerceptor : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&ObstaclePerceptor::scanlines_).require(&ObstaclePerceptor::image_).require(&ObstaclePerceptor::info_);
    d.require(&ObstaclePerceptor::matrix_).require(&ObstaclePerceptor::table_).require(&ObstaclePerceptor::boundary_);
    d.require(&ObstaclePerceptor::robot_);
    d.provide(&ObstaclePerceptor::percept_);
  }

  void update() override {
    ObstaclePercept& out = *percept_;
    out.time = image_->timestamp;
    out.scanlines.clear();
    if (!scanlines_->plausible) return;
    const fovea::CameraModel camera(info_->width, info_->height, info_->horizontalFov);
    const fovea::Pose3& pose = matrix_->cameraInRobot;
    for (const ColorScanline& line : scanlines_->scanlines) {
      int firstFree = -1;
      int lastFree = -1;
      for (const ColorRun& run : line.runs) {
        if (!isFree(run.colour)) continue;
        if (firstFree < 0) firstFree = run.bottom;
        lastFree = run.top;
      }
      bool obstacle = false;
      int footRow = -1;
      if (line.end == ColorScanline::End::obstacle) {
        footRow = lowestObjectRow(*table_, image_->image, line.u, lastFree, line.objectBottom,
                                  [](ColorClass k) { return k == ColorClass::black; });
        // A column that meets the obstacle's side rather than its foot (the silhouette is steep
        // there) sees black further down in its neighbours: the scan then ends free at the last
        // carpet sample, which is truthful, instead of a foot far behind.
        obstacle = !blackBelow(camera, line.u, footRow);
        // A foot above the field boundary stands beyond the carpet (people, furniture, a bag at
        // the carpet's edge): not an obstacle on the field; the scan ends free at the carpet.
        if (obstacle && boundary_->valid && !boundary_->onField(uc(line), footRow + 1.0, kBoundaryMargin))
          obstacle = false;
      }
      const double uc = line.u + 0.5;
      ObstacleScanline s;
      if (firstFree >= 0) {
        s.imageStart = {uc, firstFree + 0.5};
        s.imageEnd = obstacle ? Eigen::Vector2d(uc, footRow + 1.0) : Eigen::Vector2d(uc, lastFree + 0.5);
      } else if (obstacle && line.bottom == camera.height() - 1 && line.objectBottom == line.bottom) {
        s.imageStart = s.imageEnd = {uc, double(camera.height())};
      } else {
        continue;
      }
      s.endsOnObstacle = obstacle;
      s.footBelowImage = firstFree < 0;
      const auto start = fovea::imageToGround(camera, pose, s.imageStart);
      const auto end = fovea::imageToGround(camera, pose, s.imageEnd);
      if (!start || !end) continue;
      s.groundStart = *start;
      s.groundEnd = *end;
      s.groundNear = s.footBelowImage ? leavingBody(pose.translation.head<2>(), *end) : *end;
      s.endCovariance = fovea::groundPointCovariance(pose, *end, matrix_->sigmaTilt, matrix_->sigmaPan);
      out.scanlines.push_back(s);
    }
  }

 private:
  /// Where the ground segment from the camera's foot point `from` to `to` (robot frame) leaves the
  /// robot's body cylinder: the nearest ground another obstacle's foot can lie at along it.
  Eigen::Vector2d leavingBody(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
    const double radius = robot_->body.radius;
    const Eigen::Vector2d d = to - from;
    const double a = d.squaredNorm();
    const double b = from.dot(d);
    const double c = from.squaredNorm() - radius * radius;
    if (c >= 0.0 || a <= 0.0) return from;               // the camera's foot outside the body
    if (to.squaredNorm() <= radius * radius) return to;  // the whole trace inside it
    return from + ((-b + std::sqrt(b * b - a * c)) / a) * d;
  }

  bool blackBelow(const fovea::CameraModel& camera, int u, int footRow) const {
    const int v = footRow + kSideProbeRows;
    if (v >= camera.height()) return false;
    const int first = std::max(0, u - kSideProbeColumns);
    const int last = std::min(camera.width() - 1, u + kSideProbeColumns);
    for (int column = first; column <= last; ++column)
      if (table_->at(image_->image, column, v) == ColorClass::black) return true;
    return false;
  }
  // A foot edge steeper than 5 rows per 16 columns is a side. A cylinder's foot arc is that steep
  // only at its outermost ends; an obstacle's side is, and under the camera's roll it slants
  // into a column from beside it. The probe reaches past the band in which a turning head's motion
  // blur mixes the side with the ground (a few to 15 px): blurred floor beside a robot above the
  // carpet's end is dark enough to pass for black, and a probe inside that band sees only the
  // blend, not the body.
  static constexpr int kSideProbeColumns = 16;  // px
  static constexpr int kSideProbeRows = 5;      // px
  // px a foot may lie above the field boundary and still count. The boundary is a hull over
  // spots on the carpet, so it lies at or above the carpet's own pixels; a person 0.3 m beyond
  // the edge at 5 m stands only 3 px above it. Fitted (docs/experiments.md): 4 px left 214 of
  // 236 obstacle ends beyond the carpet in fovea-vision-report --posts (hall, seed 1), 1 px 2.
  static constexpr double kBoundaryMargin = 1.0;
  static double uc(const ColorScanline& line) { return line.u + 0.5; }

  fovea::In<ColorScanlines> scanlines_;
  fovea::In<CameraImage> image_;
  fovea::In<CameraInfo> info_;
  fovea::In<CameraMatrix> matrix_;
  fovea::In<ColorTable> table_;
  fovea::In<FieldBoundary> boundary_;
  fovea::In<RobotDescription> robot_;
  fovea::Out<ObstaclePercept> percept_;
};

FOVEA_MODULE(ObstaclePerceptor, "Obstacle points: where the colour scanlines leave the ground, projected onto it")
