#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fovea/Representation.h"

/// An sRGB colour, 0-255 per channel.
struct FieldColour {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(r), CEREAL_NVP(g), CEREAL_NVP(b));
  }
};

/// A straight field line, between the centres of its two ends.
struct FieldLine {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  ///< m, field frame
  Eigen::Vector2d to = Eigen::Vector2d::Zero();    ///< m, field frame

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(from), CEREAL_NVP(to));
  }
};

/// A painted cross (centre mark, penalty marks): two strokes of the line width, crossing at the position.
struct FieldMark {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame
  double size = 0.1;                                   ///< m, length of each stroke

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(position), CEREAL_NVP(size));
  }
};

/// One goal: two posts on the goal line, a crossbar, and a frame `depth` behind the line.
struct FieldGoal {
  std::string colour;  ///< palette name (FieldDimensions::colours) of posts and crossbar
  bool opponent = false;  ///< true for the goal at +x, the one the own team attacks
  Eigen::Vector2d leftPost = Eigen::Vector2d::Zero();   ///< m, post centre, field frame; left as seen from the field centre
  Eigen::Vector2d rightPost = Eigen::Vector2d::Zero();  ///< m, post centre, field frame
  double postDiameter = 0.1;    ///< m, posts and crossbar
  double crossbarHeight = 0.9;  ///< m, top of the crossbar above the ground
  double depth = 0.5;           ///< m, from the goal line to the back of the goal

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(colour), CEREAL_NVP(opponent), CEREAL_NVP(leftPost), CEREAL_NVP(rightPost),
       CEREAL_NVP(postDiameter), CEREAL_NVP(crossbarHeight), CEREAL_NVP(depth));
  }
};

/// A landmark pole: a cylinder of stacked colour bands standing on the ground.
struct FieldPole {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, pole axis, field frame
  double diameter = 0.2;       ///< m
  double baseHeight = 0.0;     ///< m, height of the lowest band's bottom (a white base below it, if any)
  double bandHeight = 0.2;     ///< m, height of each band
  std::vector<std::string> bands;  ///< palette names from the bottom up

  double height() const { return baseHeight + bandHeight * static_cast<double>(bands.size()); }  ///< m

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(position), CEREAL_NVP(diameter), CEREAL_NVP(baseHeight), CEREAL_NVP(bandHeight), CEREAL_NVP(bands));
  }
};

/// A static obstacle the field file declares (a pole standing on the carpet).
struct FieldObstacle {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame
  double radius = 0.1;  ///< m
  double height = 0.9;  ///< m

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(position), CEREAL_NVP(radius), CEREAL_NVP(height));
  }
};

/// Everything about the field, loaded from configs/fields/*.yaml. Field frame: origin at the
/// centre mark, x towards the opponent goal, y to the left, z up. Lengths are between line
/// centres.
struct FieldDimensions {
  std::string name;              ///< e.g. "kidsize-2011"
  double length = 6.0;           ///< m, between the goal line centres
  double width = 4.0;            ///< m, between the touch line centres
  double lineWidth = 0.05;       ///< m
  double borderStripWidth = 0.7; ///< m, carpet beyond the outer lines on every side
  double centreCircleDiameter = 1.2;  ///< m, to the line centre
  double goalAreaLength = 0.6;   ///< m, from the goal line into the field (0: no goal area)
  double goalAreaWidth = 2.2;    ///< m, across the field
  double penaltyAreaLength = 0.0;  ///< m (0: no penalty area)
  double penaltyAreaWidth = 0.0;   ///< m
  double penaltyMarkDistance = 1.8;  ///< m, from the goal line
  double ballDiameter = 0.065;   ///< m
  double ballRollingDeceleration = 0.4;  ///< m/s^2, friction of the carpet on a rolling ball
  double ballRestitution = 0.3;  ///< share of the speed a ball keeps when it bounces off the carpet's edge

  std::vector<FieldLine> lines;   ///< every straight line, derived from the dimensions above
  std::vector<FieldMark> marks;   ///< centre and penalty marks
  std::vector<FieldGoal> goals;   ///< own goal (-x) first, then the opponent goal (+x)
  std::vector<FieldPole> poles;   ///< landmark poles
  std::vector<FieldObstacle> obstacles;  ///< static obstacles on the carpet
  /// Colour names used by goals and poles plus `carpet`, `line`, `ball`, `robot`, `background`.
  std::map<std::string, FieldColour> colours;

  double carpetHalfLength() const { return 0.5 * length + borderStripWidth; }  ///< m
  double carpetHalfWidth() const { return 0.5 * width + borderStripWidth; }    ///< m
  FieldColour colour(const std::string& name) const {
    const auto it = colours.find(name);
    return it == colours.end() ? FieldColour{} : it->second;
  }

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(name), CEREAL_NVP(length), CEREAL_NVP(width), CEREAL_NVP(lineWidth), CEREAL_NVP(borderStripWidth),
       CEREAL_NVP(centreCircleDiameter), CEREAL_NVP(goalAreaLength), CEREAL_NVP(goalAreaWidth),
       CEREAL_NVP(penaltyAreaLength), CEREAL_NVP(penaltyAreaWidth), CEREAL_NVP(penaltyMarkDistance),
       CEREAL_NVP(ballDiameter), CEREAL_NVP(ballRollingDeceleration), CEREAL_NVP(ballRestitution), CEREAL_NVP(lines),
       CEREAL_NVP(marks), CEREAL_NVP(goals), CEREAL_NVP(poles), CEREAL_NVP(obstacles), CEREAL_NVP(colours));
  }
};
FOVEA_REPRESENTATION(FieldDimensions, 1);
