// The navigation report of `fovea experiment` (docs/navigation.md "The navigation experiment"):
// per gaze policy and map source, collisions, time to the ball, path-length ratio, ball validity
// and pathObserved, pooled over scenes and seeds, with the spread per scene.
#pragma once

#include "ExperimentReports.h"

namespace fovea::cli {

void navigationReport(const ExperimentOutcome& outcome, const ExperimentOptions& options);

}  // namespace fovea::cli
