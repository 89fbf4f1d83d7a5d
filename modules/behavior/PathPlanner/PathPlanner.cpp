// Plans the robot's way to its NavigationTarget on the fused ObstacleMap, every cycle.
//
// The map is a choice of the pipeline: `maps` names the ObstacleMap representations to plan on
// (the fused grid by default; SectorObstacleMapper's "SectorObstacleMap" or, in an experiment,
// GroundTruthObstacleMapper's "TrueObstacleMap"); several are combined cell by cell, the most
// occupied known value winning, as ObstacleMapFusion combines layers.
//
// The map becomes a cost grid: a cell whose occupancy exceeds occupiedThreshold is an obstacle,
// and every cell closer than the robot's radius plus `clearance` to an obstacle is blocked (the
// robot's centre may not enter it: that is the inflation by the robot's radius). Beyond that, a
// band `proximityWidth` wide costs up to 1 + proximityCost, falling linearly, so paths keep a
// margin where there is room; an unknown cell costs 1 + unknownCost, a free one 1. The search
// (fovea::findGridPath, A* with line-of-sight shortcuts by default, Theta* as the alternative) is
// bounded by maxExpansions, a deterministic stand-in for a time budget: the benchmark
// (tools/bench/PathPlannerBench.cpp) gives the time per expansion. A cycle that runs out of
// budget keeps the last path if every segment of it is still passable, else it takes the partial
// path towards the expanded cell nearest the target; the next cycles go on from nearer.
//
// The map has no velocities; ObstacleTracker's TrackedObstacles has. A track moving faster than
// `movingSpeed` is predicted along its velocity for `predictionHorizon` seconds, and each predicted
// position the robot could reach by then (at its fastest walk, RobotDescription) counts as an
// obstacle of the track's radius: the planner keeps out of the lane a walker is about to take, as
// far ahead as the two could meet, and no further (docs/navigation.md "Moving obstacles"). A
// moving track is a robot: it is predicted at least as wide as this robot's own body, because the
// map often shows a walker as a fragment of a few cells (its front not yet mapped, its back fading).
// A robot whose own position lies in a walker's predicted lane yields: it steps out of it to the
// nearest passable cell that is not further along the walker's way (the lane ends at the
// horizon, the walker does not), rather than standing in it.
//
// A standing track the map has stopped listing (held by ObstacleTracker near the robot, where
// the camera does not see it) is planned round as an obstacle where it stood.
//
// A start inside the inflated zone (the robot already too close to an obstacle) starts from the
// nearest passable cell off every walker's way; a target inside it, or one no path reaches, is replaced by the
// reachable cell nearest to it, and the Path says so (targetReachable = false).

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/GridPath.h"
#include "representations/behavior/NavigationTarget.h"
#include "representations/behavior/Path.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TrackedObstacles.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/RobotDescription.h"

struct PathPlannerParameters {
  std::string algorithm = "aStar";
  std::vector<std::string> maps = {"ObstacleMap"};
  double occupiedThreshold = 0.7;  ///< assumption: well above the 0.5 of an unknown cell
  double clearance = 0.05;         ///< m, assumption: walking sway and pose error
  double proximityWidth = 0.2;     ///< m, assumption
  double proximityCost = 2.0;      ///< assumption
  double unknownCost = 0.5;        ///< assumption: half again as costly as known free space
  /// Fitted to the benchmark (tools/bench/PathPlannerBench.cpp): about 2 ms of CPU on the
  /// machine the figures in docs/navigation.md were taken on; a search across a 9 x 6 m field
  /// with unknown cells takes about 15000.
  int maxExpansions = 16000;
  /// s, assumption: about the time the robot needs to step its own width plus a robot's out of a
  /// lane sideways (0.3 m at 0.1 m/s), so that the lane's end is no nearer than its side.
  double predictionHorizon = 3.0;
  double movingSpeed = 0.05;  ///< m/s, assumption: above a standing robot's centroid jitter
};

class PathPlanner : public fovea::Module<PathPlannerParameters> {
  /// m: how far round a blocked target the free cell to aim at is looked for (a robot's
  /// footprint inflated by another's is well inside it).
  static constexpr double kAimSearchRadius = 1.0;
  /// m: the largest radius a track is predicted with (a region smeared along a walker's way is
  /// longer than the robot; its predicted positions cover the length).
  static constexpr double kMaxTrackRadius = 0.2;

 public:
  static void declare(fovea::Declaration& d) {
    d.requireEach(&PathPlanner::maps_, "maps");
    d.require(&PathPlanner::pose_)
        .require(&PathPlanner::target_)
        .require(&PathPlanner::frame_)
        .require(&PathPlanner::robot_)
        .require(&PathPlanner::tracks_);
    d.provide(&PathPlanner::path_);
    d.parameter("maps", &Params::maps, "the ObstacleMap representations planned on (combined: most occupied wins)");
    d.parameter("algorithm", &Params::algorithm, "'aStar' (8-connected, then line-of-sight shortcuts) or 'thetaStar'");
    d.parameter("occupiedThreshold", &Params::occupiedThreshold, "occupancy above which a cell is an obstacle")
        .range(0.5, 1.0);
    d.parameter("clearance", &Params::clearance, "kept free beyond the robot's radius around every obstacle cell")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("proximityWidth", &Params::proximityWidth, "width of the costly band outside the blocked zone")
        .withUnit("m")
        .range(0.0, 2.0);
    d.parameter("proximityCost", &Params::proximityCost, "extra cost per metre at the blocked zone's edge")
        .range(0.0, 100.0);
    d.parameter("unknownCost", &Params::unknownCost, "extra cost per metre through a cell no layer knows")
        .range(0.0, 100.0);
    d.parameter("maxExpansions", &Params::maxExpansions, "search budget per cycle, in expanded cells")
        .range(1, 100000000);
    d.parameter("predictionHorizon", &Params::predictionHorizon,
                "time a moving track is predicted ahead along its velocity (0: no prediction)")
        .withUnit("s")
        .range(0.0, 10.0);
    d.parameter("movingSpeed", &Params::movingSpeed, "speed above which a track is predicted")
        .withUnit("m/s")
        .range(0.0, 10.0);
  }

  void initialize() override {
    if (params.maps.empty()) throw std::invalid_argument("'maps' names no ObstacleMap to plan on");
    if (params.algorithm == "aStar") {
      search_ = fovea::GridSearch::aStar;
    } else if (params.algorithm == "thetaStar") {
      search_ = fovea::GridSearch::thetaStar;
    } else {
      throw std::invalid_argument("algorithm '" + params.algorithm + "' is unknown (expected 'aStar' or 'thetaStar')");
    }
  }

  void update() override {
    Path& path = *path_;
    const ObstacleMap& map = combinedMap();
    if (!target_->active || map.geometry.cellCount() == 0) {
      path = Path{};
      return;
    }
    buildCostGrid(map);
    const fovea::GridGeometry& geometry = grid_.geometry;
    const Eigen::Vector2d position(pose_->x, pose_->y);
    const Eigen::Vector2d goalPosition = target_->pose.translation();
    fovea::CellIndex start = geometry.cellOf(position);
    const bool startMoved = !grid_.passable(start);
    // The start may lie deep in a walker's predicted lane, not only an inflation inside a zone.
    if (startMoved && !offTheWay(start)) {
      if (!keepIfPassable(path)) path = Path{};
      return;
    }
    fovea::CellIndex goal = geometry.clamp(geometry.cellOf(goalPosition));
    const bool goalFree = geometry.contains(goalPosition) && grid_.passable(goal);
    // A target in an obstacle's inflated zone: aim at the free cell nearest to it, which lies
    // within the obstacle's reach for anything but a wall; the search then ends at the reachable
    // cell nearest that aim if even it is cut off.
    if (!goalFree) offTheWay(goal);
    const fovea::GridPathResult result =
        fovea::findGridPath(grid_, start, goal, search_, static_cast<std::size_t>(params.maxExpansions), true);
    path.expansions = result.expansions;
    // Out of budget, a still-passable path from an earlier cycle is better informed than the
    // partial one towards the expanded cell nearest the target.
    if (result.budgetExceeded && keepIfPassable(path)) return;
    if (!result.found) {
      path = Path{};
      return;
    }
    const bool reachable = goalFree && result.reachedGoal;
    goal = result.waypoints.back();
    path.valid = true;
    path.targetReachable = reachable;
    path.stepOut = startMoved;
    path.target = reachable ? target_->pose : fovea::Pose2(geometry.centreOf(goal), target_->pose.theta);
    path.waypoints.clear();
    path.waypoints.push_back(position);
    for (std::size_t k = startMoved ? 0 : 1; k + 1 < result.waypoints.size(); ++k) {
      path.waypoints.push_back(geometry.centreOf(result.waypoints[k]));
    }
    path.waypoints.push_back(path.target.translation());
    path.length = 0.0;
    for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
      path.length += (path.waypoints[k] - path.waypoints[k - 1]).norm();
    }
    // The search's cost is between cell centres; the ends' offsets from them are free space.
    path.cost = std::max(result.cost, path.length);
    path.time = frame_->time;
  }

 private:
  // The one map planned on, or the combination of several (the most occupied of the known values).
  const ObstacleMap& combinedMap() {
    if (maps_.size() == 1) return maps_[0];
    const fovea::GridGeometry& geometry = maps_[0].geometry;
    combined_.geometry = geometry;
    combined_.probability.assign(geometry.cellCount(), 0.5f);
    combined_.known.assign(geometry.cellCount(), 0);
    for (std::size_t k = 0; k < maps_.size(); ++k) {
      const ObstacleMap& m = maps_[k];
      if (!(m.geometry == geometry) || m.probability.size() != geometry.cellCount() ||
          m.known.size() != geometry.cellCount()) {
        std::ostringstream s;
        s << "map '" << params.maps[k] << "' has " << m.geometry.columns() << " x " << m.geometry.rows() << " cells of "
          << m.geometry.cellSize() << " m, but '" << params.maps.front() << "' has " << geometry.columns() << " x "
          << geometry.rows() << " cells of " << geometry.cellSize() << " m; combined maps need the same grid";
        throw std::runtime_error(s.str());
      }
      for (std::size_t i = 0; i < geometry.cellCount(); ++i) {
        if (!m.known[i]) continue;
        float& p = combined_.probability[i];
        p = combined_.known[i] ? std::max(p, m.probability[i]) : m.probability[i];
        combined_.known[i] = 1;
      }
    }
    return combined_;
  }

  void buildCostGrid(const ObstacleMap& map) {
    const fovea::GridGeometry& geometry = map.geometry;
    inflation_ = robot_->body.radius + params.clearance;
    const double reach = inflation_ + params.proximityWidth;
    if (!(geometry == kernelGeometry_) || reach != kernelReach_) buildKernels(geometry, reach);
    grid_.geometry = geometry;
    grid_.cost.assign(geometry.cellCount(), 1.0f);
    nearest_.assign(geometry.cellCount(), std::numeric_limits<float>::infinity());
    const auto threshold = static_cast<float>(params.occupiedThreshold);
    const int columns = geometry.columns();
    const int rows = geometry.rows();
    auto occupied = [&](int column, int row) {
      return column < 0 || row < 0 || column >= columns || row >= rows ||
             map.probability[geometry.index(column, row)] > threshold;
    };
    // Every obstacle cell on an obstacle's outline stamps the distance to itself into the disc
    // round it: inside an obstacle the outline is always nearer, so the stamps give the exact
    // Euclidean distance to the nearest obstacle cell out to `reach`, at the cost of the outlines'
    // discs rather than the field's tens of thousands of cells.
    for (int row = 0; row < rows; ++row) {
      for (int column = 0; column < columns; ++column) {
        const std::size_t i = geometry.index(column, row);
        if (map.probability[i] <= threshold) continue;
        if (occupied(column - 1, row) && occupied(column + 1, row) && occupied(column, row - 1) &&
            occupied(column, row + 1)) {
          nearest_[i] = 0.0f;
          continue;
        }
        stamp(kernel_, column, row, 0.0f);
      }
    }
    stampHeld();
    // The stationary obstacles' distances alone: a step out of a walker's lane must not cut
    // through an obstacle's zone on its way (offTheWay).
    mapNearest_ = nearest_;
    stampPredictions();
    const auto inflation = static_cast<float>(inflation_);
    const auto width = static_cast<float>(params.proximityWidth);
    const auto proximity = static_cast<float>(params.proximityCost);
    const auto unknown = static_cast<float>(params.unknownCost);
    for (std::size_t i = 0; i < grid_.cost.size(); ++i) {
      const float d = nearest_[i];
      float& cost = grid_.cost[i];
      if (d < inflation) {
        cost = fovea::CostGrid::kBlocked;
        continue;
      }
      if (d < inflation + width) cost += proximity * (1.0f - (d - inflation) / width);
      if (!map.known[i]) cost += unknown;
    }
  }

  struct KernelCell {
    int dx;
    int dy;
    float distance;  // m
  };

  // Stamps the distance to the cell (column, row), less `closer`, into the kernel's disc round it.
  void stamp(const std::vector<KernelCell>& kernel, int column, int row, float closer) {
    const fovea::GridGeometry& geometry = grid_.geometry;
    for (const KernelCell& k : kernel) {
      const int c = column + k.dx;
      const int r = row + k.dy;
      if (c < 0 || r < 0 || c >= geometry.columns() || r >= geometry.rows()) continue;
      float& nearest = nearest_[geometry.index(c, r)];
      nearest = std::min(nearest, k.distance - closer);
    }
  }

  // A standing track the map no longer lists (ObstacleTracker holds one lost near the robot while
  // the map keeps occupied evidence at its place, below the threshold) is an obstacle where it
  // stood, as wide as a robot: the map's threshold forgets an unobserved obstacle before the
  // robot has walked past it.
  void stampHeld() {
    const fovea::GridGeometry& geometry = grid_.geometry;
    for (const TrackedObstacle& track : tracks_->obstacles) {
      if (!(track.unseen > 0.0) || track.velocity.norm() > params.movingSpeed || !track.position.allFinite() ||
          !geometry.contains(track.position))
        continue;
      const double radius = std::clamp(std::max(track.radius, robot_->body.radius), 0.0, kMaxTrackRadius);
      const fovea::CellIndex c = geometry.cellOf(track.position);
      stamp(predictionKernel_, c.x(), c.y(), static_cast<float>(radius));
    }
  }

  // Each moving track's positions over the prediction horizon, where the robot could be by the
  // time the track is: stamped as obstacles of the track's radius.
  void stampPredictions() {
    const fovea::GridGeometry& geometry = grid_.geometry;
    const Eigen::Vector2d robot(pose_->x, pose_->y);
    const double robotSpeed = robot_->walk.maxForwardSpeed;
    if (!robot.allFinite()) return;
    for (const TrackedObstacle& track : tracks_->obstacles) {
      const double speed = track.velocity.norm();
      if (!(speed > params.movingSpeed) || !track.position.allFinite() || params.predictionHorizon <= 0.0) continue;
      // A walking obstacle is a robot, taken to be as wide as this one (assumption, not fitted).
      const double radius = std::clamp(std::max(track.radius, robot_->body.radius), 0.0, kMaxTrackRadius);
      // A step of a cell along the way, so that the stamped discs overlap into a lane.
      const double step = geometry.cellSize() / speed;
      // The track's own time: a list older than this cycle has moved on since.
      const double elapsed = std::max(0.0, frame_->time - tracks_->time);
      for (double t = 0.0; t <= params.predictionHorizon + 1e-9; t += step) {
        const Eigen::Vector2d q = track.position + (elapsed + t) * track.velocity;
        if ((q - robot).norm() - radius - inflation_ > robotSpeed * t + geometry.cellSize()) continue;
        if (!geometry.contains(q)) continue;
        const fovea::CellIndex c = geometry.cellOf(q);
        stamp(predictionKernel_, c.x(), c.y(), static_cast<float>(radius));
      }
    }
  }

  // Replaces `start` by the passable cell nearest to it (within kAimSearchRadius) that lies on no
  // moving track's way ahead (a strip of the track's predicted width along its velocity,
  // unbounded: a walker walks on past the prediction's horizon); without such a cell, by the
  // nearest passable one. False if there is none.
  bool offTheWay(fovea::CellIndex& start) {
    const fovea::GridGeometry& geometry = grid_.geometry;
    escape_ = grid_;
    const double elapsed = std::max(0.0, frame_->time - tracks_->time);
    const int reach = static_cast<int>(std::ceil(kAimSearchRadius / geometry.cellSize()));
    bool any = false;
    for (const TrackedObstacle& track : tracks_->obstacles) {
      const double speed = track.velocity.norm();
      if (!(speed > params.movingSpeed) || !track.position.allFinite() || params.predictionHorizon <= 0.0) continue;
      const Eigen::Vector2d along = track.velocity / speed;
      const Eigen::Vector2d at = track.position + elapsed * track.velocity;
      const double half = std::clamp(std::max(track.radius, robot_->body.radius), 0.0, kMaxTrackRadius) + inflation_;
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
          const fovea::CellIndex c(start.x() + dx, start.y() + dy);
          if (c.x() < 0 || c.y() < 0 || c.x() >= geometry.columns() || c.y() >= geometry.rows()) continue;
          const Eigen::Vector2d d = geometry.centreOf(c) - at;
          if (d.dot(along) > 0.0 && std::abs(d.x() * along.y() - d.y() * along.x()) < half) {
            escape_.cost[geometry.index(c.x(), c.y())] = fovea::CostGrid::kBlocked;
            any = true;
          }
        }
      }
    }
    if (!any) return fovea::nearestPassableCell(grid_, start, kAimSearchRadius, start);
    // The nearest cell passable off the ways ahead whose straight step from the start comes no
    // nearer any map obstacle than the inflation (or than the start already is, if it is nearer).
    const Eigen::Vector2d from = geometry.centreOf(start);
    const float keep = std::min(static_cast<float>(inflation_), mapNearest_[geometry.index(start.x(), start.y())]);
    auto clear = [&](const fovea::CellIndex& to) {
      const Eigen::Vector2d d = geometry.centreOf(to) - from;
      const int steps = static_cast<int>(std::ceil(d.norm() / (0.5 * geometry.cellSize())));
      for (int k = 1; k <= steps; ++k) {
        const fovea::CellIndex c = geometry.cellOf(from + d * (static_cast<double>(k) / steps));
        if (!geometry.contains(geometry.centreOf(c)) || mapNearest_[geometry.index(c.x(), c.y())] < keep) return false;
      }
      return true;
    };
    double best = std::numeric_limits<double>::infinity();
    fovea::CellIndex found = start;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const fovea::CellIndex c(start.x() + dx, start.y() + dy);
        const double distance = std::hypot(dx, dy) * geometry.cellSize();
        if (distance > kAimSearchRadius || distance >= best || c.x() < 0 || c.y() < 0 || c.x() >= geometry.columns() ||
            c.y() >= geometry.rows() || !escape_.passable(c) || !clear(c))
          continue;
        best = distance;
        found = c;
      }
    }
    if (std::isfinite(best)) {
      start = found;
      return true;
    }
    return fovea::nearestPassableCell(grid_, start, kAimSearchRadius, start);
  }

  // The cell offsets within `reach` of a cell (and within reach + the largest track radius, for
  // predicted positions), with their distances, computed once per geometry.
  void buildKernels(const fovea::GridGeometry& geometry, double reach) {
    const double cellSize = geometry.cellSize();
    auto build = [&](std::vector<KernelCell>& kernel, double r) {
      kernel.clear();
      const int radius = static_cast<int>(std::ceil(r / cellSize));
      for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
          const double d = std::hypot(dx, dy) * cellSize;
          if (d < r) kernel.push_back({dx, dy, static_cast<float>(d)});
        }
      }
    };
    build(kernel_, reach);
    build(predictionKernel_, reach + kMaxTrackRadius);
    kernelGeometry_ = geometry;
    kernelReach_ = reach;
  }

  // True if the last path is valid and every segment of it still passable on this cycle's grid.
  bool keepIfPassable(const Path& path) const {
    if (!path.valid) return false;
    const fovea::GridGeometry& geometry = grid_.geometry;
    for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
      if (!std::isfinite(
              fovea::segmentCost(grid_, geometry.cellOf(path.waypoints[k - 1]), geometry.cellOf(path.waypoints[k])))) {
        return false;
      }
    }
    return true;
  }

  fovea::InList<ObstacleMap> maps_;
  fovea::In<RobotPose> pose_;
  fovea::In<NavigationTarget> target_;
  fovea::In<FrameInfo> frame_;
  fovea::In<RobotDescription> robot_;
  fovea::In<TrackedObstacles> tracks_;
  fovea::Out<Path> path_;
  fovea::GridSearch search_ = fovea::GridSearch::aStar;
  ObstacleMap combined_;
  fovea::CostGrid grid_;
  fovea::CostGrid escape_;  ///< grid_ with the moving tracks' ways ahead blocked, for offTheWay
  std::vector<float> nearest_;
  std::vector<float> mapNearest_;  ///< nearest_ before the predictions were stamped
  std::vector<KernelCell> kernel_;
  std::vector<KernelCell> predictionKernel_;
  fovea::GridGeometry kernelGeometry_;
  double kernelReach_ = -1.0;
  double inflation_ = 0.0;
};

FOVEA_MODULE(
    PathPlanner,
    "Plans a collision-free path to the NavigationTarget on the fused obstacle map, inflated by the robot's radius")
