#include "MapQuality.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace {

const char* band(double distance) {
  if (distance < 1.0) return "0-1";
  if (distance < 2.0) return "1-2";
  if (distance < 3.0) return "2-3";
  return "3+";
}

/// Even-odd rule.
bool insidePolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

double toSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

void MapQuality::observe(const std::vector<TrueObject>& objects, const GroundTruth& truth,
                         const std::vector<Eigen::Vector2d>& view, double now) {
  view_ = view;
  seen_.resize(objects.size());
  paths_.resize(objects.size());
  const Eigen::Vector2d eye = truth.cameraPose.translation.head<2>();
  const double eyeHeight = truth.cameraPose.translation.z();
  for (std::size_t t = 0; t < objects.size(); ++t) {
    const TrueObject& o = objects[t];
    if (o.moving) {
      std::deque<PathPoint>& path = paths_[t];
      path.push_back({now, o.position});
      while (!path.empty() && path.front().time < now - settings_.trailWindow) path.pop_front();
    }
    // The foot: the point of the circle nearest the camera, where a scanline would end on it.
    const Eigen::Vector2d toEye = eye - o.position;
    const double distance = toEye.norm();
    const Eigen::Vector2d foot = distance > o.radius ? Eigen::Vector2d(o.position + o.radius / distance * toEye) : eye;
    if (view_.size() < 3 || !insidePolygon(view_, foot)) continue;
    seen_[t].inView = now;
    occluders_.clear();
    for (const auto* list : {&truth.robots, &truth.obstacles})
      for (const GroundTruthObject& g : *list)
        if (g.name != o.name) occluders_.push_back(g);
    if (!occluded(occluders_, eye, eyeHeight, foot)) seen_[t].visible = now;
  }
}

bool MapQuality::moving(std::size_t t) const {
  const std::deque<PathPoint>& path = paths_[t];
  if (path.size() < 2) return false;
  const double now = path.back().time;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    if (now - it->time >= 1.0) return (path.back().position - it->position).norm() > settings_.movingDistance;
  }
  return (path.back().position - path.front().position).norm() > settings_.movingDistance;
}

double MapQuality::toViewEdge(const Eigen::Vector2d& p) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = view_.size() - 1; i < view_.size(); j = i++)
    nearest = std::min(nearest, toSegment(p, view_[j], view_[i]));
  return nearest;
}

bool MapQuality::onTrail(const Eigen::Vector2d& p, const std::vector<TrueObject>& objects) const {
  for (std::size_t t = 0; t < objects.size(); ++t) {
    if (!objects[t].moving || !moving(t)) continue;
    if ((p - objects[t].position).norm() <= settings_.nearRadius) continue;
    for (const PathPoint& q : paths_[t])
      if ((p - q.position).norm() <= objects[t].radius + settings_.nearRadius * 0.5) return true;
  }
  return false;
}

const char* MapQuality::falsePositiveCause(const Obstacle& o, const std::vector<TrueObject>& objects,
                                           const Matching& matching, const FieldDimensions& field,
                                           const Eigen::Vector2d& robot, double now) const {
  const Eigen::Vector2d& c = o.centroid;
  if (std::abs(c.x()) > 0.5 * field.length || std::abs(c.y()) > 0.5 * field.width) return "fieldBoundary";
  if (onTrail(c, objects)) return "trail";
  bool nearMatched = false;
  bool nearHidden = false;
  bool nearUnmatched = false;
  for (std::size_t t = 0; t < objects.size(); ++t) {
    if ((c - objects[t].position).norm() > settings_.nearRadius) continue;
    if (matching.trueTo[t] != Matching::kUnmatched) {
      nearMatched = true;
    } else if (now - seen_[t].visible > settings_.seenWindow && now - seen_[t].inView <= settings_.seenWindow) {
      nearHidden = true;
    } else {
      nearUnmatched = true;
    }
  }
  if (nearMatched) return "split";
  if (nearHidden) return "hiddenFoot";
  if (nearUnmatched) return "misplaced";
  if (view_.size() >= 3 && toViewEdge(c) <= settings_.borderMargin) return "imageBorder";
  if ((c - robot).norm() > settings_.farDistance) return "farStamp";
  return "other";
}

const char* MapQuality::missCause(std::size_t t, const std::vector<Obstacle>& reported,
                                  const std::vector<TrueObject>& objects, const Matching& matching, double now) const {
  const Eigen::Vector2d& p = objects[t].position;
  bool merged = false;
  bool misplaced = false;
  for (std::size_t r = 0; r < reported.size(); ++r) {
    if ((reported[r].centroid - p).norm() > settings_.nearRadius) continue;
    if (matching.reportedTo[r] == Matching::kUnmatched) {
      misplaced = true;
    } else {
      // Merged only if the other's region covers this one: a matched neighbour beside it is not.
      merged = merged || ((p.array() >= reported[r].min.array()).all() && (p.array() <= reported[r].max.array()).all());
    }
  }
  if (merged) return "merged";
  if (misplaced) return "misplaced";
  const bool seen = now - seen_[t].visible <= settings_.seenWindow;
  if (view_.size() >= 3 && toViewEdge(p) <= objects[t].radius + settings_.borderMargin &&
      now - seen_[t].inView <= settings_.seenWindow)
    return "imageBorder";
  if (!seen && now - seen_[t].inView <= settings_.seenWindow) return "hiddenFoot";
  if (!seen) return "notInView";
  // Out of view now, and mapped after its foot was last seen: the map let it go unwatched.
  if (seen_[t].inView < now && seen_[t].found >= seen_[t].visible) return "faded";
  return "other";
}

double MapQuality::trail(std::size_t t, const std::vector<TrueObject>& objects, const ObstacleMap& map) const {
  const std::deque<PathPoint>& path = paths_[t];
  const TrueObject& o = objects[t];
  const fovea::GridGeometry& grid = map.geometry;
  // Arc length from the current position back to each path point.
  std::vector<double> behind(path.size(), 0.0);
  for (std::size_t k = path.size() - 1; k-- > 0;)
    behind[k] = behind[k + 1] + (path[k + 1].position - path[k].position).norm();
  Eigen::Vector2d low = o.position;
  Eigen::Vector2d high = o.position;
  for (const PathPoint& q : path) {
    low = low.cwiseMin(q.position);
    high = high.cwiseMax(q.position);
  }
  const Eigen::Vector2d reach = Eigen::Vector2d::Constant(o.radius);
  const fovea::CellIndex first = grid.clamp(grid.cellOf(low - reach));
  const fovea::CellIndex last = grid.clamp(grid.cellOf(high + reach));
  const double body = o.radius + grid.cellSize();
  double longest = 0.0;
  for (int row = first.y(); row <= last.y(); ++row) {
    for (int column = first.x(); column <= last.x(); ++column) {
      const std::size_t i = grid.index(column, row);
      if (!map.known[i] || map.probability[i] <= settings_.occupied) continue;
      const Eigen::Vector2d centre = grid.centreOf({column, row});
      bool other = false;
      for (std::size_t u = 0; u < objects.size() && !other; ++u)
        other = (centre - objects[u].position).norm() <= (u == t ? body : objects[u].radius + grid.cellSize());
      if (other) continue;
      // The cell lies on the path if the body covered it; it is as far behind the body's back as
      // the body has moved on since it last covered it. The last time, not the path point nearest
      // to the cell: where the obstacle turned back, a cell it covered on the way out and again
      // on the way back was left only when it passed the second time.
      for (std::size_t k = path.size(); k-- > 0;) {
        if ((centre - path[k].position).norm() <= o.radius) {
          longest = std::max(longest, behind[k]);
          break;
        }
      }
    }
  }
  return longest;
}

void MapQuality::score(const std::vector<Obstacle>& reported, const std::vector<TrueObject>& objects,
                       const Matching& matching, const GroundTruth& truth, const FieldDimensions& field,
                       const ObstacleMap* map, double now, bool sample, MapMetrics& out) {
  const Eigen::Vector2d robot = truth.robotPose.translation();
  for (const char* name : {"0-1", "1-2", "2-3", "3+"}) out.bands[name];
  for (std::size_t r = 0; r < reported.size(); ++r) {
    const Eigen::Vector2d& c = reported[r].centroid;
    MatchCounts& b = out.bands[band((c - robot).norm())];
    ++b.reported;
    std::size_t owner = matching.reportedTo[r];
    if (owner != Matching::kUnmatched) {
      ++b.matched;
    } else {
      const char* cause = falsePositiveCause(reported[r], objects, matching, field, robot, now);
      ++out.falsePositives[cause];
      if (sample) out.errors.push_back({now, c.x(), c.y(), false, cause});
      for (std::size_t t = 0; t < objects.size(); ++t)
        if (owner == Matching::kUnmatched ||
            (c - objects[t].position).squaredNorm() < (c - objects[owner].position).squaredNorm())
          owner = t;
    }
    if (owner == Matching::kUnmatched) continue;
    MatchCounts& k = out.kinds[objects[owner].kind];
    ++k.reported;
    if (matching.reportedTo[r] != Matching::kUnmatched) ++k.matched;
  }
  for (std::size_t t = 0; t < objects.size(); ++t) {
    const bool found = matching.trueTo[t] != Matching::kUnmatched;
    MatchCounts& b = out.bands[band((objects[t].position - robot).norm())];
    MatchCounts& k = out.kinds[objects[t].kind];
    ++b.truths;
    ++k.truths;
    if (found) {
      ++b.found;
      ++k.found;
      seen_[t].found = now;
      continue;
    }
    const char* cause = missCause(t, reported, objects, matching, now);
    ++out.misses[cause];
    if (sample) out.errors.push_back({now, objects[t].position.x(), objects[t].position.y(), true, cause});
  }
  for (auto& [name, counts] : out.bands.entries) counts.finish();
  for (auto& [name, counts] : out.kinds.entries) counts.finish();

  if (!map || map->probability.size() != map->geometry.cellCount()) return;
  for (std::size_t t = 0; t < objects.size(); ++t) {
    if (!objects[t].moving || !moving(t)) continue;
    const double length = trail(t, objects, *map);
    ++out.trail.samples;
    trailSum_ += length;
    out.trail.max = std::max(out.trail.max, length);
    out.trail.mean = trailSum_ / static_cast<double>(out.trail.samples);
  }
}
