#pragma once

#include <array>
#include <cereal/types/array.hpp>
#include <cereal/types/vector.hpp>
#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <utility>
#include <vector>

#include "fovea/Representation.h"

/// The colour classes the vision distinguishes.
enum class ColorClass : std::uint8_t { unknown = 0, green, white, black, orange, yellow, blue };

/// Name of a colour class as YAML, the palette and the debug image use it ("green", ..., "unknown").
inline const char* colorClassName(ColorClass c) {
  switch (c) {
    case ColorClass::green:
      return "green";
    case ColorClass::white:
      return "white";
    case ColorClass::black:
      return "black";
    case ColorClass::orange:
      return "orange";
    case ColorClass::yellow:
      return "yellow";
    case ColorClass::blue:
      return "blue";
    case ColorClass::unknown:
      break;
  }
  return "unknown";
}

/// Field carpet and line markings: what a robot can walk over.
inline bool isFree(ColorClass c) { return c == ColorClass::green || c == ColorClass::white; }
/// The colours of goal posts and landmark poles on fields with coloured goals.
inline bool isLandmark(ColorClass c) { return c == ColorClass::yellow || c == ColorClass::blue; }

/// The colour class of every BGR pixel value (ColorTableProvider), as a lookup table over the
/// upper six bits of each channel, so that classifying a pixel is one memory access, after a
/// per-channel map that adapts the image to the colours the table was calibrated on (the image's
/// white balance and exposure, estimated from its carpet).
struct ColorTable {
  /// ColorClass of each of the 64 x 64 x 64 cells, index (b >> 2) << 12 | (g >> 2) << 6 | (r >> 2);
  /// empty until the provider has compiled it.
  std::vector<std::uint8_t> classes;
  /// Per channel (b, g, r), the value each camera value stands for in the calibrated colours;
  /// the identity unless the provider adapts to the image.
  std::array<std::array<std::uint8_t, 256>, 3> channelMap = identityMap();
  /// The per-channel gains (b, g, r) channelMap applies: calibrated carpet / carpet in this image.
  std::array<double, 3> gains = {1.0, 1.0, 1.0};

  static std::array<std::array<std::uint8_t, 256>, 3> identityMap() {
    std::array<std::array<std::uint8_t, 256>, 3> m{};
    for (auto& channel : m)
      for (std::size_t i = 0; i < 256; ++i) channel[i] = static_cast<std::uint8_t>(i);
    return m;
  }

  ColorClass classify(std::uint8_t b, std::uint8_t g, std::uint8_t r) const {
    return static_cast<ColorClass>(
        classes[(std::size_t{channelMap[0][b]} >> 2 << 12) | (std::size_t{channelMap[1][g]} >> 2 << 6) |
                (std::size_t{channelMap[2][r]} >> 2)]);
  }
  /// Pixel (u, v) = (column, row) of a CV_8UC3 BGR image.
  ColorClass at(const cv::Mat& image, int u, int v) const {
    const std::uint8_t* bgr = image.ptr<std::uint8_t>(v) + 3 * u;
    return classify(bgr[0], bgr[1], bgr[2]);
  }

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(classes), CEREAL_NVP(channelMap), CEREAL_NVP(gains));
  }
};
FOVEA_REPRESENTATION(ColorTable, 2);

/// Lowest row of an object in column u between the last free sample below it (lastFree, -1 if
/// none) and its first sample (firstObject), walking pixel by pixel, so that an object's foot does
/// not depend on the sampling step. The obstacle and landmark perceptors find feet this way.
template <class IsObject>
int lowestObjectRow(const ColorTable& table, const cv::Mat& image, int u, int lastFree, int firstObject,
                    IsObject isObject) {
  if (lastFree < 0) return firstObject;
  for (int v = lastFree - 1; v > firstObject; --v) {
    if (isObject(table.at(image, u, v))) return v;
  }
  return firstObject;
}

/// Extent [first, last] of the pixels for which `is` holds through (u, v) along its row
/// (horizontal) or column, bridging gaps of one pixel (noise) and reaching at most maxLength
/// pixels either way. The ball and landmark perceptors measure their objects this way.
template <class Is>
std::pair<int, int> colorExtent(const ColorTable& table, const cv::Mat& image, int u, int v, bool horizontal,
                                int maxLength, Is is) {
  const int limit = horizontal ? image.cols : image.rows;
  auto at = [&](int k) { return horizontal ? table.at(image, k, v) : table.at(image, u, k); };
  const int origin = horizontal ? u : v;
  int lo = origin, hi = origin;
  for (int k = origin - 1, gap = 0; k >= 0 && origin - k <= maxLength; --k) {
    if (is(at(k))) {
      lo = k;
      gap = 0;
    } else if (++gap > 1) {
      break;
    }
  }
  for (int k = origin + 1, gap = 0; k < limit && k - origin <= maxLength; ++k) {
    if (is(at(k))) {
      hi = k;
      gap = 0;
    } else if (++gap > 1) {
      break;
    }
  }
  return {lo, hi};
}
