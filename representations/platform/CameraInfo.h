#pragma once

#include "fovea/Representation.h"

/// The intrinsics of the camera that took CameraImage (pinhole, no distortion, square pixels;
/// image coordinates as in fovea::CameraModel).
struct CameraInfo {
  int width = 640;                          ///< px
  int height = 480;                         ///< px
  double horizontalFov = 1.3962634015954636;  ///< rad across the full width
  double verticalFov = 1.0995574287564276;    ///< rad across the full height
  double focalLength = 381.3397459621556;     ///< px
  double cx = 320.0;                        ///< px, principal point column
  double cy = 240.0;                        ///< px, principal point row

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(width), CEREAL_NVP(height), CEREAL_NVP(horizontalFov), CEREAL_NVP(verticalFov),
       CEREAL_NVP(focalLength), CEREAL_NVP(cx), CEREAL_NVP(cy));
  }
};
FOVEA_REPRESENTATION(CameraInfo, 1);
