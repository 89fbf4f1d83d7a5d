#pragma once

#include <vector>

#include "Particle.h"
#include "SelfLocatorParameters.h"
#include "representations/modeling/RobotPose.h"

namespace self_locator {

/// The pose of the ancestry cluster holding the most weight (see SelfLocator.cpp): weighted mean,
/// circular mean heading, 3x3 covariance with the eigen decomposition of its position block, and
/// the validity as the cluster's weight times `recency` (in [0, 1]). Leaves `pose` unchanged when
/// the set has no weight.
void estimateClusterPose(const std::vector<Particle>& particles, double recency, const SelfLocatorParameters& params,
                         RobotPose& pose);

}  // namespace self_locator
