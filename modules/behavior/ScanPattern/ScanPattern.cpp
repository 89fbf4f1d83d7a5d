// A fixed head sweep, the simplest gaze baseline (configs/scan-pattern.yaml): the head moves
// through the (pan[i], tilt[i]) points in order, dwells dwellTime at each once the measured joints
// are within tolerance, and starts over after the last.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "fovea/Module.h"
#include "representations/behavior/HeadMotionRequest.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/JointAngles.h"

struct ScanPatternParameters {
  std::vector<double> pan = {1.6, 0.0, -1.6, -1.6, 0.0, 1.6};    ///< rad
  std::vector<double> tilt = {0.25, 0.25, 0.25, 0.7, 0.7, 0.7};  ///< rad
  double speed = 3.0;                                            ///< rad/s
  double dwellTime = 0.2;                                        ///< s
  double tolerance = 0.05;                                       ///< rad
};

class ScanPattern : public fovea::Module<ScanPatternParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&ScanPattern::joints_).require(&ScanPattern::frame_);
    d.provide(&ScanPattern::request_);
    d.parameter("pan", &Params::pan, "pan of each scan point (positive left)").withUnit("rad").range(-3.2, 3.2);
    d.parameter("tilt", &Params::tilt, "tilt of each scan point (positive down), as many as pan")
        .withUnit("rad")
        .range(-1.6, 1.6);
    d.parameter("speed", &Params::speed, "joint speed between scan points").withUnit("rad/s").range(0.01, 20.0);
    d.parameter("dwellTime", &Params::dwellTime, "time spent at each scan point").withUnit("s").range(0.0, 10.0);
    d.parameter("tolerance", &Params::tolerance, "joint error at which a scan point counts as reached")
        .withUnit("rad")
        .range(0.001, 1.0);
  }

  void initialize() override {
    if (params.pan.empty()) throw std::invalid_argument("pan: the scan pattern needs at least one point");
    if (params.pan.size() != params.tilt.size()) {
      throw std::invalid_argument("tilt has " + std::to_string(params.tilt.size()) + " values but pan has " +
                                  std::to_string(params.pan.size()) + "; give one tilt per pan");
    }
  }

  void update() override {
    const JointAngles& joints = *joints_;
    const double now = frame_->time;
    const bool reached = std::abs(joints.headPan - params.pan[next_]) < params.tolerance &&
                         std::abs(joints.headTilt - params.tilt[next_]) < params.tolerance;
    if (reached && !std::isfinite(reachedAt_)) reachedAt_ = now;
    if (std::isfinite(reachedAt_) && now - reachedAt_ >= params.dwellTime) {
      next_ = (next_ + 1) % params.pan.size();
      reachedAt_ = kNotReached;
    }
    HeadMotionRequest& out = *request_;
    out.mode = HeadMotionRequest::Mode::panTilt;
    out.pan = params.pan[next_];
    out.tilt = params.tilt[next_];
    out.maxSpeed = params.speed;
  }

 private:
  fovea::In<JointAngles> joints_;
  fovea::In<FrameInfo> frame_;
  fovea::Out<HeadMotionRequest> request_;
  static constexpr double kNotReached = std::numeric_limits<double>::quiet_NaN();
  std::size_t next_ = 0;
  double reachedAt_ = kNotReached;
};

FOVEA_MODULE(ScanPattern, "Baseline head behaviour: a fixed sweep through configured pan/tilt points")
