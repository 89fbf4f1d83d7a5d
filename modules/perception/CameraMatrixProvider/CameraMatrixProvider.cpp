// The camera's pose in the robot frame and how uncertain its viewing direction is.
//
// Kinematic chain (RobotDescription): the torso sways by the IMU's roll and pitch about the
// robot origin on the ground; the neck (pan about z, then tilt about y) sits at neckOffset in the
// torso frame; the camera sits at cameraOffset in the tilted head frame, pitched down by
// cameraPitch. The measured head joints and the measured torso attitude give the pose; the
// simulator renders with the same chain from the true values.
//
// Angular uncertainty: the robot file's standing or walking sigmas. "Walking" is taken from
// the odometry: the robot counts as walking while its odometry moves faster than
// walkingSpeed or turns faster than walkingTurnSpeed, and for walkingHoldTime after, because the
// torso keeps swaying for a moment after the last step. Odometry is what the legs did, so it is
// right whether or not a behaviour module commanded the motion.
//
// valid is false for non-finite measurements, a torso leaning more than maxTorsoTilt (the robot
// is falling or lying, and the camera sees anything but the field) and a camera not above the
// ground; the pose is still written, so a debug view shows what happened.

#include <cmath>
#include <limits>

#include "fovea/Module.h"
#include "fovea/math/Angle.h"
#include "fovea/math/HeadKinematics.h"
#include "fovea/math/Rotation.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/OdometryData.h"
#include "representations/platform/RobotDescription.h"

struct CameraMatrixProviderParameters {
  double walkingSpeed = 0.02;     ///< m/s of odometry above which the robot walks
  double walkingTurnSpeed = 0.1;  ///< rad/s of odometry above which the robot walks
  double walkingHoldTime = 0.5;   ///< s the walking sigmas stay after the motion stops
  double maxTorsoTilt = 0.6;      ///< rad of roll or pitch beyond which the pose is invalid
};

class CameraMatrixProvider : public fovea::Module<CameraMatrixProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&CameraMatrixProvider::joints_)
        .require(&CameraMatrixProvider::imu_)
        .require(&CameraMatrixProvider::robot_)
        .require(&CameraMatrixProvider::odometry_)
        .require(&CameraMatrixProvider::frame_);
    d.provide(&CameraMatrixProvider::cameraMatrix_);
    d.parameter("walkingSpeed", &Params::walkingSpeed, "odometry speed above which the walking sigmas apply")
        .withUnit("m/s")
        .range(0.0, 10.0);
    d.parameter("walkingTurnSpeed", &Params::walkingTurnSpeed,
                "odometry turn rate above which the walking sigmas apply")
        .withUnit("rad/s")
        .range(0.0, 20.0);
    d.parameter("walkingHoldTime", &Params::walkingHoldTime, "how long the walking sigmas stay after the motion stops")
        .withUnit("s")
        .range(0.0, 10.0);
    d.parameter("maxTorsoTilt", &Params::maxTorsoTilt, "torso roll or pitch beyond which the camera pose is invalid")
        .withUnit("rad")
        .range(0.0, 1.6);
  }

  void update() override {
    const auto& joints = *joints_;
    const auto& imu = *imu_;
    const auto& robot = *robot_;
    const auto& frame = *frame_;
    auto& out = *cameraMatrix_;

    const auto& head = robot.head;
    const bool finite = std::isfinite(joints.headPan) && std::isfinite(joints.headTilt) && std::isfinite(imu.roll) &&
                        std::isfinite(imu.pitch) && head.neckOffset.allFinite() && head.cameraOffset.allFinite() &&
                        std::isfinite(head.cameraPitch);
    if (finite) {
      out.cameraInRobot = fovea::cameraInRobot(head.chain(), imu.roll, imu.pitch, joints.headPan, joints.headTilt);
    }
    out.valid = finite && std::abs(imu.roll) <= params.maxTorsoTilt && std::abs(imu.pitch) <= params.maxTorsoTilt &&
                out.cameraInRobot.translation.z() > 0.0;
    out.time = joints.time;

    updateWalking(odometry_->pose, frame.time);
    out.walking = walking_;
    const auto& sigma = robot.angularUncertainty;
    out.sigmaTilt = walking_ ? sigma.walkingTilt : sigma.standingTilt;
    out.sigmaPan = walking_ ? sigma.walkingPan : sigma.standingPan;
  }

 private:
  fovea::In<JointAngles> joints_;
  fovea::In<InertialData> imu_;
  fovea::In<RobotDescription> robot_;
  fovea::In<OdometryData> odometry_;
  fovea::In<FrameInfo> frame_;
  fovea::Out<CameraMatrix> cameraMatrix_;

  void updateWalking(const fovea::Pose2& odometry, double time) {
    if (hasPrevious_ && odometry.translation().allFinite() && std::isfinite(odometry.theta) && std::isfinite(time)) {
      const double dt = time - previousTime_;
      if (dt > 1e-6) {
        const double speed = (odometry.translation() - previousOdometry_.translation()).norm() / dt;
        const double turn = std::abs(fovea::angleDifference(odometry.theta, previousOdometry_.theta)) / dt;
        if (speed > params.walkingSpeed || turn > params.walkingTurnSpeed) lastMotion_ = time;
      }
    }
    walking_ = hasMotion() && time - lastMotion_ <= params.walkingHoldTime;
    if (odometry.translation().allFinite() && std::isfinite(odometry.theta) && std::isfinite(time)) {
      previousOdometry_ = odometry;
      previousTime_ = time;
      hasPrevious_ = true;
    }
  }
  bool hasMotion() const { return std::isfinite(lastMotion_); }

  fovea::Pose2 previousOdometry_;
  double previousTime_ = 0.0;
  bool hasPrevious_ = false;
  double lastMotion_ = -std::numeric_limits<double>::infinity();
  bool walking_ = false;
};

FOVEA_MODULE(CameraMatrixProvider,
             "Camera pose in the robot frame from head joints, torso attitude and robot description, with "
             "standing/walking angular uncertainty")
