#pragma once

#include <Eigen/Core>
#include <cereal/types/vector.hpp>
#include <vector>

#include "fovea/Representation.h"

/// One vertical image scanline of the obstacle detection, from the bottom of the image upwards,
/// with its start and end both in the image and projected onto the ground.
///
/// The obstacle's foot lies on the ground between groundNear and groundEnd. Where the foot is
/// seen the two are the same point. Where the obstacle already fills the image's bottom row
/// (footBelowImage), the foot is below the image: groundEnd is the bottom row's ground point, the
/// farthest the foot can be, and groundNear the nearest, where the line of sight's ground trace
/// leaves the robot's own body. Only the interval is observed, not a point in it.
struct ObstacleScanline {
  Eigen::Vector2d imageStart = Eigen::Vector2d::Zero();   ///< px, (column, row) where the scan started
  Eigen::Vector2d imageEnd = Eigen::Vector2d::Zero();     ///< px, where it stopped
  Eigen::Vector2d groundStart = Eigen::Vector2d::Zero();  ///< m, robot frame (x forward, y left), on the ground
  Eigen::Vector2d groundEnd = Eigen::Vector2d::Zero();    ///< m, robot frame, on the ground
  bool endsOnObstacle = false;  ///< true if the scan stopped at an obstacle's foot, false at the image edge or horizon
  /// true if the obstacle fills the image's bottom row (imageStart = imageEnd there): its foot is
  /// somewhere between groundNear and groundEnd, and no ground along the scanline was seen free.
  bool footBelowImage = false;
  /// m, robot frame, on the ground: the nearest point the foot can lie at (groundEnd unless
  /// footBelowImage).
  Eigen::Vector2d groundNear = Eigen::Vector2d::Zero();
  /// m^2, covariance of groundEnd in the robot frame from the camera's angular uncertainty.
  Eigen::Matrix2d endCovariance = Eigen::Matrix2d::Zero();

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(imageStart), CEREAL_NVP(imageEnd), CEREAL_NVP(groundStart), CEREAL_NVP(groundEnd),
       CEREAL_NVP(endsOnObstacle), CEREAL_NVP(footBelowImage), CEREAL_NVP(groundNear), CEREAL_NVP(endCovariance));
  }
};

/// What the obstacle detection saw in one camera image (ObstaclePerceptor).
struct ObstaclePercept {
  double time = 0.0;                        ///< s, FrameInfo time at which the image was taken
  std::vector<ObstacleScanline> scanlines;  ///< every processed scanline whose start lies on the ground

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(time), CEREAL_NVP(scanlines));
  }
};
FOVEA_REPRESENTATION(ObstaclePercept, 2);
