// Chooses the gaze point by the field-of-view entropy (FOVE, paper equation (7); docs/gaze.md).
//
// For each candidate of GazeCandidates (and the current target): the head angles that put the
// candidate on the optical axis (fovea/math/HeadKinematics: the inverse chain, limited to the joint range, torso
// upright), the camera's ground footprint for those angles (CameraModel::fieldOfViewPolygon,
// clipped at maxViewDistance), the Gaussian of a uniform distribution over that polygon (exact
// area moments: mean and covariance of the polygon), and
//   FOVE = sum over cells with Delta < 1 of (1 - Delta) * H(c) / n,
// Delta the Mahalanobis distance of the cell centre and n the number of those cells. Cells outside
// one sigma are left out of both sum and n: in equation (7) their weight 1 - Delta would be
// negative, which would punish information near the image border instead of just discounting it.
// Cells of the ellipse beyond the map count with H = 0 (there is nothing to learn off the carpet).
//
// maxViewDistance is 2.5 m, not the vision's range: the Gaussian of a footprint clipped at 5 m
// has its mean 2.5-3 m away and leaves the cells within 1 m of the robot, where it walks next,
// outside one sigma, so no gaze point ever scored the robot's front (front observed on the former
// Table II scenario: 85-95 % at 5 m whatever the front's gain, 98.6 % at 2.5 m; docs/gaze.md).
// Beyond 2.5 m a 5 cm cell is also under 2.5 image rows tall, so what is learnt there per look is
// little.
//
// Hysteresis: the current target (kept in the field frame, so it stays put while the robot walks)
// is re-scored every cycle; another candidate replaces it only after minHoldTime and only if its
// FOVE beats the target's by switchMargin (relative). After maxHoldTime (0: never) the target is given up for
// the best candidate farther than the list's suppression distance, so a region that never becomes
// known (a ball estimate where no ball is, a hidden area) cannot hold the gaze forever.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/HeadKinematics.h"
#include "fovea/math/Pose2.h"
#include "fovea/math/Pose3.h"
#include "fovea/math/Rotation.h"
#include "representations/behavior/EntropyMap.h"
#include "representations/behavior/GazeCandidates.h"
#include "representations/behavior/HeadMotionRequest.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/RobotDescription.h"

struct ActiveGazeControlParameters {
  double maxViewDistance = 2.5;  ///< m
  int samplesPerEdge = 4;
  double minHoldTime = 0.3;  ///< s
  double maxHoldTime = 1.0;  ///< s
  double switchMargin = 0.2;
  double releaseDistance = 0.6;  ///< m
};

class ActiveGazeControl : public fovea::Module<ActiveGazeControlParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&ActiveGazeControl::candidates_)
        .require(&ActiveGazeControl::entropy_)
        .require(&ActiveGazeControl::pose_)
        .require(&ActiveGazeControl::robot_);
    d.require(&ActiveGazeControl::camera_).require(&ActiveGazeControl::frame_);
    d.provide(&ActiveGazeControl::request_);
    d.parameter("maxViewDistance", &Params::maxViewDistance, "distance at which the camera footprint is clipped")
        .withUnit("m")
        .range(0.5, 50.0);
    d.parameter("samplesPerEdge", &Params::samplesPerEdge, "points per image edge of the footprint polygon")
        .range(1, 64);
    d.parameter("minHoldTime", &Params::minHoldTime, "least time a gaze target is kept").withUnit("s").range(0.0, 10.0);
    d.parameter("maxHoldTime", &Params::maxHoldTime,
                "time after which a target is given up for another region (0: never)")
        .withUnit("s")
        .range(0.0, 100.0);
    d.parameter("switchMargin", &Params::switchMargin, "relative FOVE gain a candidate needs to replace the target")
        .range(0.0, 10.0);
    d.parameter("releaseDistance", &Params::releaseDistance, "least distance of the next target when one is given up")
        .withUnit("m")
        .range(0.0, 10.0);
  }

  void update() override {
    const double now = frame_->time;
    const RobotPose& pose = *pose_;
    const fovea::Pose2 robot(pose.x, pose.y, pose.theta);
    const auto& candidates = candidates_->candidates;
    const CameraInfo& info = *camera_;
    const fovea::CameraModel camera(info.width, info.height, info.horizontalFov);

    std::optional<Eigen::Vector2d> best;
    double bestFove = -1.0;
    const bool release = params.maxHoldTime > 0.0 && hasTarget_ && now - chosenAt_ >= params.maxHoldTime;
    for (const GazeCandidate& c : candidates) {
      if (release && (c.position - target_).norm() < params.releaseDistance) continue;
      const double f = fove(camera, robot, c.position);
      if (f > bestFove) {
        bestFove = f;
        best = c.position;
      }
    }
    if (best) {
      if (!hasTarget_ || release) {
        choose(*best, now);
      } else if (now - chosenAt_ >= params.minHoldTime) {
        const double current = fove(camera, robot, target_);
        if (bestFove > current * (1.0 + params.switchMargin)) choose(*best, now);
      }
    }

    HeadMotionRequest& out = *request_;
    if (!hasTarget_ || !std::isfinite(robot.x) || !std::isfinite(robot.y) || !std::isfinite(robot.theta)) {
      out.mode = HeadMotionRequest::Mode::panTilt;
      out.pan = 0.0;
      out.tilt = 0.4;
    } else {
      out.mode = HeadMotionRequest::Mode::gazePoint;
      out.gazePoint = robot.inverse() * target_;
    }
    out.maxSpeed = 0.0;
  }

 private:
  fovea::In<GazeCandidates> candidates_;
  fovea::In<EntropyMap> entropy_;
  fovea::In<RobotPose> pose_;
  fovea::In<RobotDescription> robot_;
  fovea::In<CameraInfo> camera_;
  fovea::In<FrameInfo> frame_;
  fovea::Out<HeadMotionRequest> request_;

  void choose(const Eigen::Vector2d& target, double now) {
    target_ = target;
    chosenAt_ = now;
    hasTarget_ = true;
  }

  double fove(const fovea::CameraModel& camera, const fovea::Pose2& robot, const Eigen::Vector2d& gaze) const {
    const RobotDescription::Head& head = robot_->head;
    const Eigen::Vector2d relative = robot.inverse() * gaze;
    const fovea::HeadAngles angles =
        head.clamp(fovea::lookAt(head.chain(), Eigen::Vector3d(relative.x(), relative.y(), 0.0)));
    const fovea::Pose3 robotInField(fovea::rotationZ(robot.theta), Eigen::Vector3d(robot.x, robot.y, 0.0));
    const fovea::Pose3 cameraInField =
        robotInField * fovea::cameraInRobot(head.chain(), 0.0, 0.0, angles.pan, angles.tilt);
    const auto polygon = camera.fieldOfViewPolygon(cameraInField, params.maxViewDistance, params.samplesPerEdge);
    if (polygon.size() < 3) return 0.0;

    // Area moments of the polygon (shoelace sums), relative to its first vertex for precision.
    const Eigen::Vector2d o = polygon.front();
    double area = 0.0;
    Eigen::Vector2d first = Eigen::Vector2d::Zero();
    double xx = 0.0, xy = 0.0, yy = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d a = polygon[i] - o;
      const Eigen::Vector2d b = polygon[(i + 1) % polygon.size()] - o;
      const double cross = a.x() * b.y() - b.x() * a.y();
      area += cross;
      first += cross * (a + b);
      xx += cross * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x());
      yy += cross * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y());
      xy += cross * (2.0 * a.x() * a.y() + a.x() * b.y() + b.x() * a.y() + 2.0 * b.x() * b.y());
    }
    area *= 0.5;
    if (std::abs(area) < 1e-9) return 0.0;
    const Eigen::Vector2d centroid = first / (6.0 * area);
    Eigen::Matrix2d covariance;
    covariance << xx / (12.0 * area), xy / (24.0 * area), xy / (24.0 * area), yy / (12.0 * area);
    covariance -= centroid * centroid.transpose();
    const Eigen::Vector2d mean = centroid + o;
    const double det = covariance.determinant();
    if (!(det > 1e-12) || !(covariance(0, 0) > 0.0)) return 0.0;
    const Eigen::Matrix2d information = covariance.inverse();

    const EntropyMap& map = *entropy_;
    const fovea::GridGeometry& grid = map.geometry;
    if (grid.cellCount() == 0) return 0.0;
    const double cell = grid.cellSize();
    const double halfX = std::sqrt(covariance(0, 0));
    const double halfY = std::sqrt(covariance(1, 1));
    // Cell index bounds of the one-sigma ellipse's bounding box, unclamped: cells beyond the map count with H = 0.
    const int c0 = static_cast<int>(std::floor((mean.x() - halfX - grid.origin().x()) / cell));
    const int c1 = static_cast<int>(std::floor((mean.x() + halfX - grid.origin().x()) / cell));
    const int r0 = static_cast<int>(std::floor((mean.y() - halfY - grid.origin().y()) / cell));
    const int r1 = static_cast<int>(std::floor((mean.y() + halfY - grid.origin().y()) / cell));
    double sum = 0.0;
    std::size_t n = 0;
    const double a = information(0, 0), b = information(0, 1), d = information(1, 1);
    for (int row = r0; row <= r1; ++row) {
      const double dy = grid.origin().y() + (row + 0.5) * cell - mean.y();
      const bool rowInside = row >= 0 && row < grid.rows();
      for (int column = c0; column <= c1; ++column) {
        const double dx = grid.origin().x() + (column + 0.5) * cell - mean.x();
        const double m2 = a * dx * dx + 2.0 * b * dx * dy + d * dy * dy;
        if (m2 >= 1.0) continue;
        ++n;
        if (rowInside && column >= 0 && column < grid.columns()) {
          sum += (1.0 - std::sqrt(m2)) * map.entropy[grid.index(column, row)];
        }
      }
    }
    return n > 0 ? sum / static_cast<double>(n) : 0.0;
  }

  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
  double chosenAt_ = 0.0;
  bool hasTarget_ = false;
};

FOVEA_MODULE(
    ActiveGazeControl,
    "Gaze point with the highest field-of-view entropy (equation 7) among the gaze candidates, with hysteresis")
