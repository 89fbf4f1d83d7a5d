// Follows the ObstacleList's obstacles from map to map and gives each a velocity, so that the
// planner can keep out of the way a walking robot is about to take (docs/navigation.md "Moving
// obstacles"). The map has no velocities: a walker shows as a region whose centroid moves.
//
// Association: each new ObstacleList entry goes to the nearest track predicted to this list's
// time, pairs nearest first, within `gate` plus what `maxSpeed` covers since the track's last
// update; an entry no track takes starts a track at rest. A track is an alpha-beta filter: the
// residual of the predicted centroid moves the position by `positionGain` of it and the velocity
// by `velocityGain` of it divided by the time since the track's last update; the speed is bounded by `maxSpeed` (a
// centroid that jumps because two regions merged or split is not a robot running). A track no entry took for `timeout`
// is dropped; only the tracks updated by the latest list are provided. A region that grows at its front while its back
// fades moves its centroid at a fraction of the walker's speed, so the velocity is an underestimate in the right
// direction, never a guess at a hidden robot.
//
// A walker is a track that has gone at least `gate` from where it began: a standing obstacle's
// centroid jitters, and its velocity with it (and moves round its body as the robot walks past
// and sees other sides of it), but it stays put. A walker the map loses at close range is below
// the robot's camera, not gone: a walker's track lost within `nearRange` of the robot (RobotPose,
// from the cycle before) that was moving is kept for `nearTimeout` instead of `timeout`,
// coasting, so that the planner still keeps out of its way while it passes the robot's feet.
// Likewise a walker's region that stops following it there (the map keeps the cells last seen
// while its foot is below the image) is unseen, not stopped: a walker's track whose region falls
// behind it near the robot coasts for up to `nearTimeout` and keeps its velocity (match, seed 2:
// a walker at 0.1 m/s whose region froze 0.5 m from the robot was tracked as standing within
// 0.3 s and walked into 1.9 s later).
//
// Any other track lost near the robot is held where it was last seen until the fused
// ObstacleMap has seen its place free (its cell known, no known cell within its radius above
// 0.5, the value of no evidence): the planner's threshold forgets an unobserved obstacle when its
// cells fade below it, some 2.4 s after the last look, and the map forgets it altogether at its
// reliability timeout, while the robot is still walking past it with the obstacle beside or
// below the image (look-at-ball, goal scene: the static opponent beside the line-up pose walked
// into 2.4-3.3 s after it left the list, docs/navigation.md "Contacts at 8ba8357"). Walking on,
// beyond nearRange, ends the hold as the timeout does for any track.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "fovea/Module.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TrackedObstacles.h"

struct ObstacleTrackerParameters {
  double gate = 0.25;          ///< m, assumption: a robot's diameter of centroid noise between maps
  double maxSpeed = 0.5;       ///< m/s, assumption: faster than a KidSize robot walks
  double positionGain = 0.3;   ///< assumption: alpha of the alpha-beta filter
  double velocityGain = 0.05;  ///< assumption: beta, a velocity settling over some 20 maps (0.7 s)
  double timeout = 1.0;        ///< s, assumption: a few map updates without the region
  /// m, assumption: the ground this near a KidSize robot's centre is below its camera's view at
  /// the usual tilt, so a region lost here is likely unseen rather than gone.
  double nearRange = 0.6;
  /// s, fitted: the value tried once for every track (docs/navigation.md "A longer coasting"),
  /// which removed the close-range contacts; here only for moving tracks lost near the robot.
  double nearTimeout = 2.0;
  double movingSpeed = 0.05;  ///< m/s, assumption: above a standing robot's centroid jitter (PathPlanner's)
};

class ObstacleTracker : public fovea::Module<ObstacleTrackerParameters> {
  /// Share of the predicted advance below which a region near the robot counts as left behind
  /// (assumption: a walker's region that follows it advances about as predicted, a frozen one not
  /// at all; not varied).
  static constexpr double kBehindShare = 0.5;

 public:
  static void declare(fovea::Declaration& d) {
    d.require(&ObstacleTracker::list_);
    d.use(&ObstacleTracker::pose_).use(&ObstacleTracker::map_);
    d.provide(&ObstacleTracker::tracked_);
    d.parameter("gate", &Params::gate, "distance beyond the predicted position within which an entry joins a track")
        .withUnit("m")
        .range(0.0, 2.0);
    d.parameter("maxSpeed", &Params::maxSpeed, "bound on a track's speed").withUnit("m/s").range(0.0, 10.0);
    d.parameter("positionGain", &Params::positionGain, "share of the residual added to the position").range(0.0, 1.0);
    d.parameter("velocityGain", &Params::velocityGain,
                "beta: share of the residual, per time since the last update, added to the velocity")
        .range(0.0, 1.0);
    d.parameter("timeout", &Params::timeout, "time without an entry after which a track is dropped")
        .withUnit("s")
        .range(0.0, 60.0);
    d.parameter("nearRange", &Params::nearRange,
                "distance from the robot within which a lost moving track is kept for nearTimeout")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("nearTimeout", &Params::nearTimeout,
                "time without an entry after which a moving track lost near the robot is dropped")
        .withUnit("s")
        .range(0.0, 60.0);
    d.parameter("movingSpeed", &Params::movingSpeed, "speed above which a track counts as moving")
        .withUnit("m/s")
        .range(0.0, 10.0);
  }

  void update() override {
    const ObstacleList& list = *list_;
    TrackedObstacles& out = *tracked_;
    if (list.time == lastTime_ && !tracks_.empty()) return;
    const double now = list.time;
    lastTime_ = now;

    // Candidate pairs (entry, track) within the gate, nearest first.
    pairs_.clear();
    for (std::size_t e = 0; e < list.obstacles.size(); ++e) {
      const Eigen::Vector2d z = list.obstacles[e].centroid;
      if (!z.allFinite()) continue;
      for (std::size_t t = 0; t < tracks_.size(); ++t) {
        const Track& track = tracks_[t];
        const double dt = std::max(0.0, now - track.time);
        const double d = (z - (track.position + dt * track.velocity)).norm();
        // The gate grows with the time unseen for at most `timeout`: a track held longer (near
        // the robot) is where it was predicted, not anywhere a runner could have gone.
        if (d <= params.gate + params.maxSpeed * std::min(dt, params.timeout)) pairs_.push_back({d, e, t});
      }
    }
    std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) {
      return a.distance != b.distance ? a.distance < b.distance
                                      : (a.entry != b.entry ? a.entry < b.entry : a.track < b.track);
    });
    entryTaken_.assign(list.obstacles.size(), 0);
    trackTaken_.assign(tracks_.size(), 0);
    const bool located = pose_.provided() && std::isfinite(pose_->x) && std::isfinite(pose_->y);
    const Eigen::Vector2d robot = located ? Eigen::Vector2d(pose_->x, pose_->y) : Eigen::Vector2d::Zero();
    for (const Pair& p : pairs_) {
      if (entryTaken_[p.entry] || trackTaken_[p.track]) continue;
      entryTaken_[p.entry] = 1;
      trackTaken_[p.track] = 1;
      Track& track = tracks_[p.track];
      const bool near =
          located && (track.position + (now - track.time) * track.velocity - robot).norm() <= params.nearRange;
      correct(track, list.obstacles[p.entry], now, near);
    }
    for (std::size_t e = 0; e < list.obstacles.size(); ++e) {
      if (entryTaken_[e] || !list.obstacles[e].centroid.allFinite()) continue;
      Track track;
      track.position = list.obstacles[e].centroid;
      track.radius = radiusOf(list.obstacles[e]);
      track.start = now;
      track.origin = track.position;
      track.time = now;
      track.updates = 1;
      track.keptUp = now;
      track.upCentroid = track.position;
      tracks_.push_back(track);
    }
    std::erase_if(tracks_, [&](const Track& track) {
      const double lost = now - track.time;
      if (lost <= params.timeout) return false;
      const bool walking = walked(track) && track.velocity.norm() > params.movingSpeed;
      const Eigen::Vector2d at = walking ? Eigen::Vector2d(track.position + lost * track.velocity) : track.position;
      if (!located || (at - robot).norm() > params.nearRange) return true;
      return walking ? lost > params.nearTimeout : !heldByMap(at, track.radius);
    });

    out.time = now;
    out.obstacles.clear();
    for (const Track& track : tracks_) {
      // A track the map lost lately (a walker beside the robot, below the camera's view, leaves
      // no region) coasts along its velocity until the timeout; one held beyond it that has not
      // walked stands where it was last seen.
      const double lost = now - track.time;
      const bool held = lost > params.timeout && !(walked(track) && track.velocity.norm() > params.movingSpeed);
      const Eigen::Vector2d position = held ? track.position : Eigen::Vector2d(track.position + lost * track.velocity);
      const Eigen::Vector2d velocity = held ? Eigen::Vector2d::Zero() : track.velocity;
      out.obstacles.push_back({position, velocity, track.radius, now - track.start, track.updates, lost});
    }
  }

 private:
  struct Track {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
    double radius = 0.0;
    double start = 0.0;                                ///< s, first list
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< m, where the first list had it
    double time = 0.0;                                 ///< s, last update
    double keptUp = 0.0;  ///< s, last update whose region kept up with the track (see correct)
    Eigen::Vector2d upCentroid = Eigen::Vector2d::Zero();  ///< m, that update's entry
    int updates = 0;
  };
  struct Pair {
    double distance;
    std::size_t entry;
    std::size_t track;
  };

  // True while the fused map has not seen the place free: unless the cell of `at` is known and no
  // known cell within `radius` of it holds occupied evidence (p above 0.5). Without a map, false.
  bool heldByMap(const Eigen::Vector2d& at, double radius) const {
    if (!map_.provided() || !at.allFinite()) return false;
    const ObstacleMap& map = *map_;
    const fovea::GridGeometry& g = map.geometry;
    if (g.cellCount() == 0 || map.probability.size() != g.cellCount() || map.known.size() != g.cellCount())
      return false;
    const fovea::CellIndex centre = g.cellOf(at);
    if (!g.contains(centre) || !map.known[g.index(centre)]) return true;
    const int reach = static_cast<int>(std::ceil(radius / g.cellSize()));
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const fovea::CellIndex c(centre.x() + dx, centre.y() + dy);
        if (!g.contains(c) || std::hypot(dx, dy) * g.cellSize() > radius) continue;
        const std::size_t i = g.index(c);
        if (map.known[i] && map.probability[i] > 0.5f) return true;
      }
    }
    return false;
  }

  // A track that has gone at least the gate's width from where it began is a walker; a standing
  // obstacle's centroid jitters, and its velocity with it, but it stays put.
  bool walked(const Track& track) const { return (track.position - track.origin).norm() >= params.gate; }

  static double radiusOf(const Obstacle& o) { return 0.5 * (o.max - o.min).maxCoeff(); }

  void correct(Track& track, const Obstacle& entry, double now, bool near) {
    const double dt = now - track.time;
    const Eigen::Vector2d predicted = track.position + dt * track.velocity;
    const Eigen::Vector2d residual = entry.centroid - predicted;
    // Near the robot a moving track's region that has advanced along the way by less than half
    // of what the track predicted since it last kept up is the map no longer seeing the walker's
    // front (its foot below the image), not the walker stopping: the track coasts as if lost, for
    // at most nearTimeout, instead of being pulled back to the region.
    const double speed = track.velocity.norm();
    const bool behind =
        near && speed > params.movingSpeed && walked(track) &&
        (entry.centroid - track.upCentroid).dot(track.velocity) / speed < kBehindShare * speed * (now - track.keptUp);
    if (!behind) {
      track.keptUp = now;
      track.upCentroid = entry.centroid;
    }
    if (behind && now - track.keptUp <= params.nearTimeout) {
      track.position = predicted;
    } else {
      track.position = predicted + params.positionGain * residual;
      if (dt > 0.0) {
        track.velocity += (params.velocityGain / dt) * residual;
        const double bounded = track.velocity.norm();
        if (bounded > params.maxSpeed) track.velocity *= params.maxSpeed / bounded;
      }
    }
    track.radius = radiusOf(entry);
    track.time = now;
    ++track.updates;
  }

  fovea::In<ObstacleList> list_;
  fovea::In<RobotPose> pose_;
  fovea::In<ObstacleMap> map_;
  fovea::Out<TrackedObstacles> tracked_;
  std::vector<Track> tracks_;
  std::vector<Pair> pairs_;
  std::vector<std::uint8_t> entryTaken_;
  std::vector<std::uint8_t> trackTaken_;
  double lastTime_ = -std::numeric_limits<double>::infinity();
};

FOVEA_MODULE(ObstacleTracker, "Velocities of the ObstacleList's obstacles from their successive positions")
