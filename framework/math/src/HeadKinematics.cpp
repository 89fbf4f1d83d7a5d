#include "fovea/math/HeadKinematics.h"

#include <cmath>

#include "fovea/math/Rotation.h"

namespace fovea {

Pose3 cameraInRobot(const HeadChain& head, double roll, double pitch, double pan, double tilt) {
  const Pose3 torso(rotationFromRollPitchYaw(roll, pitch, 0.0), Eigen::Vector3d::Zero());
  return torso.translated(head.neckOffset)
      .rotated(rotationZ(pan) * rotationY(tilt))
      .translated(head.cameraOffset)
      .rotated(rotationY(head.cameraPitch));
}

HeadAngles lookAt(const HeadChain& head, const Eigen::Vector3d& point, double roll,
                         double pitch) {
  const Eigen::Matrix3d torso = rotationFromRollPitchYaw(roll, pitch, 0.0);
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
    const Eigen::Vector3d camera = rotationY(a.tilt) * head.cameraOffset;
    a.tilt = std::atan2(camera.z() - up, forward - camera.x()) - head.cameraPitch;
  }
  return a;
}

}  // namespace fovea
