#pragma once

#include "fovea/Representation.h"
#include "fovea/math/Pose2.h"

/// Where a behaviour wants the robot to go: the pose PathPlanner plans to.
struct NavigationTarget {
  bool active = false;  ///< false: no target, PathPlanner provides an invalid Path
  fovea::Pose2 pose;    ///< m, m, rad: target pose in the field frame

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(active), CEREAL_NVP(pose));
  }
};
FOVEA_REPRESENTATION(NavigationTarget, 1);
