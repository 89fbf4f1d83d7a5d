#pragma once

#include <opencv2/core.hpp>

#include "fovea/Representation.h"
#include "representations/platform/CameraImage.h"  // cereal save/load for cv::Mat

/// The camera image with what the vision chain found drawn on it (VisionDebugImageProvider, paper
/// Fig. 3 (b)): scan grid, free samples, obstacle points in red, ball and landmarks, the field
/// boundary, line segments, intersections, circle and marks. Empty unless
/// the provider's `debugImage` parameter is true, so that the normal cycle pays nothing for it.
struct VisionDebugImage {
  cv::Mat image;           ///< CV_8UC3, BGR, the camera's resolution (px); empty when disabled
  double timestamp = 0.0;  ///< s, CameraImage timestamp of the image drawn on

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(image), CEREAL_NVP(timestamp));
  }
};
FOVEA_REPRESENTATION(VisionDebugImage, 1);
