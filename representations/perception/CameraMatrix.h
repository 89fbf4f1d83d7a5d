#pragma once

#include "fovea/Representation.h"
#include "fovea/math/Pose3.h"

/// Where the camera is and how sure we are of its viewing direction (CameraMatrixProvider).
/// Robot frame: origin on the ground between the feet, x forward, y left, z up.
struct CameraMatrix {
  /// Camera frame (x along the optical axis, y left, z up; fovea::CameraModel) in the robot
  /// frame: rotation and translation, m.
  fovea::Pose3 cameraInRobot;
  double sigmaTilt = 0.02;  ///< rad, standard deviation of the viewing direction's elevation
  double sigmaPan = 0.04;   ///< rad, standard deviation of the viewing direction's azimuth
  bool walking = false;     ///< true if the walking sigmas apply (the robot moved recently)
  /// False when the inputs are not finite or the camera is not above the ground (fallen robot):
  /// then perception must not project anything.
  bool valid = false;
  double time = 0.0;  ///< s, JointAngles time of the measurement the pose is computed from

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(cameraInRobot), CEREAL_NVP(sigmaTilt), CEREAL_NVP(sigmaPan), CEREAL_NVP(walking), CEREAL_NVP(valid),
       CEREAL_NVP(time));
  }
};
FOVEA_REPRESENTATION(CameraMatrix, 1);
