// Walks a predefined trajectory (the Table II experiment, configs/scenarios/gaze-coverage.yaml):
// towards waypoint (x[i], y[i]) in the field frame, from the robot's own pose estimate, turning
// to face the direction of travel, or with `face` a fixed field point while walking on (as soccer
// robots keep facing the ball), turned at most `maxFaceOffset` away from the direction of travel
// (a walk is fastest forwards, so robots walk diagonally rather than sideways). The next waypoint
// is taken within `tolerance`, and after the last the trajectory starts over if `loop`, else the
// robot stands. The walking engine limits speed and acceleration per axis; the velocity is scaled
// down to those limits here so that the robot keeps to the straight line when it walks sideways
// or backwards. The way ahead is provided as a Path too (the robot's position, then the waypoints
// still to come, once round for a loop), so that the gaze can watch what the robot walks into.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/Angle.h"
#include "representations/behavior/Path.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/RobotDescription.h"
#include "representations/platform/WalkRequest.h"

struct TrajectoryWalkerParameters {
  std::vector<double> x = {2.0, 2.0, -2.0, -2.0};  ///< m
  std::vector<double> y = {-1.2, 1.2, 1.2, -1.2};  ///< m
  double speed = 0.2;                              ///< m/s
  double turnGain = 1.5;                           ///< 1/s
  double tolerance = 0.2;                          ///< m
  bool loop = true;
  std::vector<double> face;     ///< m, field point [x, y] to face; empty: the direction of travel
  double maxFaceOffset = M_PI;  ///< rad, largest angle between the facing and the direction of travel
};

class TrajectoryWalker : public fovea::Module<TrajectoryWalkerParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&TrajectoryWalker::pose_).require(&TrajectoryWalker::robot_).require(&TrajectoryWalker::frame_);
    d.provide(&TrajectoryWalker::request_).provide(&TrajectoryWalker::path_);
    d.parameter("x", &Params::x, "waypoint x coordinates, field frame").withUnit("m").range(-100.0, 100.0);
    d.parameter("y", &Params::y, "waypoint y coordinates, as many as x").withUnit("m").range(-100.0, 100.0);
    d.parameter("speed", &Params::speed, "walking speed towards the waypoint").withUnit("m/s").range(0.0, 5.0);
    d.parameter("turnGain", &Params::turnGain, "turn rate per rad of heading error").withUnit("1/s").range(0.0, 20.0);
    d.parameter("tolerance", &Params::tolerance, "distance at which a waypoint counts as reached")
        .withUnit("m")
        .range(0.01, 5.0);
    d.parameter("loop", &Params::loop, "start over after the last waypoint");
    d.parameter("face", &Params::face, "field point [x, y] to face while walking; empty: the direction of travel")
        .withUnit("m")
        .range(-100.0, 100.0);
    d.parameter("maxFaceOffset", &Params::maxFaceOffset,
                "with face: largest angle between where the robot faces and where it walks")
        .withUnit("rad")
        .range(0.0, M_PI);
  }

  void initialize() override {
    if (params.x.empty()) throw std::invalid_argument("x: the trajectory needs at least one waypoint");
    if (params.x.size() != params.y.size()) {
      throw std::invalid_argument("y has " + std::to_string(params.y.size()) + " values but x has " +
                                  std::to_string(params.x.size()) + "; give one y per x");
    }
    if (!params.face.empty() && params.face.size() != 2) {
      throw std::invalid_argument("face has " + std::to_string(params.face.size()) +
                                  " values; give none (face the direction of travel) or [x, y]");
    }
  }

  void update() override {
    const RobotPose& pose = *pose_;
    WalkRequest& out = *request_;
    out = WalkRequest{};
    *path_ = Path{};
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) || next_ >= params.x.size())
      return;
    Eigen::Vector2d toWaypoint(params.x[next_] - pose.x, params.y[next_] - pose.y);
    if (toWaypoint.norm() < params.tolerance) {
      ++next_;
      if (next_ == params.x.size() && params.loop) next_ = 0;
      if (next_ >= params.x.size()) return;
      toWaypoint = Eigen::Vector2d(params.x[next_] - pose.x, params.y[next_] - pose.y);
    }
    const double travel = std::atan2(toWaypoint.y(), toWaypoint.x());
    double heading = travel;
    if (!params.face.empty()) {
      const double offset =
          fovea::angleDifference(std::atan2(params.face[1] - pose.y, params.face[0] - pose.x), travel);
      heading = travel + std::clamp(offset, -params.maxFaceOffset, params.maxFaceOffset);
    }
    const double error = fovea::angleDifference(heading, pose.theta);
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    const Eigen::Vector2d relative(c * toWaypoint.x() + s * toWaypoint.y(), -s * toWaypoint.x() + c * toWaypoint.y());
    Eigen::Vector2d velocity = relative.normalized() * params.speed;
    const RobotDescription::Walk& limits = robot_->walk;
    const double forwardLimit = velocity.x() >= 0.0 ? limits.maxForwardSpeed : limits.maxBackwardSpeed;
    double scale = 1.0;
    if (std::abs(velocity.x()) > forwardLimit) scale = forwardLimit / std::abs(velocity.x());
    if (std::abs(velocity.y()) * scale > limits.maxSidewaysSpeed)
      scale = limits.maxSidewaysSpeed / std::abs(velocity.y());
    velocity *= scale;
    out.mode = WalkRequest::Mode::velocity;
    out.vx = velocity.x();
    out.vy = velocity.y();
    out.vtheta = params.turnGain * error;
    providePath(pose);
  }

 private:
  fovea::In<RobotPose> pose_;
  fovea::In<RobotDescription> robot_;
  void providePath(const RobotPose& pose) {
    Path& path = *path_;
    path.valid = true;
    path.targetReachable = true;
    path.time = frame_->time;
    path.waypoints = {Eigen::Vector2d(pose.x, pose.y)};
    const std::size_t n = params.x.size();
    const std::size_t count = params.loop ? n : n - next_;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = (next_ + k) % n;
      path.waypoints.emplace_back(params.x[i], params.y[i]);
    }
    path.length = 0.0;
    for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
      path.length += (path.waypoints[k] - path.waypoints[k - 1]).norm();
    }
    path.cost = path.length;
    const Eigen::Vector2d last = path.waypoints.back() - path.waypoints[path.waypoints.size() - 2];
    path.target = fovea::Pose2(path.waypoints.back(), std::atan2(last.y(), last.x()));
  }

  fovea::In<FrameInfo> frame_;
  fovea::Out<WalkRequest> request_;
  fovea::Out<Path> path_;
  std::size_t next_ = 0;
};

FOVEA_MODULE(TrajectoryWalker, "Walks through configured field waypoints from the robot's pose estimate (experiments)")
