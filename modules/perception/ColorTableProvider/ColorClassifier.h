#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "representations/perception/ColorTable.h"

/// Classifies BGR pixels by a lookup table of 64 x 64 x 64 cells (the upper six bits of each
/// channel) compiled from HSV ranges, so a team recalibrates in the YAML file instead of the code.
/// A range is [hMin, hMax, sMin, sMax, vMin, vMax]: hue in degrees [0, 360] (hMin > hMax wraps
/// through red), saturation and value in [0, 1]. Classes are tried in the fixed order black,
/// white, green, orange, yellow, blue; the first whose range holds the cell's centre colour wins.
class ColorClassifier {
 public:
  using Ranges = std::map<std::string, std::vector<double>>;

  /// Ranges that fit the simulator's palette (configs/fields/*.yaml) with its pixel noise.
  static Ranges defaultRanges();

  ColorClassifier() : ColorClassifier(defaultRanges()) {}
  /// Throws std::invalid_argument naming the class for an unknown class name, a range without
  /// six numbers, or numbers outside [0, 360] / [0, 1].
  explicit ColorClassifier(const Ranges& ranges);

  ColorClass classify(std::uint8_t b, std::uint8_t g, std::uint8_t r) const {
    return static_cast<ColorClass>(
        table_[(std::size_t{b} >> 2 << 12) | (std::size_t{g} >> 2 << 6) | (std::size_t{r} >> 2)]);
  }
  /// The compiled table, as ColorTable::classes holds it.
  const std::vector<std::uint8_t>& table() const { return table_; }

 private:
  std::vector<std::uint8_t> table_;
};
