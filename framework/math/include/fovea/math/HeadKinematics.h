#pragma once

#include <Eigen/Core>

#include "fovea/math/Pose3.h"

namespace fovea {

/// The chain from the torso to the camera of a humanoid's pan/tilt head: torso sway about the
/// origin (on the ground between the feet), the neck at neckOffset, pan about z then tilt about y,
/// the camera at cameraOffset in the head, pitched down by cameraPitch. The simulator, the camera
/// matrix and head control all use this one chain, so that what the robot believes about its
/// camera is what the simulator renders.
struct HeadChain {
  Eigen::Vector3d neckOffset = Eigen::Vector3d::Zero();    ///< m, pan/tilt axes' crossing in the torso frame
  Eigen::Vector3d cameraOffset = Eigen::Vector3d::Zero();  ///< m, camera centre in the head frame
  double cameraPitch = 0.0;                                 ///< rad, camera pitched down in the head
};

/// Head joint angles, rad (pan positive left, tilt positive down).
struct HeadAngles {
  double pan = 0.0;
  double tilt = 0.0;
};

/// The camera pose in the robot frame for given torso sway and head joints, rad.
Pose3 cameraInRobot(const HeadChain& head, double roll, double pitch, double pan, double tilt);

/// The joint angles that put `point` (robot frame, m) on the optical axis, for a torso swayed by
/// roll and pitch (rad); not limited to the joint range. Pan is closed-form (a camera offset to the
/// side is allowed as long as the point is farther from the neck axis); tilt is a fixed-point
/// iteration, because the camera sits off the tilt axis: each step aims from where the previous
/// tilt put the camera. The offsets are centimetres against metres of distance, so a few steps
/// converge to well below a millimetre on the ground.
HeadAngles lookAt(const HeadChain& head, const Eigen::Vector3d& point, double roll = 0.0,
                         double pitch = 0.0);

}  // namespace fovea
