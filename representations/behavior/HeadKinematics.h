#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "fovea/math/Pose3.h"
#include "fovea/math/Rotation.h"
#include "representations/platform/RobotDescription.h"

// The head's camera chain (RobotDescription: torso sway about the origin, neck at neckOffset, pan
// about z then tilt about y, camera at cameraOffset pitched down by cameraPitch), the same chain
// CameraMatrixProvider and the simulator use, and its inverse for a point to look at. Header-only
// so that the gaze modules share it without including one another; it belongs with the framework's
// math once a second user appears there (docs/gaze.md).

/// Head joint angles, rad (pan positive left, tilt positive down).
struct HeadAngles {
  double pan = 0.0;
  double tilt = 0.0;
};

/// The camera pose in the robot frame for given torso sway and head joints, rad.
inline fovea::Pose3 cameraInRobot(const RobotDescription::Head& head, double roll, double pitch, double pan, double tilt) {
  const fovea::Pose3 torso(fovea::rotationFromRollPitchYaw(roll, pitch, 0.0), Eigen::Vector3d::Zero());
  return torso.translated(head.neckOffset)
      .rotated(fovea::rotationZ(pan) * fovea::rotationY(tilt))
      .translated(head.cameraOffset)
      .rotated(fovea::rotationY(head.cameraPitch));
}

/// The joint angles that put `point` (robot frame, m) on the optical axis, for a torso swayed by
/// roll and pitch (rad); not limited to the joint range. Pan is closed-form (a camera offset to the
/// side is allowed as long as the point is farther from the neck axis); tilt is a fixed-point
/// iteration, because the camera sits off the tilt axis: each step aims from where the previous
/// tilt put the camera. The offsets are centimetres against metres of distance, so a few steps
/// converge to well below a millimetre on the ground.
inline HeadAngles lookAt(const RobotDescription::Head& head, const Eigen::Vector3d& point, double roll = 0.0,
                         double pitch = 0.0) {
  const Eigen::Matrix3d torso = fovea::rotationFromRollPitchYaw(roll, pitch, 0.0);
  const Eigen::Vector3d q = torso.transpose() * point - head.neckOffset;  // in the neck frame before pan
  const double horizontal = std::hypot(q.x(), q.y());
  const double side = head.cameraOffset.y();
  HeadAngles a;
  a.pan = std::atan2(q.y(), q.x()) - (horizontal > std::abs(side) ? std::asin(side / horizontal) : 0.0);
  // The point in the panned frame: the camera's plane of motion is y = side.
  const double c = std::cos(a.pan);
  const double s = std::sin(a.pan);
  const double forward = c * q.x() + s * q.y();
  const double up = q.z();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d camera = fovea::rotationY(a.tilt) * head.cameraOffset;
    a.tilt = std::atan2(camera.z() - up, forward - camera.x()) - head.cameraPitch;
  }
  return a;
}

/// The angles limited to the robot's joint range.
inline HeadAngles clampToLimits(const RobotDescription::Head& head, HeadAngles a) {
  a.pan = std::clamp(a.pan, head.panMin, head.panMax);
  a.tilt = std::clamp(a.tilt, head.tiltMin, head.tiltMax);
  return a;
}
