#pragma once

#include <Eigen/Core>

namespace fovea {

/// The error sources of a real robot that the simulator can add (a robot file's `errors:`
/// section, docs/scenarios.md "Error sources"). They belong to the simulator only: no module
/// sees them (a real robot does not know its own calibration error or latency), so they are not
/// part of RobotDescription. Every value is zero, and the source off, unless the file sets it;
/// a source that is off draws no random numbers, so a robot file without `errors:` gives the
/// same images and sensor values as before these sources existed.
struct RobotErrors {
  /// Image against joint angles: each image is exposed this long before the joint angles and
  /// IMU values of the same cycle are read, s (the camera's exposure, transfer and driver queue).
  double imageLatency = 0.0;
  double imageJitter = 0.0;  ///< s, standard deviation of that latency, per frame (USB scheduling)
  /// Gear play of the head joints, rad (total width of the dead band): the camera's angle
  /// follows the servo's measured angle only once the servo has moved by half of it.
  Eigen::Vector2d headBacklash = Eigen::Vector2d::Zero();  ///< pan, tilt
  /// Camera calibration error, fixed for a run: the camera's true rotation against the one the
  /// robot description (and so every module) assumes, rad, applied as Rz(pan) Ry(tilt) Rx(roll)
  /// in the camera frame (tilt positive looks further down).
  Eigen::Vector3d calibration = Eigen::Vector3d::Zero();       ///< roll, tilt, pan
  Eigen::Vector3d calibrationSigma = Eigen::Vector3d::Zero();  ///< roll, tilt, pan: drawn once per run
  double imuLatency = 0.0;                                     ///< s: IMU roll, pitch and rates are this old when read
  double imuDrift = 0.0;  ///< rad/sqrt(s): random walk of the roll and pitch estimates' bias
  /// Walking shocks: at every foot contact the camera is knocked by a Gaussian (roll, pitch) of
  /// these standard deviations, rad, decaying with shockDecay; the IMU's attitude filter is too
  /// slow to follow the knock, so nothing measures it.
  Eigen::Vector2d shock = Eigen::Vector2d::Zero();  ///< roll, pitch
  double shockDecay = 0.05;                         ///< s, time constant of the knock's decay
  double droppedFrames = 0.0;                       ///< share of frames lost: the cycle gets the previous image again
  /// Vision false positives drawn into the image. Small dark blobs on the carpet (shadows, dirt,
  /// cables, a referee's shoe): a Poisson number per frame, placed uniformly in the image below
  /// the horizon between blobRange m, each blobRadius m, living blobLifetime s.
  double blobRate = 0.0;                      ///< blobs per frame
  Eigen::Vector2d blobRadius = {0.02, 0.05};  ///< m, min and max
  Eigen::Vector2d blobRange = {0.3, 3.0};     ///< m from the robot, min and max
  double blobLifetime = 0.0;                  ///< s; 0: one frame
  /// Partial robots at the image border (a robot or person just outside the field of view, seen
  /// in part): per frame with this probability, a robot-sized black cylinder half inside the left
  /// or right image edge, between borderRobotRange m, for borderRobotLifetime s.
  double borderRobotRate = 0.0;
  Eigen::Vector2d borderRobotRange = {0.5, 3.0};  ///< m
  double borderRobotLifetime = 0.0;               ///< s; 0: one frame
  /// Rolling shutter: the rows are exposed one after the other over this time, s, top row first;
  /// the last row's exposure is the image's (imageLatency before the cycle reads the joints).
  double rollingShutter = 0.0;
  /// Kick noise (the robot file's `noise: kickSpeed, kickDirection`): the ball leaves the foot at the requested speed
  /// times (1 + N(0, kickSpeed)) and in the requested direction plus N(0, kickDirection) rad (a foot meets the ball
  /// off-centre).
  double kickSpeed = 0.0;
  double kickDirection = 0.0;  ///< rad
  /// Colour temperature the camera's white balance is set for, K (a fixed manual setting, as
  /// teams use): under the hall's light of another temperature (the lighting's
  /// colourTemperature) every colour gets that cast. 0: balanced for the light, no cast.
  double whiteBalance = 0.0;
};

}  // namespace fovea
