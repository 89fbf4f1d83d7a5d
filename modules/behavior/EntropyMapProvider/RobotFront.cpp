#include "RobotFront.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fovea/math/CameraModel.h"
#include "fovea/math/Pose3.h"
#include "fovea/math/Rotation.h"

void RobotFront::add(EntropyMap& out, const RobotPose& pose, const WalkRequest* walk, const CameraMatrix* matrix,
                     const CameraInfo* info, const EntropyMapProviderParameters& params) {
  const double now = out.time;
  const fovea::GridGeometry& g = out.geometry;
  if (!(params.frontGain > 0.0) || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
    return;
  if (lastInView_.size() != g.cellCount() || !(lastGeometry_ == g)) {
    lastInView_.assign(g.cellCount(), -std::numeric_limits<float>::infinity());
    lastGeometry_ = g;
  }
  const fovea::Pose2 robot(pose.x, pose.y, pose.theta);
  const Eigen::Vector2d reach = Eigen::Vector2d::Constant(params.frontMaxDistance + params.frontMargin);
  const fovea::CellIndex low = g.clamp(g.cellOf(robot.translation() - reach));
  const fovea::CellIndex high = g.clamp(g.cellOf(robot.translation() + reach));
  if (matrix && info) recordFootprint(robot, low, high, static_cast<float>(now), *matrix, *info, params);

  // While the robot turns, the front it will have within frontLookahead counts as front too.
  double turn = 0.0;
  if (walk && walk->mode == WalkRequest::Mode::velocity && std::isfinite(walk->vtheta)) {
    turn = walk->vtheta * params.frontLookahead;
  }
  // The sector from bearing `right` to `left` (at most 180 deg wide) in the field frame: a point
  // lies inside if it is left of the right edge and right of the left edge (two cross products).
  const double half = std::min(params.frontBearing, std::numbers::pi / 2.0);
  turn = std::clamp(turn, -(std::numbers::pi - 2.0 * half), std::numbers::pi - 2.0 * half);
  const double right = pose.theta - half + std::min(0.0, turn);
  const double left = pose.theta + half + std::max(0.0, turn);
  const Eigen::Vector2d r(std::cos(right), std::sin(right));
  const Eigen::Vector2d l(std::cos(left), std::sin(left));
  const double near2 = params.frontMinDistance * params.frontMinDistance;
  const double far2 = params.frontMaxDistance * params.frontMaxDistance;
  const Eigen::Vector2d frontReach = Eigen::Vector2d::Constant(params.frontMaxDistance);
  const fovea::CellIndex frontLow = g.clamp(g.cellOf(robot.translation() - frontReach));
  const fovea::CellIndex frontHigh = g.clamp(g.cellOf(robot.translation() + frontReach));
  const double scale = params.frontGain / params.frontWindow;
  for (int row = frontLow.y(); row <= frontHigh.y(); ++row) {
    for (int column = frontLow.x(); column <= frontHigh.x(); ++column) {
      const Eigen::Vector2d d = g.centreOf({column, row}) - robot.translation();
      const double distance2 = d.squaredNorm();
      if (distance2 < near2 || distance2 > far2) continue;
      if (r.x() * d.y() - r.y() * d.x() < 0.0 || d.x() * l.y() - d.y() * l.x() < 0.0) continue;
      const std::size_t i = g.index(column, row);
      const double age = now - static_cast<double>(lastInView_[i]);
      out.entropy[i] += static_cast<float>(std::min(params.frontGain, scale * age));
    }
  }
}

void RobotFront::recordFootprint(const fovea::Pose2& robot, const fovea::CellIndex& low, const fovea::CellIndex& high,
                                 float now, const CameraMatrix& matrix, const CameraInfo& info,
                                 const EntropyMapProviderParameters& params) {
  if (!matrix.valid || info.width <= 0 || info.height <= 0 || !(info.horizontalFov > 0.0)) return;
  const fovea::CameraModel camera(info.width, info.height, info.horizontalFov);
  const fovea::Pose3 robotInField(fovea::rotationZ(robot.theta), Eigen::Vector3d(robot.x, robot.y, 0.0));
  const auto polygon =
      camera.fieldOfViewPolygon(robotInField * matrix.cameraInRobot, params.frontMaxDistance + params.frontMargin, 4);
  fovea::fillPolygon(lastGeometry_, polygon, low, high, spans_);
  for (const fovea::CellSpan& span : spans_)
    for (int column = span.first; column <= span.last; ++column)
      lastInView_[lastGeometry_.index(column, span.row)] = now;
}
