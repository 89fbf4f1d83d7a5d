// The map-quality report of `fovea experiment` (docs/evaluation.md "map quality"): ObstacleList
// precision and recall per scene, distance band and obstacle kind, the trail behind moving
// obstacles, the causes of false positives and misses, and a top view of them per scene.
#pragma once

#include "ExperimentReports.h"

namespace fovea::cli {

void mapQualityReport(const ExperimentOutcome& outcome, const ExperimentOptions& options);

}  // namespace fovea::cli
