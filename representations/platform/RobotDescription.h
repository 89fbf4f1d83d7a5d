#pragma once

#include <algorithm>

#include <string>

#include <Eigen/Core>

#include "fovea/Representation.h"
#include "fovea/math/HeadKinematics.h"

/// Everything about the robot model, loaded from robots/*.yaml. Robot frame: origin on the
/// ground between the feet, x forward, y left, z up. Kinematic chain to the camera: the torso
/// sways (roll, pitch) about the origin; the neck (pan about z, then tilt about y) sits at
/// `neckOffset` in the torso frame; the camera sits at `cameraOffset` in the tilted head frame,
/// pitched down by `cameraPitch`.
struct RobotDescription {
  struct Body {
    double height = 0.6;   ///< m, top of the head above the ground
    double radius = 0.1;   ///< m, of the cylinder other robots' cameras see and obstacle models use

    template <class Archive>
    void serialize(Archive& ar) {
      ar(CEREAL_NVP(height), CEREAL_NVP(radius));
    }
  };
  struct Head {
    Eigen::Vector3d neckOffset = Eigen::Vector3d(0.0, 0.0, 0.5);     ///< m, pan/tilt axes' crossing in the torso frame
    Eigen::Vector3d cameraOffset = Eigen::Vector3d(0.04, 0.0, 0.05); ///< m, camera centre in the head frame
    double cameraPitch = 0.0;  ///< rad, camera mounted pitched down by this much relative to the head
    double panMin = -2.356194490192345;   ///< rad (positive turns left)
    double panMax = 2.356194490192345;    ///< rad
    double tiltMin = -0.5;                ///< rad (positive looks down)
    double tiltMax = 1.2;                 ///< rad
    double maxSpeed = 6.0;                ///< rad/s per joint
    double maxAcceleration = 14.0;        ///< rad/s^2 per joint

    /// The kinematic chain of this head, for fovea::cameraInRobot and fovea::lookAt.
    fovea::HeadChain chain() const { return {neckOffset, cameraOffset, cameraPitch}; }
    /// The angles limited to the joint range.
    fovea::HeadAngles clamp(fovea::HeadAngles a) const {
      return {std::clamp(a.pan, panMin, panMax), std::clamp(a.tilt, tiltMin, tiltMax)};
    }

    template <class Archive>
    void serialize(Archive& ar) {
      ar(CEREAL_NVP(neckOffset), CEREAL_NVP(cameraOffset), CEREAL_NVP(cameraPitch), CEREAL_NVP(panMin),
         CEREAL_NVP(panMax), CEREAL_NVP(tiltMin), CEREAL_NVP(tiltMax), CEREAL_NVP(maxSpeed), CEREAL_NVP(maxAcceleration));
    }
  };
  struct Walk {
    double maxForwardSpeed = 0.2;    ///< m/s
    double maxBackwardSpeed = 0.1;   ///< m/s
    double maxSidewaysSpeed = 0.1;   ///< m/s
    double maxTurnSpeed = 0.8;       ///< rad/s
    double maxAcceleration = 0.3;    ///< m/s^2, per axis
    double maxAngularAcceleration = 1.5;  ///< rad/s^2
    double swayRollAmplitude = 0.05;      ///< rad, lateral torso sway at full step
    double swayPitchAmplitude = 0.02;     ///< rad, forward/back torso sway at full step
    double stepFrequency = 2.0;           ///< Hz, full gait cycles (left + right step) per second

    template <class Archive>
    void serialize(Archive& ar) {
      ar(CEREAL_NVP(maxForwardSpeed), CEREAL_NVP(maxBackwardSpeed), CEREAL_NVP(maxSidewaysSpeed), CEREAL_NVP(maxTurnSpeed),
         CEREAL_NVP(maxAcceleration), CEREAL_NVP(maxAngularAcceleration), CEREAL_NVP(swayRollAmplitude),
         CEREAL_NVP(swayPitchAmplitude), CEREAL_NVP(stepFrequency));
    }
  };
  struct Camera {
    int width = 640;                            ///< px
    int height = 480;                           ///< px
    double horizontalFov = 1.3962634015954636;  ///< rad
    double pixelNoise = 3.0;                    ///< standard deviation per channel, 0-255 intensity levels
    double exposureTime = 0.005;                ///< s; head motion during it smears the image

    template <class Archive>
    void serialize(Archive& ar) {
      ar(CEREAL_NVP(width), CEREAL_NVP(height), CEREAL_NVP(horizontalFov), CEREAL_NVP(pixelNoise), CEREAL_NVP(exposureTime));
    }
  };
  struct Noise {
    double jointAngle = 0.005;         ///< rad, standard deviation of a measured head joint angle
    double imuAngle = 0.01;            ///< rad, of measured torso roll and pitch
    double gyro = 0.02;                ///< rad/s
    double acc = 0.1;                  ///< m/s^2
    double odometryTranslation = 0.1;  ///< standard deviation as a share of the distance walked
    double odometryRotation = 0.1;     ///< standard deviation as a share of the angle turned
    double odometryRotationPerMetre = 0.05;  ///< rad of heading noise per m walked

    template <class Archive>
    void serialize(Archive& ar) {
      ar(CEREAL_NVP(jointAngle), CEREAL_NVP(imuAngle), CEREAL_NVP(gyro), CEREAL_NVP(acc), CEREAL_NVP(odometryTranslation),
         CEREAL_NVP(odometryRotation), CEREAL_NVP(odometryRotationPerMetre));
    }
  };
  /// Standard deviations of the camera's viewing direction that modules assume when they project
  /// image points to the ground (REFERENCE "Camera projection and uncertainty").
  struct AngularUncertainty {
    double standingTilt = 0.02;  ///< rad
    double standingPan = 0.04;   ///< rad
    double walkingTilt = 0.04;   ///< rad
    double walkingPan = 0.04;    ///< rad

    template <class Archive>
    void serialize(Archive& ar) {
      ar(CEREAL_NVP(standingTilt), CEREAL_NVP(standingPan), CEREAL_NVP(walkingTilt), CEREAL_NVP(walkingPan));
    }
  };

  std::string name;  ///< e.g. "DD2010"
  Body body;
  Head head;
  Walk walk;
  Camera camera;
  Noise noise;
  AngularUncertainty angularUncertainty;

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(name), CEREAL_NVP(body), CEREAL_NVP(head), CEREAL_NVP(walk), CEREAL_NVP(camera), CEREAL_NVP(noise),
       CEREAL_NVP(angularUncertainty));
  }
};
FOVEA_REPRESENTATION(RobotDescription, 1);
