#include "PathFront.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fovea/math/CameraModel.h"
#include "fovea/math/Pose3.h"
#include "fovea/math/Rotation.h"

void PathFront::add(EntropyMap& out, const RobotPose& pose, double robotRadius, const Path* path,
                    const CameraMatrix* matrix, const CameraInfo* info, const EntropyMapProviderParameters& params) {
  const double now = out.time;
  const fovea::GridGeometry& g = out.geometry;
  if (!(params.pathGain > 0.0) || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
    return;
  if (lastInView_.size() != g.cellCount() || !(lastGeometry_ == g)) {
    lastInView_.assign(g.cellCount(), -std::numeric_limits<float>::infinity());
    marked_.assign(g.cellCount(), 0);
    lastGeometry_ = g;
  }
  const fovea::Pose2 robot(pose.x, pose.y, pose.theta);
  const double reach = params.pathLength + params.pathCorridor;
  const Eigen::Vector2d corner = Eigen::Vector2d::Constant(reach);
  const fovea::CellIndex low = g.clamp(g.cellOf(robot.translation() - corner));
  const fovea::CellIndex high = g.clamp(g.cellOf(robot.translation() + corner));
  // Footprints are recorded whether or not there is a path now, so that a path planned later
  // knows which of its cells were seen.
  if (matrix && info) recordFootprint(robot, low, high, static_cast<float>(now), reach, *matrix, *info);
  if (!path || !path->valid || path->waypoints.size() < 2) return;

  ++call_;
  const double scale = params.pathGain / params.pathWindow;
  const double corridor2 = params.pathCorridor * params.pathCorridor;
  const double under2 = robotRadius * robotRadius;
  double left = params.pathLength;
  for (std::size_t k = 1; k < path->waypoints.size() && left > 0.0; ++k) {
    const Eigen::Vector2d a = path->waypoints[k - 1];
    Eigen::Vector2d b = path->waypoints[k];
    const double length = (b - a).norm();
    if (!a.allFinite() || !b.allFinite()) return;
    if (length > left) b = a + (b - a) * (left / length);
    left -= length;
    const Eigen::Vector2d d = b - a;
    const double d2 = d.squaredNorm();
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(params.pathCorridor);
    const fovea::CellIndex from = g.clamp(g.cellOf(a.cwiseMin(b) - margin));
    const fovea::CellIndex to = g.clamp(g.cellOf(a.cwiseMax(b) + margin));
    for (int row = from.y(); row <= to.y(); ++row) {
      for (int column = from.x(); column <= to.x(); ++column) {
        const Eigen::Vector2d c = g.centreOf({column, row});
        const double t = d2 > 0.0 ? std::clamp((c - a).dot(d) / d2, 0.0, 1.0) : 0.0;
        if ((a + t * d - c).squaredNorm() > corridor2) continue;
        if ((c - robot.translation()).squaredNorm() < under2) continue;
        const std::size_t i = g.index(column, row);
        if (marked_[i] == call_) continue;
        marked_[i] = call_;
        const double age = now - static_cast<double>(lastInView_[i]);
        out.entropy[i] += static_cast<float>(std::min(params.pathGain, scale * age));
      }
    }
  }
}

void PathFront::recordFootprint(const fovea::Pose2& robot, const fovea::CellIndex& low, const fovea::CellIndex& high,
                                float now, double reach, const CameraMatrix& matrix, const CameraInfo& info) {
  if (!matrix.valid || info.width <= 0 || info.height <= 0 || !(info.horizontalFov > 0.0)) return;
  const fovea::CameraModel camera(info.width, info.height, info.horizontalFov);
  const fovea::Pose3 robotInField(fovea::rotationZ(robot.theta), Eigen::Vector3d(robot.x, robot.y, 0.0));
  const auto polygon = camera.fieldOfViewPolygon(robotInField * matrix.cameraInRobot, reach, 4);
  fovea::fillPolygon(lastGeometry_, polygon, low, high, spans_);
  for (const fovea::CellSpan& span : spans_)
    for (int column = span.first; column <= span.last; ++column)
      lastInView_[lastGeometry_.index(column, span.row)] = now;
}
