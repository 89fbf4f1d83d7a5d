// Walks a predefined trajectory (the Table II experiment, configs/scenarios/gaze-coverage.yaml):
// towards waypoint (x[i], y[i]) in the field frame, from the robot's own pose estimate, turning
// to face the direction of travel; the next waypoint is taken within `tolerance`, and after the
// last the trajectory starts over if `loop`, else the robot stands. The walking engine limits
// speed and acceleration.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "fovea/Module.h"
#include "fovea/math/Angle.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/WalkRequest.h"

struct TrajectoryWalkerParameters {
  std::vector<double> x = {2.0, 2.0, -2.0, -2.0};   ///< m
  std::vector<double> y = {-1.2, 1.2, 1.2, -1.2};   ///< m
  double speed = 0.2;       ///< m/s
  double turnGain = 1.5;    ///< 1/s
  double tolerance = 0.2;   ///< m
  bool loop = true;
};

class TrajectoryWalker : public fovea::Module<TrajectoryWalkerParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require<RobotPose>();
    d.provide<WalkRequest>();
    d.parameter("x", &Params::x, "waypoint x coordinates, field frame").withUnit("m").range(-100.0, 100.0);
    d.parameter("y", &Params::y, "waypoint y coordinates, as many as x").withUnit("m").range(-100.0, 100.0);
    d.parameter("speed", &Params::speed, "walking speed towards the waypoint").withUnit("m/s").range(0.0, 5.0);
    d.parameter("turnGain", &Params::turnGain, "turn rate per rad of heading error").withUnit("1/s").range(0.0, 20.0);
    d.parameter("tolerance", &Params::tolerance, "distance at which a waypoint counts as reached").withUnit("m").range(0.01, 5.0);
    d.parameter("loop", &Params::loop, "start over after the last waypoint");
  }

  void initialize() override {
    if (params.x.empty()) throw std::invalid_argument("x: the trajectory needs at least one waypoint");
    if (params.x.size() != params.y.size()) {
      throw std::invalid_argument("y has " + std::to_string(params.y.size()) + " values but x has " +
                                  std::to_string(params.x.size()) + "; give one y per x");
    }
  }

  void update() override {
    const RobotPose& pose = input<RobotPose>();
    WalkRequest& out = output<WalkRequest>();
    out = WalkRequest{};
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) || next_ >= params.x.size()) return;
    Eigen::Vector2d toWaypoint(params.x[next_] - pose.x, params.y[next_] - pose.y);
    if (toWaypoint.norm() < params.tolerance) {
      ++next_;
      if (next_ == params.x.size() && params.loop) next_ = 0;
      if (next_ >= params.x.size()) return;
      toWaypoint = Eigen::Vector2d(params.x[next_] - pose.x, params.y[next_] - pose.y);
    }
    const double heading = std::atan2(toWaypoint.y(), toWaypoint.x());
    const double error = fovea::angleDifference(heading, pose.theta);
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    const Eigen::Vector2d relative(c * toWaypoint.x() + s * toWaypoint.y(), -s * toWaypoint.x() + c * toWaypoint.y());
    const Eigen::Vector2d velocity = relative.normalized() * params.speed;
    out.mode = WalkRequest::Mode::velocity;
    out.vx = velocity.x();
    out.vy = velocity.y();
    out.vtheta = params.turnGain * error;
  }

 private:
  std::size_t next_ = 0;
};

FOVEA_MODULE(TrajectoryWalker, "Walks through configured field waypoints from the robot's pose estimate (experiments)")
