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
// A walker the map loses at close range is below the robot's camera, not gone: a track lost
// within `nearRange` of the robot (RobotPose, from the cycle before) that was moving is kept for
// `nearTimeout` instead of `timeout`, coasting, so that the planner still keeps out of its way
// while it passes the robot's feet.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "fovea/Module.h"
#include "representations/modeling/ObstacleList.h"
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
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&ObstacleTracker::list_);
    d.use(&ObstacleTracker::pose_);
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
        if (d <= params.gate + params.maxSpeed * dt) pairs_.push_back({d, e, t});
      }
    }
    std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) {
      return a.distance != b.distance ? a.distance < b.distance
                                      : (a.entry != b.entry ? a.entry < b.entry : a.track < b.track);
    });
    entryTaken_.assign(list.obstacles.size(), 0);
    trackTaken_.assign(tracks_.size(), 0);
    for (const Pair& p : pairs_) {
      if (entryTaken_[p.entry] || trackTaken_[p.track]) continue;
      entryTaken_[p.entry] = 1;
      trackTaken_[p.track] = 1;
      correct(tracks_[p.track], list.obstacles[p.entry], now);
    }
    for (std::size_t e = 0; e < list.obstacles.size(); ++e) {
      if (entryTaken_[e] || !list.obstacles[e].centroid.allFinite()) continue;
      Track track;
      track.position = list.obstacles[e].centroid;
      track.radius = radiusOf(list.obstacles[e]);
      track.start = now;
      track.time = now;
      track.updates = 1;
      tracks_.push_back(track);
    }
    const bool located = pose_.provided() && std::isfinite(pose_->x) && std::isfinite(pose_->y);
    const Eigen::Vector2d robot = located ? Eigen::Vector2d(pose_->x, pose_->y) : Eigen::Vector2d::Zero();
    std::erase_if(tracks_, [&](const Track& track) {
      const double lost = now - track.time;
      if (lost <= params.timeout) return false;
      const bool near = located && track.velocity.norm() > params.movingSpeed &&
                        (track.position + lost * track.velocity - robot).norm() <= params.nearRange;
      return !near || lost > params.nearTimeout;
    });

    out.time = now;
    out.obstacles.clear();
    for (const Track& track : tracks_) {
      // A track the map lost lately (a walker beside the robot, below the camera's view, leaves
      // no region) coasts along its velocity until the timeout.
      const Eigen::Vector2d position = track.position + (now - track.time) * track.velocity;
      out.obstacles.push_back({position, track.velocity, track.radius, now - track.start, track.updates});
    }
  }

 private:
  struct Track {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
    double radius = 0.0;
    double start = 0.0;  ///< s, first list
    double time = 0.0;   ///< s, last update
    int updates = 0;
  };
  struct Pair {
    double distance;
    std::size_t entry;
    std::size_t track;
  };

  static double radiusOf(const Obstacle& o) { return 0.5 * (o.max - o.min).maxCoeff(); }

  void correct(Track& track, const Obstacle& entry, double now) {
    const double dt = now - track.time;
    const Eigen::Vector2d predicted = track.position + dt * track.velocity;
    const Eigen::Vector2d residual = entry.centroid - predicted;
    track.position = predicted + params.positionGain * residual;
    if (dt > 0.0) {
      track.velocity += (params.velocityGain / dt) * residual;
      const double speed = track.velocity.norm();
      if (speed > params.maxSpeed) track.velocity *= params.maxSpeed / speed;
    }
    track.radius = radiusOf(entry);
    track.time = now;
    ++track.updates;
  }

  fovea::In<ObstacleList> list_;
  fovea::In<RobotPose> pose_;
  fovea::Out<TrackedObstacles> tracked_;
  std::vector<Track> tracks_;
  std::vector<Pair> pairs_;
  std::vector<std::uint8_t> entryTaken_;
  std::vector<std::uint8_t> trackTaken_;
  double lastTime_ = -std::numeric_limits<double>::infinity();
};

FOVEA_MODULE(ObstacleTracker, "Velocities of the ObstacleList's obstacles from their successive positions")
