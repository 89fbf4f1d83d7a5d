#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "representations/platform/FieldDimensions.h"

namespace fovea {

class YamlMap;

/// One wall of the hall, named from the field centre: the walls behind the own and the opponent
/// goal, and the walls on the left and right of the field (y > 0 is left).
enum class HallWall : std::uint8_t { own, opponent, left, right };

/// A rectangle in a wall (a door or a window), placed along the wall.
struct WallOpening {
  HallWall wall = HallWall::opponent;
  double position = 0.0;  ///< m, centre along the wall: field y on the goal walls, field x on the side walls
  double width = 1.0;     ///< m
  double bottom = 0.0;    ///< m above the floor
  double top = 2.1;       ///< m above the floor
};

/// A field or scenario file's `lighting:` section (schema in docs/scenarios.md): light from the
/// windows, shadows, the hall around the carpet and what stands in it. Absent: flat light, no
/// hall, images as before the lighting existed.
struct Lighting {
  std::uint64_t seed = 1;   ///< places the people, furniture and white objects
  double brightness = 1.0;  ///< illumination at the field centre in full light, relative to the palette
  /// Share of the light that is diffuse: what a shadow keeps, and the side of an object facing
  /// away from the windows.
  double ambientShare = 0.6;
  /// Relative illumination change across the hall towards the windows: +gradient/2 at the
  /// hall's edge on the light's side, -gradient/2 at the opposite edge.
  double gradient = 0.0;
  double azimuth = 0.0;               ///< rad, field-frame direction the light comes from at time 0
  double elevation = 0.8;             ///< rad, light above the horizon: shadows are height / tan(elevation) long
  double drift = 0.0;                 ///< rad/s, the azimuth's change over time (the sun moving, exaggerated)
  double clouds = 0.0;                ///< relative amplitude of a slow brightness change (period cloudPeriod)
  double cloudPeriod = 30.0;          ///< s
  double patchStrength = 0.0;         ///< relative extra light in the sunlit patch each window throws on the floor
  bool shadows = false;               ///< cast shadows of robots, posts, people and the ball
  double colourTemperature = 6500.0;  ///< K, of the hall's light
  double vignetting = 0.0;            ///< share of the brightness lost in the image corners (radial, squared)
  bool hall = false;                  ///< walls, ceiling, doors and windows around the carpet
  double hallMargin = 2.0;            ///< m from the carpet's edge to the walls
  double hallHeight = 4.0;            ///< m
  FieldColour wallColour{225, 222, 215};
  FieldColour ceilingColour{160, 160, 165};
  FieldColour doorColour{248, 248, 248};
  FieldColour windowColour{255, 255, 250};
  std::vector<WallOpening> doors;
  std::vector<WallOpening> windows;
  int people = 0;        ///< standing between the carpet's edge and the walls
  int furniture = 0;     ///< tables, benches, cabinets between the carpet's edge and the walls
  int whiteObjects = 0;  ///< white boxes (bags, chairs, signs) just beyond the carpet's edge
};

/// Reads parent's `key` section (`lighting:`); every bad value is a ConfigError with
/// file:line:column.
Lighting readLighting(const YamlMap& parent, const std::string& key);

/// The `lighting:` section of a field file, if it has one.
std::optional<Lighting> loadFieldLighting(const std::string& fieldFile);

/// Per-channel gains (b, g, r; green 1) of a camera whose white balance is set for
/// cameraTemperature under light of lightTemperature (K): the colour cast it records.
Eigen::Vector3d colourCast(double lightTemperature, double cameraTemperature);

}  // namespace fovea
