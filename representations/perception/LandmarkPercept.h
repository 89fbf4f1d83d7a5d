#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <cereal/types/string.hpp>
#include <cereal/types/vector.hpp>

#include "fovea/Representation.h"

/// Where a landmark stands as one image showed it; shared by goal posts and poles.
struct LandmarkObservation {
  /// m, robot frame (x forward, y left): the foot point, where the object's axis meets the ground.
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double bearing = 0.0;   ///< rad, direction of the foot point from the robot's x axis, anticlockwise
  double distance = 0.0;  ///< m, ground distance of the foot point from the robot's origin
  /// m^2, covariance of `position` (radial and lateral terms of the camera's angular uncertainty).
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  /// True if the foot was seen on the ground inside the image. False if the object leaves the
  /// image at the bottom: then distance comes from the apparent width and the known diameter,
  /// with a correspondingly wider covariance, and the bearing is the reliable part.
  bool footVisible = false;
  Eigen::Vector2d imageFoot = Eigen::Vector2d::Zero();  ///< px, (column, row) of the lowest point seen
  double imageWidth = 0.0;  ///< px, width of the object at its lowest seen row

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(position), CEREAL_NVP(bearing), CEREAL_NVP(distance), CEREAL_NVP(covariance), CEREAL_NVP(footVisible),
       CEREAL_NVP(imageFoot), CEREAL_NVP(imageWidth));
  }
};

/// A goal post found in the image.
struct GoalPostPercept {
  /// Which post of its goal this is, as seen from the field (FieldGoal::leftPost / rightPost).
  enum class Side : std::uint8_t { unknown = 0, left = 1, right = 2 };

  /// Palette name of the post's colour (FieldDimensions::colours): "yellow", "blue" or "white",
  /// so that it compares directly with FieldGoal::colour.
  std::string colour;
  /// left if the crossbar leaves the post towards the image's right, right if towards the left,
  /// unknown if no crossbar was seen.
  Side side = Side::unknown;
  LandmarkObservation observation;

  template <class Archive>
  void serialize(Archive& ar) {
    auto s = static_cast<std::uint8_t>(side);
    ar(CEREAL_NVP(colour), cereal::make_nvp("side", s), CEREAL_NVP(observation));
    side = s <= 2 ? static_cast<Side>(s) : Side::unknown;  // a corrupt log must not claim a side
  }
};

/// A landmark pole (stacked colour bands) found in the image.
struct PolePercept {
  /// Palette names of the bands seen, bottom up, so that it compares directly with
  /// FieldPole::bands (e.g. yellow-blue-yellow vs blue-yellow-blue).
  std::vector<std::string> bands;
  LandmarkObservation observation;

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(bands), CEREAL_NVP(observation));
  }
};

/// The static landmarks one camera image showed (LandmarkPerceptor).
struct LandmarkPercept {
  double time = 0.0;  ///< s, CameraImage timestamp of the image
  std::vector<GoalPostPercept> goalPosts;  ///< every goal post found, left to right in the image
  std::vector<PolePercept> poles;          ///< every identified landmark pole, left to right in the image

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(time), CEREAL_NVP(goalPosts), CEREAL_NVP(poles));
  }
};
FOVEA_REPRESENTATION(LandmarkPercept, 1);
