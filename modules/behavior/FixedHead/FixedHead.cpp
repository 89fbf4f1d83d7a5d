// A head that holds still, for experiments that measure a model rather than a gaze (Table I, the
// ghost experiment): the optical axis meets the ground `distance` ahead of the upright robot
// (fovea::lookAt, which allows for the camera sitting off the tilt axis), the head turned by `pan`.
// From `awayAt` seconds on the head turns to `awayPan` instead, so that an experiment can look
// away from what it watched and see how long the maps remember it.

#include <Eigen/Core>

#include "fovea/Module.h"
#include "fovea/math/HeadKinematics.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/RobotDescription.h"

struct FixedHeadParameters {
  double distance = 1.5;  ///< m
  double pan = 0.0;       ///< rad
  double awayAt = -1.0;   ///< s, negative: never
  double awayPan = 0.0;   ///< rad
};

class FixedHead : public fovea::Module<FixedHeadParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&FixedHead::frame_).require(&FixedHead::robot_);
    d.provide(&FixedHead::request_);
    d.parameter("distance", &Params::distance, "ground distance ahead of the robot the camera looks at")
        .withUnit("m")
        .range(0.05, 100.0);
    d.parameter("pan", &Params::pan, "head pan, positive to the left").withUnit("rad").range(-3.2, 3.2);
    d.parameter("awayAt", &Params::awayAt, "time from which the head turns to awayPan; negative: never")
        .withUnit("s")
        .range(-1.0, 1e6);
    d.parameter("awayPan", &Params::awayPan, "head pan from awayAt on").withUnit("rad").range(-3.2, 3.2);
  }

  void update() override {
    request_->tilt = fovea::lookAt(robot_->head.chain(), Eigen::Vector3d(params.distance, 0.0, 0.0)).tilt;
    request_->pan = params.awayAt >= 0.0 && frame_->time >= params.awayAt ? params.awayPan : params.pan;
    request_->maxSpeed = 0.0;
  }

 private:
  fovea::In<FrameInfo> frame_;
  fovea::In<RobotDescription> robot_;
  fovea::Out<HeadJointRequest> request_;
};

FOVEA_MODULE(
    FixedHead,
    "Holds the head still: looks at the ground a given distance ahead, optionally turning away at a given time")
