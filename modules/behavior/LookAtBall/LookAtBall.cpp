// The classic head behaviour the paper compares against (Table II): keep the ball in the image
// centre while the ball model is valid, and keep looking at the last estimate for `keepLooking`
// seconds after the last percept (a ball hidden behind a passing robot, or one whose estimate
// grew too uncertain to be valid, is still most likely there); after that, sweep the head from
// side to side at searchTilt, first towards the side the estimate lay on. A baseline provider of
// HeadMotionRequest (configs/look-at-ball.yaml).

#include <cmath>

#include "fovea/Module.h"
#include "representations/behavior/HeadMotionRequest.h"
#include "representations/modeling/BallModel.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/RobotDescription.h"

struct LookAtBallParameters {
  double searchPanAmplitude = 2.0;  ///< rad
  double searchPanSpeed = 1.5;      ///< rad/s
  double searchTilt = 0.35;         ///< rad
  double turnTolerance = 0.05;      ///< rad
  double keepLooking = 2.0;         ///< s
};

class LookAtBall : public fovea::Module<LookAtBallParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&LookAtBall::ball_).require(&LookAtBall::joints_).require(&LookAtBall::robot_);
    d.provide(&LookAtBall::request_);
    d.parameter("searchPanAmplitude", &Params::searchPanAmplitude,
                "pan to either side while searching (limited to the joint range)")
        .withUnit("rad")
        .range(0.0, 3.2);
    d.parameter("searchPanSpeed", &Params::searchPanSpeed, "pan speed while searching")
        .withUnit("rad/s")
        .range(0.01, 20.0);
    d.parameter("searchTilt", &Params::searchTilt, "tilt while searching (positive looks down)")
        .withUnit("rad")
        .range(-1.6, 1.6);
    d.parameter("turnTolerance", &Params::turnTolerance, "pan error at which a sweep turns around")
        .withUnit("rad")
        .range(0.001, 1.0);
    d.parameter("keepLooking", &Params::keepLooking,
                "time after the last ball percept during which the head stays on the estimate")
        .withUnit("s")
        .range(0.0, 60.0);
  }

  void update() override {
    const BallModel& ball = *ball_;
    HeadMotionRequest& out = *request_;
    const bool recent = ball.everSeen && ball.timeSinceLastSeen <= params.keepLooking;
    if ((ball.valid || recent) && ball.relativePosition.allFinite()) {
      out.mode = HeadMotionRequest::Mode::gazePoint;
      out.gazePoint = ball.relativePosition;
      out.maxSpeed = 0.0;
      searching_ = false;
      return;
    }
    const RobotDescription::Head& head = robot_->head;
    const double pan = joints_->headPan;
    const double left = std::min(params.searchPanAmplitude, head.panMax);
    const double right = std::max(-params.searchPanAmplitude, head.panMin);
    if (!searching_) {
      // Sweep first towards the side the ball was last estimated on, else where the head points.
      const double side = ball.everSeen && ball.relativePosition.allFinite() ? ball.relativePosition.y() : pan;
      direction_ = std::isfinite(side) && side < 0.0 ? -1.0 : 1.0;
      searching_ = true;
    }
    const double target = direction_ > 0.0 ? left : right;
    if (std::isfinite(pan) && std::abs(pan - target) < params.turnTolerance) direction_ = -direction_;
    out.mode = HeadMotionRequest::Mode::panTilt;
    out.pan = direction_ > 0.0 ? left : right;
    out.tilt = params.searchTilt;
    out.maxSpeed = params.searchPanSpeed;
  }

 private:
  fovea::In<BallModel> ball_;
  fovea::In<JointAngles> joints_;
  fovea::In<RobotDescription> robot_;
  fovea::Out<HeadMotionRequest> request_;
  bool searching_ = false;
  double direction_ = 1.0;
};

FOVEA_MODULE(LookAtBall,
             "Baseline head behaviour: look at the ball while the ball model is valid, else sweep to search for it")
