// What `fovea run` prints after the timing table: the Evaluator's metrics as a table with units
// and, where a document gives one, the target or the paper's figure beside each.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace fovea::cli {

/// The metrics table of a run from its summary (the object written to summary.json: `metrics`
/// and `modules`). `headProvider` is the module that provides HeadMotionRequest: it picks the
/// paper's Table II column (ActiveGazeControl or LookAtBall; none for other head behaviours).
/// Metrics the table does not know are listed at its end under their JSON paths. "" if the
/// summary has no metrics.
std::string metricsReport(const nlohmann::json& summary, const std::string& headProvider);

}  // namespace fovea::cli
