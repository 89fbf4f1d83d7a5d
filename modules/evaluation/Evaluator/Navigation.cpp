#include "Navigation.h"

#include <algorithm>
#include <cmath>

#include "fovea/math/GridPath.h"

namespace {

/// Parameter t in [0, 1] where the segment a + t (b - a) first comes within `reach` of `centre`;
/// negative if it never does.
double firstWithin(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& centre, double reach) {
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d f = a - centre;
  const double c = f.squaredNorm() - reach * reach;
  if (c <= 0.0) return 0.0;
  const double aa = d.squaredNorm();
  if (aa <= 0.0) return -1.0;
  const double bb = 2.0 * f.dot(d);
  const double discriminant = bb * bb - 4.0 * aa * c;
  if (discriminant < 0.0) return -1.0;
  const double t = (-bb - std::sqrt(discriminant)) / (2.0 * aa);
  return t >= 0.0 && t <= 1.0 ? t : -1.0;
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

}  // namespace

double Navigation::shortestPath(const std::vector<TrueObject>& objects, const Eigen::Vector2d& start,
                                const Eigen::Vector2d& ball, double reach, double robotRadius,
                                const fovea::GridGeometry& carpet) {
  if ((start - ball).norm() <= reach) return 0.0;
  fovea::CostGrid grid;
  grid.geometry = carpet;
  grid.cost.assign(carpet.cellCount(), 1.0f);
  // A cell is blocked where the robot's centre would put its cylinder into an object's.
  for (const TrueObject& o : objects) {
    const double r = o.radius + robotRadius;
    const Eigen::Vector2d extent = Eigen::Vector2d::Constant(r);
    const fovea::CellIndex low = carpet.clamp(carpet.cellOf(o.position - extent));
    const fovea::CellIndex high = carpet.clamp(carpet.cellOf(o.position + extent));
    for (int row = low.y(); row <= high.y(); ++row) {
      for (int column = low.x(); column <= high.x(); ++column) {
        if ((carpet.centreOf({column, row}) - o.position).norm() < r)
          grid.cost[carpet.index(column, row)] = fovea::CostGrid::kBlocked;
      }
    }
  }
  fovea::CellIndex from = carpet.clamp(carpet.cellOf(start));
  fovea::CellIndex to = carpet.clamp(carpet.cellOf(ball));
  // A robot starting in contact leaves the contact first; a ball beside an obstacle is reached
  // from the nearest free cell (both within a robot's reach of the cell itself).
  if (!fovea::nearestPassableCell(grid, from, 2.0 * robotRadius + carpet.cellSize(), from)) return -1.0;
  if (!fovea::nearestPassableCell(grid, to, reach, to)) return -1.0;
  const fovea::GridPathResult result = fovea::findGridPath(grid, from, to, fovea::GridSearch::thetaStar);
  if (!result.found) return -1.0;
  std::vector<Eigen::Vector2d> points = {start};
  for (std::size_t k = 1; k + 1 < result.waypoints.size(); ++k) points.push_back(carpet.centreOf(result.waypoints[k]));
  points.push_back(ball);
  double length = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double t = firstWithin(points[k - 1], points[k], ball, reach);
    const double segment = (points[k] - points[k - 1]).norm();
    if (t >= 0.0) return length + t * segment;
    length += segment;
  }
  return length;
}

void Navigation::observe(const std::vector<TrueObject>& objects, const GroundTruth& truth, double robotRadius,
                         double now, const fovea::GridGeometry& carpet, const NavigationSettings& settings,
                         NavigationMetrics& out, const Path* path) {
  const Eigen::Vector2d position = truth.robotPose.translation();
  const double reach = robotRadius + truth.ballRadius + settings.ballReach;
  if (!started_) {
    started_ = true;
    startTime_ = now;
    previousTime_ = now;
    previousPosition_ = position;
    out.shortestPath = shortestPath(objects, position, truth.ballPosition, reach, robotRadius, carpet);
  }
  inContact_.resize(objects.size(), 0);
  bool any = false;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const bool contact = (objects[k].position - position).norm() < objects[k].radius + robotRadius;
    if (contact && !inContact_[k]) {
      ++out.collisions;
      classify(objects[k], k, position, now, path, out);
    }
    inContact_[k] = contact ? 1 : 0;
    any = any || contact;
  }
  previousObjects_.resize(objects.size());
  for (std::size_t k = 0; k < objects.size(); ++k) previousObjects_[k] = objects[k].position;
  if (any) out.collisionSeconds += now - previousTime_;
  if (!out.ballReached) {
    out.pathLength += (position - previousPosition_).norm();
    if ((position - truth.ballPosition).norm() <= reach) {
      out.ballReached = true;
      out.timeToBall = now - startTime_;
      out.pathLengthRatio = out.shortestPath > 0.0 ? out.pathLength / out.shortestPath : 0.0;
    }
  }
  previousTime_ = now;
  previousPosition_ = position;
}

void Navigation::classify(const TrueObject& object, std::size_t index, const Eigen::Vector2d& position, double now,
                          const Path* path, NavigationMetrics& out) const {
  const double dt = now - previousTime_;
  const Eigen::Vector2d towards = object.position - position;
  if (dt <= 0.0 || towards.norm() <= 0.0) return;
  const Eigen::Vector2d n = towards.normalized();
  const double robotClosing = (position - previousPosition_).dot(n) / dt;
  const double objectClosing =
      object.moving && index < previousObjects_.size() ? -(object.position - previousObjects_[index]).dot(n) / dt : 0.0;
  if (objectClosing > robotClosing) {
    ++out.collisionsWalkedInto;
    return;
  }
  if (path == nullptr || !path->valid || path->waypoints.size() < 2) return;
  const Eigen::Vector2d heading = path->waypoints[1] - path->waypoints[0];
  if (heading.dot(n) > 0.0) ++out.collisionsPathInto;
}

void Navigation::scorePath(const Path& path, const GroundTruth& truth, const fovea::GridGeometry& coverage,
                           const std::vector<double>& lastSeen, double now, const NavigationSettings& settings,
                           NavigationMetrics& out) {
  if (!path.valid || path.waypoints.empty()) return;
  marked_.resize(coverage.cellCount(), 0);
  corridor_.clear();
  const Eigen::Vector2d robot = truth.robotPose.translation();
  auto addSegment = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d extent = Eigen::Vector2d::Constant(settings.corridorWidth);
    const fovea::CellIndex low = coverage.clamp(coverage.cellOf(a.cwiseMin(b) - extent));
    const fovea::CellIndex high = coverage.clamp(coverage.cellOf(a.cwiseMax(b) + extent));
    for (int row = low.y(); row <= high.y(); ++row) {
      for (int column = low.x(); column <= high.x(); ++column) {
        const std::size_t i = coverage.index(column, row);
        const Eigen::Vector2d c = coverage.centreOf({column, row});
        if (marked_[i] || distanceToSegment(c, a, b) > settings.corridorWidth ||
            (c - robot).norm() < settings.corridorNear)
          continue;
        marked_[i] = 1;
        corridor_.push_back(i);
      }
    }
  };
  const std::vector<Eigen::Vector2d>& w = path.waypoints;
  double left = settings.corridorAhead;
  if (w.size() == 1) addSegment(w[0], w[0]);
  for (std::size_t k = 1; k < w.size() && left > 0.0; ++k) {
    const double length = (w[k] - w[k - 1]).norm();
    const Eigen::Vector2d end = length > left ? Eigen::Vector2d(w[k - 1] + (w[k] - w[k - 1]) * (left / length)) : w[k];
    addSegment(w[k - 1], end);
    left -= length;
  }
  std::uint64_t seen = 0;
  for (const std::size_t i : corridor_) {
    marked_[i] = 0;
    if (now - lastSeen[i] <= settings.window) ++seen;
  }
  if (corridor_.empty()) return;
  ++pathCycles_;
  pathShareSum_ += percent(seen, corridor_.size());
  out.pathObserved = pathShareSum_ / static_cast<double>(pathCycles_);
  out.pathCycles = pathCycles_;
}
