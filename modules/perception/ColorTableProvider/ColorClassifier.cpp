#include "ColorClassifier.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace {

struct Range {
  double hMin, hMax, sMin, sMax, vMin, vMax;
  bool contains(double h, double s, double v) const {
    const bool hue = hMin <= hMax ? (h >= hMin && h <= hMax) : (h >= hMin || h <= hMax);
    return hue && s >= sMin && s <= sMax && v >= vMin && v <= vMax;
  }
};

// Hue (degrees), saturation and value in [0, 1] of an sRGB colour given in [0, 1].
void hsv(double r, double g, double b, double& h, double& s, double& v) {
  const double max = std::max({r, g, b});
  const double min = std::min({r, g, b});
  const double delta = max - min;
  v = max;
  s = max > 0.0 ? delta / max : 0.0;
  if (delta <= 0.0) {
    h = 0.0;
  } else if (max == r) {
    h = 60.0 * std::fmod((g - b) / delta + 6.0, 6.0);
  } else if (max == g) {
    h = 60.0 * ((b - r) / delta + 2.0);
  } else {
    h = 60.0 * ((r - g) / delta + 4.0);
  }
}

constexpr ColorClass kOrder[] = {ColorClass::black,  ColorClass::white,  ColorClass::green,
                                 ColorClass::orange, ColorClass::yellow, ColorClass::blue};

}  // namespace

ColorClassifier::Ranges ColorClassifier::defaultRanges() {
  // Simulator palette in HSV: carpet (126 deg, 0.71, 0.55), line (-, 0, 1), ball (28, 1, 1),
  // robots (-, 0, 0.08), yellow (52, 0.92, 0.94), blue (224, 0.9, 0.82), and what must stay
  // unknown: the hall background (240, 0.06, 0.71) and the floor beyond the carpet (30, 0.17, 0.47).
  // Margins cover pixel noise of a few levels and the table's 4-level quantisation.
  return {
      {"black", {0.0, 360.0, 0.0, 1.0, 0.0, 0.25}},   {"white", {0.0, 360.0, 0.0, 0.2, 0.8, 1.0}},
      {"green", {90.0, 160.0, 0.35, 1.0, 0.25, 1.0}}, {"orange", {8.0, 40.0, 0.6, 1.0, 0.45, 1.0}},
      {"yellow", {42.0, 70.0, 0.5, 1.0, 0.45, 1.0}},  {"blue", {195.0, 255.0, 0.5, 1.0, 0.3, 1.0}},
  };
}

ColorClassifier::ColorClassifier(const Ranges& ranges) : table_(std::size_t{1} << 18, 0) {
  std::vector<std::pair<ColorClass, Range>> compiled;
  for (const ColorClass c : kOrder) {
    const auto it = ranges.find(colorClassName(c));
    if (it == ranges.end()) continue;
    const auto& v = it->second;
    if (v.size() != 6) {
      throw std::invalid_argument("colour class '" + it->first +
                                  "' needs 6 numbers [hMin, hMax, sMin, sMax, vMin, vMax], got " +
                                  std::to_string(v.size()));
    }
    const bool ok = std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }) && v[0] >= 0.0 &&
                    v[0] <= 360.0 && v[1] >= 0.0 && v[1] <= 360.0 && v[2] >= 0.0 && v[3] <= 1.0 && v[2] <= v[3] &&
                    v[4] >= 0.0 && v[5] <= 1.0 && v[4] <= v[5];
    if (!ok) {
      throw std::invalid_argument(
          "colour class '" + it->first +
          "': hue must lie in [0, 360] degrees, saturation and value in [0, 1] with min <= max");
    }
    compiled.push_back({c, {v[0], v[1], v[2], v[3], v[4], v[5]}});
  }
  for (const auto& [name, values] : ranges) {
    const bool known =
        std::any_of(std::begin(kOrder), std::end(kOrder), [&](ColorClass c) { return name == colorClassName(c); });
    if (!known) {
      throw std::invalid_argument("unknown colour class '" + name +
                                  "' (expected black, white, green, orange, yellow or blue)");
    }
  }
  for (std::size_t b = 0; b < 64; ++b) {
    for (std::size_t g = 0; g < 64; ++g) {
      for (std::size_t r = 0; r < 64; ++r) {
        // Centre of the cell: the six upper bits plus half of the two dropped ones.
        double h = 0.0, s = 0.0, v = 0.0;
        hsv((r * 4 + 1.5) / 255.0, (g * 4 + 1.5) / 255.0, (b * 4 + 1.5) / 255.0, h, s, v);
        for (const auto& [c, range] : compiled) {
          if (range.contains(h, s, v)) {
            table_[b << 12 | g << 6 | r] = static_cast<std::uint8_t>(c);
            break;
          }
        }
      }
    }
  }
}
