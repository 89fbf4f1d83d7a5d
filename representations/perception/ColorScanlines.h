#pragma once

#include <cereal/types/vector.hpp>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fovea/Representation.h"
#include "representations/perception/ColorTable.h"

/// Consecutive samples of one colour class along a scanline.
struct ColorRun {
  ColorClass colour = ColorClass::unknown;  ///< class of every sample of the run
  int bottom = 0;                           ///< px, row of the run's first (lowest) sample
  int top = 0;                              ///< px, row of its last (highest) sample
  int samples = 0;  ///< number of samples: rows bottom, then ColorScanlines::rowStep upwards, up to top

  template <class Archive>
  void serialize(Archive& ar) {
    auto c = static_cast<std::uint8_t>(colour);
    ar(cereal::make_nvp("colour", c), CEREAL_NVP(bottom), CEREAL_NVP(top), CEREAL_NVP(samples));
    colour = c <= static_cast<std::uint8_t>(ColorClass::blue) ? static_cast<ColorClass>(c) : ColorClass::unknown;
  }
};

/// One image column sampled from its bottom row upwards while it still sees the ground, cut into
/// runs of one colour class. What stands beyond the first object is hidden behind it, so the scan
/// stops there; where and why it stopped is part of the scanline.
struct ColorScanline {
  /// Why the scan stopped.
  enum class End : std::uint8_t {
    horizon = 0,    ///< at the horizon or the image top
    carpetEnd = 1,  ///< ColorScanlines::unknownRun unknown samples since the last free one: floor or hall
    obstacle = 2,   ///< ColorScanlines::obstacleRun black samples since the last free one
    /// ColorScanlines::landmarkRun samples of one of yellow and blue since the last free sample or
    /// the last sample of the other of the two
    landmark = 3,
  };

  int u = 0;       ///< px, image column of every sample
  int bottom = 0;  ///< px, row of the first sample (the image bottom for the coarsest columns)
  /// Bottom up; the last run holds the sample the scan stopped at. Free samples (green, white) end
  /// at the top of the last free run: the carpet's far end when the scan ended at carpetEnd.
  std::vector<ColorRun> runs;
  End end = End::horizon;
  /// px, row of the first of the samples that ended the scan for End::obstacle and End::landmark
  /// (the lowest black sample above the last free one, or the lowest of the landmark colour's);
  /// -1 otherwise.
  int objectBottom = -1;

  template <class Archive>
  void serialize(Archive& ar) {
    auto e = static_cast<std::uint8_t>(end);
    ar(CEREAL_NVP(u), CEREAL_NVP(bottom), CEREAL_NVP(runs), cereal::make_nvp("end", e), CEREAL_NVP(objectBottom));
    end = e <= 3 ? static_cast<End>(e) : End::horizon;
  }
};

/// The colour-segmented scanlines of one camera image (ColorScanlineProvider, paper section V-B):
/// the scan grid laid out for the ball, each column's colour runs up to where the ground ends.
/// Perceptors find their objects from the runs and then look at the image's pixels around them.
struct ColorScanlines {
  double time = 0.0;  ///< s, CameraImage timestamp of the image scanned
  /// False if nothing was scanned: no image, one that does not match CameraInfo, an invalid
  /// camera matrix or no ball diameter. Then `scanlines` is empty.
  bool scanned = false;
  /// False if the image was scanned but is implausible (too many black or white samples: lens
  /// covered, camera dark, overexposed); perceptors then report nothing rather than false objects.
  bool plausible = false;
  int columnSpacing = 1;     ///< px, distance between neighbouring columns of the finest level
  int scanlinesPerBall = 1;  ///< columns a ball spans at least wherever it lies on the ground
  int obstacleRun = 1;       ///< black samples since the last free one that end a scanline (End::obstacle)
  /// Samples of one landmark colour that end a scanline (End::landmark); a white post is the same
  /// number of white samples ending a scanline at the horizon.
  int landmarkRun = 1;
  int unknownRun = 1;  ///< unknown samples since the last free one that end a scanline (End::carpetEnd)
  /// px per image row: the step from a sample in this row to the next one up its column.
  std::vector<int> rowStep;
  std::vector<ColorScanline> scanlines;  ///< every scanned column, left to right

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(time), CEREAL_NVP(scanned), CEREAL_NVP(plausible), CEREAL_NVP(columnSpacing),
       CEREAL_NVP(scanlinesPerBall), CEREAL_NVP(obstacleRun), CEREAL_NVP(landmarkRun), CEREAL_NVP(unknownRun),
       CEREAL_NVP(rowStep), CEREAL_NVP(scanlines));
  }
};
FOVEA_REPRESENTATION(ColorScanlines, 1);
