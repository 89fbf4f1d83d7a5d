// Walks the planned Path: a WalkRequest towards a carrot `lookahead` metres along the path, within
// the walk's limits.
//
// Far from the target the robot faces where it walks (a humanoid walks fastest forwards) and, when
// it faces far away from it, turns before it walks: translation is scaled by the cosine of the
// heading error, so it does not walk sideways through the map. Within `alignDistance` of the target
// the heading it holds turns from the direction of travel to the target pose's heading, linearly
// with the distance left, so that it arrives lined up (for a kick, the target pose faces along the
// kick); the last part of the approach is omnidirectional. The speed falls with the distance left
// (`approachGain`), and the robot stands once within `positionTolerance` and `headingTolerance`.
// A path whose first segment steps out of an obstacle's zone or a walker's lane (Path::stepOut)
// is walked at once in any direction, without turning to it first.
// The velocity is scaled as a whole to the walk's per-axis limits, so the direction is kept.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "fovea/Module.h"
#include "fovea/math/Angle.h"
#include "representations/behavior/Path.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/RobotDescription.h"
#include "representations/platform/WalkRequest.h"

struct PathFollowerParameters {
  double lookahead = 0.3;           ///< m, assumption: a few steps ahead
  double alignDistance = 1.0;       ///< m, the last metre lines up with the target's heading
  double approachGain = 1.0;        ///< 1/s, assumption: speed = gain * distance left near the end
  double turnGain = 2.0;            ///< 1/s, assumption
  double positionTolerance = 0.04;  ///< m, assumption
  double headingTolerance = 0.08;   ///< rad, assumption
};

class PathFollower : public fovea::Module<PathFollowerParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&PathFollower::path_).require(&PathFollower::pose_).require(&PathFollower::robot_);
    d.provide(&PathFollower::request_);
    d.parameter("lookahead", &Params::lookahead, "distance along the path to the point walked towards")
        .withUnit("m")
        .range(0.01, 5.0);
    d.parameter("alignDistance", &Params::alignDistance,
                "distance to the target within which the heading turns to the target's")
        .withUnit("m")
        .range(0.0, 5.0);
    d.parameter("approachGain", &Params::approachGain, "speed per metre left near the target")
        .withUnit("1/s")
        .range(0.01, 20.0);
    d.parameter("turnGain", &Params::turnGain, "turn rate per rad of heading error").withUnit("1/s").range(0.01, 20.0);
    d.parameter("positionTolerance", &Params::positionTolerance, "distance at which the target counts as reached")
        .withUnit("m")
        .range(0.001, 1.0);
    d.parameter("headingTolerance", &Params::headingTolerance, "heading error at which the target counts as reached")
        .withUnit("rad")
        .range(0.001, 1.0);
  }

  void update() override {
    WalkRequest& out = *request_;
    out = WalkRequest{};
    const Path& path = *path_;
    const RobotPose& pose = *pose_;
    if (!path.valid || path.waypoints.empty() || !std::isfinite(pose.x) || !std::isfinite(pose.y) ||
        !std::isfinite(pose.theta)) {
      return;
    }
    const Eigen::Vector2d position(pose.x, pose.y);
    const Eigen::Vector2d target = path.target.translation();
    const double left = (target - position).norm();
    const double finalError = fovea::angleDifference(path.target.theta, pose.theta);
    if (left < params.positionTolerance && std::abs(finalError) < params.headingTolerance) return;

    const Eigen::Vector2d toCarrot = carrot(path, position) - position;
    const double travel = toCarrot.norm() > 1e-6 ? std::atan2(toCarrot.y(), toCarrot.x()) : pose.theta;
    // Within alignDistance the held heading turns from the direction of travel to the target's.
    const double blend = params.alignDistance > 0.0 ? std::clamp(1.0 - left / params.alignDistance, 0.0, 1.0) : 1.0;
    const double heading = travel + blend * fovea::angleDifference(path.target.theta, travel);
    const double error = fovea::angleDifference(heading, pose.theta);

    const RobotDescription::Walk& limits = robot_->walk;
    const double speed = std::min(limits.maxForwardSpeed, params.approachGain * left);
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    Eigen::Vector2d velocity(c * toCarrot.x() + s * toCarrot.y(), -s * toCarrot.x() + c * toCarrot.y());
    if (velocity.norm() > 1e-9) velocity *= speed / velocity.norm();
    // Far from the target, turn towards the way before walking it; near it, walk in any direction.
    // A step out of an obstacle's zone or a walker's lane is walked at once, whichever way it
    // lies: turning first would leave the robot standing in the way.
    if (blend == 0.0 && !path.stepOut) velocity *= std::max(0.0, std::cos(error));
    const double forwardLimit = velocity.x() >= 0.0 ? limits.maxForwardSpeed : limits.maxBackwardSpeed;
    double scale = 1.0;
    if (std::abs(velocity.x()) > forwardLimit) scale = forwardLimit / std::abs(velocity.x());
    if (std::abs(velocity.y()) * scale > limits.maxSidewaysSpeed)
      scale = limits.maxSidewaysSpeed / std::abs(velocity.y());
    velocity *= scale;
    out.mode = WalkRequest::Mode::velocity;
    out.vx = velocity.x();
    out.vy = velocity.y();
    out.vtheta = std::clamp(params.turnGain * error, -limits.maxTurnSpeed, limits.maxTurnSpeed);
  }

 private:
  // The point `lookahead` metres along the path from the point of it nearest the robot (the
  // path starts at the robot when planned, but the robot has moved since if the plan was kept).
  Eigen::Vector2d carrot(const Path& path, const Eigen::Vector2d& position) const {
    const std::vector<Eigen::Vector2d>& w = path.waypoints;
    if (w.size() == 1) return w[0];
    std::size_t segment = 0;
    double along = 0.0;
    double nearest = INFINITY;
    for (std::size_t k = 1; k < w.size(); ++k) {
      const Eigen::Vector2d d = w[k] - w[k - 1];
      const double length2 = d.squaredNorm();
      const double t = length2 > 0.0 ? std::clamp((position - w[k - 1]).dot(d) / length2, 0.0, 1.0) : 0.0;
      const double distance = (w[k - 1] + t * d - position).norm();
      if (distance < nearest) {
        nearest = distance;
        segment = k;
        along = t * std::sqrt(length2);
      }
    }
    double remaining = params.lookahead + along;
    for (std::size_t k = segment; k < w.size(); ++k) {
      const double length = (w[k] - w[k - 1]).norm();
      if (remaining <= length) return w[k - 1] + (w[k] - w[k - 1]) * (remaining / length);
      remaining -= length;
    }
    return w.back();
  }

  fovea::In<Path> path_;
  fovea::In<RobotPose> pose_;
  fovea::In<RobotDescription> robot_;
  fovea::Out<WalkRequest> request_;
};

FOVEA_MODULE(PathFollower,
             "Walks the planned Path within the walk's limits, lining the last metre up with the target heading")
