#pragma once

#include <vector>

#include "EntropyMapProviderParameters.h"
#include "representations/behavior/EntropyMap.h"
#include "representations/behavior/GazeCandidates.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/RobotDescription.h"

/// Equations (3)-(6): the best-K gaze candidates on the entropy map, see EntropyMapProvider.cpp.
/// `list` is replaced, best first.
void findGazeCandidates(const EntropyMap& map, const RobotPose& pose, const RobotDescription::Head& head,
                        const JointAngles& joints, const EntropyMapProviderParameters& params,
                        std::vector<GazeCandidate>& list);
