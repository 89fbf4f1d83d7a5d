// Head joint commands from a HeadMotionRequest (docs/gaze.md).
//
// A gaze point becomes pan and tilt by the inverse camera chain (fovea/math/HeadKinematics: the chain of
// CameraMatrixProvider and the simulator, torso upright: the sway is a few degrees and averages
// out over a step), limited to the joint range. The command then follows a time-optimal profile
// towards that target under maxSpeed (the request's, the parameter's and the robot's, whichever is
// lowest) and maxAcceleration: each cycle the commanded velocity is the fastest from which the
// joint can still brake onto the target, changed by at most maxAcceleration * dt. The servos
// therefore get set points a real servo can follow, instead of a jump that a position-controlled
// servo would take at full torque. When the measured joint lags the set point by more than
// resyncError (a blocked or slower head), the profile restarts from the measurement, so that the
// command never runs away from the head.

#include <algorithm>
#include <cmath>

#include "fovea/Module.h"
#include "fovea/math/HeadKinematics.h"
#include "representations/behavior/HeadMotionRequest.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/RobotDescription.h"

struct HeadMotionControllerParameters {
  double maxSpeed = 6.0;          ///< rad/s
  double maxAcceleration = 14.0;  ///< rad/s^2
  double resyncError = 0.3;       ///< rad
};

class HeadMotionController : public fovea::Module<HeadMotionControllerParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&HeadMotionController::request_).require(&HeadMotionController::robot_);
    d.require(&HeadMotionController::joints_).require(&HeadMotionController::frame_);
    d.provide(&HeadMotionController::out_);
    d.parameter("maxSpeed", &Params::maxSpeed, "joint speed limit (the robot's applies if lower)")
        .withUnit("rad/s")
        .range(0.01, 100.0);
    d.parameter("maxAcceleration", &Params::maxAcceleration, "joint acceleration limit (the robot's applies if lower)")
        .withUnit("rad/s^2")
        .range(0.01, 1000.0);
    d.parameter("resyncError", &Params::resyncError,
                "set point lead over the measured joint at which the profile restarts")
        .withUnit("rad")
        .range(0.01, 10.0);
  }

  void update() override {
    const HeadMotionRequest& request = *request_;
    const RobotDescription::Head& head = robot_->head;
    const JointAngles& joints = *joints_;
    const FrameInfo& frame = *frame_;
    HeadJointRequest& out = *out_;

    fovea::HeadAngles target{request.pan, request.tilt};
    if (request.mode == HeadMotionRequest::Mode::gazePoint) {
      target = fovea::lookAt(head.chain(), Eigen::Vector3d(request.gazePoint.x(), request.gazePoint.y(), 0.0));
    }
    const bool finiteJoints = std::isfinite(joints.headPan) && std::isfinite(joints.headTilt);
    if (!std::isfinite(target.pan) || !std::isfinite(target.tilt))
      target = finiteJoints ? fovea::HeadAngles{joints.headPan, joints.headTilt} : fovea::HeadAngles{};
    target = head.clamp(target);

    double speed = std::min(params.maxSpeed, head.maxSpeed);
    if (request.maxSpeed > 0.0 && std::isfinite(request.maxSpeed)) speed = std::min(speed, request.maxSpeed);
    const double acceleration = std::min(params.maxAcceleration, head.maxAcceleration);
    const double dt = frame.cycleTime > 0.0 && std::isfinite(frame.cycleTime) ? frame.cycleTime : 0.033;

    if (!started_ && finiteJoints) {
      pan_ = {joints.headPan, 0.0};
      tilt_ = {joints.headTilt, 0.0};
      started_ = true;
    }
    if (finiteJoints) {
      if (std::abs(pan_.angle - joints.headPan) > params.resyncError) pan_ = {joints.headPan, 0.0};
      if (std::abs(tilt_.angle - joints.headTilt) > params.resyncError) tilt_ = {joints.headTilt, 0.0};
    }
    step(pan_, target.pan, speed, acceleration, dt);
    step(tilt_, target.tilt, speed, acceleration, dt);
    const fovea::HeadAngles command = head.clamp({pan_.angle, tilt_.angle});
    out.pan = command.pan;
    out.tilt = command.tilt;
    out.maxSpeed = speed;
  }

 private:
  fovea::In<HeadMotionRequest> request_;
  fovea::In<RobotDescription> robot_;
  fovea::In<JointAngles> joints_;
  fovea::In<FrameInfo> frame_;
  fovea::Out<HeadJointRequest> out_;

  struct Profile {
    double angle = 0.0;     ///< rad, the set point
    double velocity = 0.0;  ///< rad/s
  };

  /// One cycle of the discrete time-optimal profile: k braking steps from k * dv cover
  /// dv * dt * k (k + 1) / 2, so the fastest speed that still stops on the target is k * dv.
  static void step(Profile& p, double target, double speed, double acceleration, double dt) {
    const double error = target - p.angle;
    const double dv = acceleration * dt;
    const double k = 0.5 * (std::sqrt(1.0 + 8.0 * std::abs(error) / (dv * dt)) - 1.0);
    const double desired = std::copysign(std::min({speed, k * dv, std::abs(error) / dt}), error);
    const double previous = p.velocity;
    p.velocity += std::clamp(desired - p.velocity, -dv, dv);
    const double next = p.angle + p.velocity * dt;
    if ((target - next) * error <= 0.0 && std::abs(previous) <= dv) {
      p.angle = target;
      p.velocity = 0.0;
    } else {
      p.angle = next;
    }
  }

  Profile pan_;
  Profile tilt_;
  bool started_ = false;
};

FOVEA_MODULE(HeadMotionController,
             "Head joint set points from a gaze point or pan/tilt request: inverse camera chain, joint limits, "
             "time-optimal speed and acceleration profile")
