// The scan grid and the colour-segmented scanlines of the vision chain (paper section V-B).
//
// Scan grid. The ball is the smallest object, so the grid is laid out for it: at image row v the
// ball (FieldDimensions::ballDiameter) seen on the ground at the row's far end (the smaller of its
// two ends; a row crossing the horizon counts as infinitely far) is D(v) pixels wide, and the
// columns are spaced at most D(v) / minScanlinesPerBall apart, the samples along a column
// D(v) / minSamplesPerBall. Columns sit every minScanlineSpacing pixels; column i's level is the
// largest power of two dividing i (capped so that level * minScanlineSpacing stays within
// maxScanlineSpacing), and a column runs from the lowest row whose required spacing its level
// still meets up to the horizon. So the coarsest columns start at the image bottom and cover the
// robot's surroundings, and the grid gets finer towards the horizon, as the paper describes.
//
// Scanlines. Each column is sampled bottom-up and cut into runs of one colour class. Green and
// white are free (carpet, lines); the scan follows the ground until something else shows: it
// stops at minObstacleRun black samples (an obstacle), minLandmarkRun yellow or blue samples of one
// colour (a goal post or pole), maxUnknownRun unknown samples (the carpet has ended: floor, hall),
// each counted since the last free sample, or at the horizon. What stands behind the first object
// is hidden, and the perceptors only need the ground up to it.
//
// Implausible images are flagged, so that the perceptors give empty percepts rather than false
// ones: more than maxOccupiedShare of the samples black (lens covered, camera dark) or more than
// maxWhiteShare white (overexposed). An invalid camera matrix, a missing image or one that does
// not match CameraInfo leave nothing scanned.

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/GroundProjection.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/ColorTable.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"

struct ColorScanlineProviderParameters {
  int minScanlinesPerBall = 3;    ///< columns a ball must span
  int minSamplesPerBall = 2;      ///< samples along a column a ball must span
  int minScanlineSpacing = 2;     ///< px, finest column spacing
  int maxScanlineSpacing = 32;    ///< px, coarsest column spacing
  int maxSampleStep = 12;         ///< px, largest step along a column
  int minObstacleRun = 3;         ///< occupied samples that end a scanline on an obstacle
  int minLandmarkRun = 2;         ///< yellow or blue samples that end a scanline at a landmark
  int maxUnknownRun = 4;          ///< unknown samples that mean the carpet has ended
  double maxOccupiedShare = 0.9;  ///< share of black samples above which the image is rejected
  double maxWhiteShare = 0.8;     ///< share of white samples above which the image is rejected
};

class ColorScanlineProvider : public fovea::Module<ColorScanlineProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&ColorScanlineProvider::image_).require(&ColorScanlineProvider::info_);
    d.require(&ColorScanlineProvider::matrix_)
        .require(&ColorScanlineProvider::field_)
        .require(&ColorScanlineProvider::table_);
    d.provide(&ColorScanlineProvider::scanlines_);
    d.parameter("minScanlinesPerBall", &Params::minScanlinesPerBall, "scanlines a ball at any distance must span")
        .range(1, 20);
    d.parameter("minSamplesPerBall", &Params::minSamplesPerBall, "samples along a scanline a ball must span")
        .range(1, 20);
    d.parameter("minScanlineSpacing", &Params::minScanlineSpacing, "finest scanline spacing")
        .withUnit("px")
        .range(1, 64);
    d.parameter("maxScanlineSpacing", &Params::maxScanlineSpacing, "coarsest scanline spacing")
        .withUnit("px")
        .range(1, 256);
    d.parameter("maxSampleStep", &Params::maxSampleStep, "largest step between samples on a scanline")
        .withUnit("px")
        .range(1, 64);
    d.parameter("minObstacleRun", &Params::minObstacleRun,
                "occupied (black) samples that end a scanline on an obstacle")
        .range(1, 50);
    d.parameter(
         "minLandmarkRun", &Params::minLandmarkRun,
         "yellow or blue samples that end a scanline at a goal post or pole (and white ones at the horizon that make a "
         "white post)")
        .range(1, 50);
    d.parameter("maxUnknownRun", &Params::maxUnknownRun, "unknown samples after which the carpet has ended")
        .range(1, 50);
    d.parameter("maxOccupiedShare", &Params::maxOccupiedShare,
                "share of black samples above which the image is rejected")
        .range(0.0, 1.0);
    d.parameter("maxWhiteShare", &Params::maxWhiteShare,
                "share of white samples above which the image is rejected (overexposed)")
        .range(0.0, 1.0);
  }

  void initialize() override {
    if (params.minScanlineSpacing > params.maxScanlineSpacing) {
      throw std::invalid_argument("minScanlineSpacing must not exceed maxScanlineSpacing");
    }
  }

  void update() override {
    const CameraImage& img = *image_;
    ColorScanlines& out = *scanlines_;
    out.time = img.timestamp;
    out.scanned = out.plausible = false;
    out.columnSpacing = params.minScanlineSpacing;
    out.scanlinesPerBall = params.minScanlinesPerBall;
    out.obstacleRun = params.minObstacleRun;
    out.landmarkRun = params.minLandmarkRun;
    out.unknownRun = params.maxUnknownRun;
    if (img.image.empty() || img.image.type() != CV_8UC3 || img.image.cols != info_->width ||
        img.image.rows != info_->height || !matrix_->valid || !(field_->ballDiameter > 0.0)) {
      out.scanlines.clear();
      return;
    }
    try {
      camera_ = fovea::CameraModel(info_->width, info_->height, info_->horizontalFov);
    } catch (const std::invalid_argument&) {
      out.scanlines.clear();
      return;
    }
    buildGrid(out.rowStep);
    scan(img.image, out);
    out.scanned = true;
    const double total = std::max<double>(1.0, static_cast<double>(samples_));
    out.plausible = samples_ > 0 && blackSamples_ / total <= params.maxOccupiedShare &&
                    whiteSamples_ / total <= params.maxWhiteShare;
  }

 private:
  struct Column {
    int u;       // px, image column
    int bottom;  // px, row the scan starts at
  };

  // Per-row sampling step and, per column level, the lowest row the column starts at.
  void buildGrid(std::vector<int>& rowStep) {
    const fovea::Pose3& pose = matrix_->cameraInRobot;
    const double ball = field_->ballDiameter;
    const int width = camera_.width();
    const int height = camera_.height();
    const int s0 = params.minScanlineSpacing;
    int maxLevel = 1;
    while (maxLevel * 2 * s0 <= params.maxScanlineSpacing) maxLevel *= 2;
    rowStep.assign(static_cast<std::size_t>(height), 1);
    rowLevel_.assign(static_cast<std::size_t>(height), 0);  // 0: above the horizon at the centre
    for (int v = 0; v < height; ++v) {
      // A row maps to a straight line on the ball-centre plane, along which the distance to the
      // camera is convex: the smallest ball of the row is at one of its ends (about 19 % smaller
      // than in the centre at 65 deg of field of view). A row that crosses the horizon has balls
      // down to no size at all and gets the finest spacing.
      const double left = fovea::apparentDiameter(camera_, pose, {0.5, v + 0.5}, ball, 0.5 * ball);
      const double right = fovea::apparentDiameter(camera_, pose, {width - 0.5, v + 0.5}, ball, 0.5 * ball);
      if (left <= 0.0 && right <= 0.0 &&
          fovea::apparentDiameter(camera_, pose, {0.5 * width, v + 0.5}, ball, 0.5 * ball) <= 0.0) {
        continue;
      }
      const double d = left > 0.0 && right > 0.0 ? std::min(left, right) : 0.0;
      rowStep[v] = std::clamp(static_cast<int>(d / params.minSamplesPerBall), 1, params.maxSampleStep);
      const double spacing = d / params.minScanlinesPerBall;
      int level = 1;
      while (level < maxLevel && 2 * level * s0 <= spacing) level *= 2;
      rowLevel_[v] = level;
    }
    // A column of level k runs from the lowest row whose level is at most k; levels grow
    // towards the image bottom, so scan from the bottom for the first row that allows k.
    levelBottom_.assign(static_cast<std::size_t>(maxLevel + 1), -1);
    for (int k = 1; k <= maxLevel; k *= 2) {
      if (k == maxLevel) {
        levelBottom_[k] = height - 1;
        continue;
      }
      for (int v = height - 1; v >= 0; --v) {
        if (rowLevel_[v] > 0 && rowLevel_[v] <= k) {
          levelBottom_[k] = v;
          break;
        }
      }
    }
    columns_.clear();
    for (int i = 0; i * s0 < width; ++i) {
      int level = maxLevel;
      if (i != 0) {
        level = 1;
        while (level < maxLevel && i % (2 * level) == 0) level *= 2;
      }
      if (levelBottom_[level] >= 0) columns_.push_back({i * s0 + s0 / 2, levelBottom_[level]});
    }
  }

  void scan(const cv::Mat& image, ColorScanlines& out) {
    samples_ = blackSamples_ = whiteSamples_ = 0;
    const ColorTable& table = *table_;
    const fovea::HorizonLine horizon = camera_.horizon(matrix_->cameraInRobot);
    // Last image's scanlines are overwritten in place, so that their run vectors keep their memory.
    out.scanlines.resize(columns_.size());
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      const auto [u, bottom] = columns_[i];
      ColorScanline& s = out.scanlines[i];
      s.u = u;
      s.bottom = bottom;
      s.runs.clear();
      s.end = ColorScanline::End::horizon;
      s.objectBottom = -1;
      const double uc = u + 0.5;
      int occRun = 0, occFirst = -1;
      int colRun = 0, colFirst = -1;
      ColorClass colClass = ColorClass::unknown;
      int unkRun = 0;
      for (int v = bottom; v >= 0; v -= out.rowStep[v]) {
        if (!horizon.belowHorizon(uc, v + 0.5)) break;
        const ColorClass c = table.at(image, u, v);
        ++samples_;
        if (s.runs.empty() || s.runs.back().colour != c) {
          s.runs.push_back({c, v, v, 1});
        } else {
          s.runs.back().top = v;
          ++s.runs.back().samples;
        }
        if (isFree(c)) {
          if (c == ColorClass::white) ++whiteSamples_;
          occRun = colRun = unkRun = 0;
          continue;
        }
        if (c == ColorClass::black) {
          ++blackSamples_;
          if (occRun++ == 0) occFirst = v;
          if (occRun >= params.minObstacleRun) {
            s.end = ColorScanline::End::obstacle;
            s.objectBottom = occFirst;
            break;
          }
          continue;
        }
        if (isLandmark(c)) {
          if (colRun == 0 || c != colClass) {
            colRun = 0;
            colFirst = v;
            colClass = c;
          }
          if (++colRun >= params.minLandmarkRun) {
            s.end = ColorScanline::End::landmark;
            s.objectBottom = colFirst;
            break;
          }
          continue;
        }
        if (c == ColorClass::orange) continue;
        if (++unkRun >= params.maxUnknownRun) {
          s.end = ColorScanline::End::carpetEnd;
          break;
        }
      }
    }
  }

  fovea::In<CameraImage> image_;
  fovea::In<CameraInfo> info_;
  fovea::In<CameraMatrix> matrix_;
  fovea::In<FieldDimensions> field_;
  fovea::In<ColorTable> table_;
  fovea::Out<ColorScanlines> scanlines_;
  fovea::CameraModel camera_;
  std::vector<int> rowLevel_;
  std::vector<int> levelBottom_;
  std::vector<Column> columns_;
  std::size_t samples_ = 0;
  std::size_t blackSamples_ = 0;
  std::size_t whiteSamples_ = 0;
};

FOVEA_MODULE(ColorScanlineProvider,
             "Scan grid laid out for the ball and colour-segmented scanlines up to where the ground ends")
