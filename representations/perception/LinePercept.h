#pragma once

#include <Eigen/Core>
#include <cereal/types/vector.hpp>
#include <cstdint>
#include <vector>

#include "fovea/Representation.h"

/// A straight piece of white field line seen in one image, fitted on the ground.
struct LineSegment {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  ///< m, robot frame (x forward, y left), one end on the line's centre
  Eigen::Vector2d to = Eigen::Vector2d::Zero();    ///< m, robot frame, the other end
  /// m^2, covariance of `from` and of `to` from the camera's angular uncertainty (projection).
  Eigen::Matrix2d fromCovariance = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d toCovariance = Eigen::Matrix2d::Identity();
  Eigen::Vector2d imageFrom = Eigen::Vector2d::Zero();  ///< px, (column, row) of `from` in the image
  Eigen::Vector2d imageTo = Eigen::Vector2d::Zero();    ///< px, of `to`
  int spots = 0;                                        ///< line crossings (scanline spans) the segment was fitted to

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(from), CEREAL_NVP(to), CEREAL_NVP(fromCovariance), CEREAL_NVP(toCovariance), CEREAL_NVP(imageFrom),
       CEREAL_NVP(imageTo), CEREAL_NVP(spots));
  }
};

/// Where two seen segments meet at about a right angle.
struct LineIntersection {
  /// L: both segments end there (a corner); T: one ends on the other's middle; X: they cross.
  enum class Type : std::uint8_t { L = 0, T = 1, X = 2 };

  Type type = Type::L;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();        ///< m, robot frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< m^2, from the projection
  /// rad, robot frame, anticlockwise from x: for L the bisector pointing into the corner's
  /// opening, for T the stem pointing away from the bar, for X one of the two lines (mod pi/2).
  double orientation = 0.0;
  int first = 0;   ///< index into LinePercept::segments (for T: the bar)
  int second = 0;  ///< index into LinePercept::segments (for T: the stem)

  template <class Archive>
  void serialize(Archive& ar) {
    auto t = static_cast<std::uint8_t>(type);
    ar(cereal::make_nvp("type", t), CEREAL_NVP(position), CEREAL_NVP(covariance), CEREAL_NVP(orientation),
       CEREAL_NVP(first), CEREAL_NVP(second));
    type = t <= 2 ? static_cast<Type>(t) : Type::L;
  }
};

/// The centre circle, fitted to the curved white spots of one image.
struct CircleObservation {
  bool seen = false;                                         ///< false: no circle in this image
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();          ///< m, robot frame
  double radius = 0.0;                                       ///< m, to the line's centre
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< m^2, of `centre`
  int spots = 0;                                             ///< line crossings on the circle

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(seen), CEREAL_NVP(centre), CEREAL_NVP(radius), CEREAL_NVP(covariance), CEREAL_NVP(spots));
  }
};

/// A painted cross (penalty mark; the centre mark too when no circle around it was seen).
struct MarkObservation {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();        ///< m, robot frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< m^2, from the projection

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(position), CEREAL_NVP(covariance));
  }
};

/// The field markings one camera image showed (LinePerceptor), all on the field side of the
/// FieldBoundary.
struct LinePercept {
  double time = 0.0;                            ///< s, CameraImage timestamp of the image
  std::vector<LineSegment> segments;            ///< straight line pieces
  std::vector<LineIntersection> intersections;  ///< L, T and X between segments
  CircleObservation circle;                     ///< the centre circle, if seen
  std::vector<MarkObservation> penaltyMarks;    ///< painted crosses

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(time), CEREAL_NVP(segments), CEREAL_NVP(intersections), CEREAL_NVP(circle), CEREAL_NVP(penaltyMarks));
  }
};
FOVEA_REPRESENTATION(LinePercept, 1);
