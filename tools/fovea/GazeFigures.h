#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "BlackboardCopy.h"
#include "fovea/Pipeline.h"

namespace fovea::cli {

/// Writes the panels of the paper's Fig. 5 for the pipeline's current cycle into `dir`:
/// <stem>_a_occupancy.png (equation (2) of the ObstacleMap), <stem>_b_static.png (landmark
/// blobs), <stem>_c_dynamic.png (ball blob), <stem>_d_fused.png (the EntropyMap with the gaze
/// candidates as circles, the chosen gaze point as a cross and the robot as an arrow) and
/// <stem>.png with all four side by side. All panels share one colour scale (0 to the fused map's
/// maximum, in bits). Returns the files written; none if the pipeline has no EntropyMap provider.
std::vector<std::filesystem::path> writeGazeFigures(const Pipeline& pipeline, const std::filesystem::path& dir,
                                                    const std::string& stem);

/// Panel (d) alone, for the live viewer: the fused entropy map with the candidates, the gaze point
/// and the robot; empty without an EntropyMap provider.
cv::Mat entropyFigure(const BlackboardCopy& copy);

}  // namespace fovea::cli
