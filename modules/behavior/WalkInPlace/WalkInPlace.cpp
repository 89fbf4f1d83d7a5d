// "Walking in place" (Table I: the robot walks on the spot while it maps the pole). The simulator
// has no stepping-on-the-spot mode, so the walking engine steps with a forward command whose sign
// changes every `halfPeriod` seconds: the robot sways and steps as when walking, but stays within
// speed * halfPeriod / 2 of where it stands (2.5 mm with the defaults).

#include <cmath>

#include "fovea/Module.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/WalkRequest.h"

struct WalkInPlaceParameters {
  double speed = 0.01;      ///< m/s
  double halfPeriod = 0.5;  ///< s
};

class WalkInPlace : public fovea::Module<WalkInPlaceParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&WalkInPlace::frame_);
    d.provide(&WalkInPlace::request_);
    d.parameter("speed", &Params::speed, "forward and backward speed of the steps").withUnit("m/s").range(0.0, 1.0);
    d.parameter("halfPeriod", &Params::halfPeriod, "time between changes of direction").withUnit("s").range(0.01, 60.0);
  }

  void update() override {
    const auto half = static_cast<long long>(std::floor(frame_->time / params.halfPeriod));
    request_->mode = WalkRequest::Mode::velocity;
    request_->vx = half % 2 == 0 ? params.speed : -params.speed;
    request_->vy = 0.0;
    request_->vtheta = 0.0;
  }

 private:
  fovea::In<FrameInfo> frame_;
  fovea::Out<WalkRequest> request_;
};

FOVEA_MODULE(WalkInPlace, "Walks on the spot: steps forward and back in turn, for experiments on a standing robot")
