// Colour- and scanline-based vision (paper section V-B, Fig. 3 (b)): obstacles, ball, landmarks.
//
// Scan grid. The ball is the smallest object, so the grid is laid out for it: at image row v the
// ball (FieldDimensions::ballDiameter) seen on the ground at the row's far end (the smaller of its
// two ends; a row crossing the horizon counts as infinitely far) is D(v) pixels wide, and the columns are spaced at most D(v) / minScanlinesPerBall apart, the samples along a
// column D(v) / minSamplesPerBall. Columns sit every minScanlineSpacing pixels; column i's level
// is the largest power of two dividing i (capped so that level * minScanlineSpacing stays within
// maxScanlineSpacing), and a column runs from the lowest row whose required spacing its level
// still meets up to the horizon. So the coarsest columns start at the image bottom and cover the
// robot's surroundings, and the grid gets finer towards the horizon, as the paper describes.
//
// Scanlines. Each column is sampled bottom-up. Green and white samples are free; black is
// occupied; yellow and blue belong to goals and poles; orange to the ball; anything else is
// unknown. A scanline ends
//  - on an obstacle at the first run of minObstacleRun occupied samples: its end is the foot, the
//    lowest black pixel found by walking pixel by pixel from the last free sample (a column that
//    meets the obstacle's steep side instead of its foot ends free at its last carpet sample);
//  - free at the foot of a goal post or pole (minLandmarkRun yellow or blue samples): the space
//    behind it is hidden, and static obstacles have their own map;
//  - free where the carpet ends (maxUnknownRun unknown samples: floor, hall) or at the horizon.
// Only scanlines that start on the ground (a free first sample) are reported, except coarsest
// ones that start at the image bottom already on black: an obstacle at the robot's feet.
//
// Ball. Orange samples seed a region grow (row, then column through the row's centre, then the row
// through the column's centre); the box is accepted if its size is within [minBallSizeRatio,
// maxBallSizeRatio] of the ball's expected size at that pixel, and the largest accepted one is
// the ball, projected through its centre onto the plane at ball-radius height.
//
// Landmarks. Scanlines that ended at yellow or blue are grouped by column, whatever colour each
// met first; from the group's lowest foot the object is followed down through all its bands to
// its foot and then up pixel by pixel, split into colour bands. Two or more alternating bands are
// a landmark pole (bands bottom up identify it); one band taller than minGoalPostHeight (or
// leaving the image at the top) is a goal post. On fields with white goals, a white run that
// lasts up to the horizon is a post standing up from the ground (markings end with the carpet);
// it is followed along the image of the vertical through it, which leans with the camera's pitch.
// Detections whose columns overlap are one object; the most complete is kept. A post's side comes
// from the order of two same-coloured posts as far apart as a goal's, else from the crossbar's
// direction near its top.
//
// Implausible images give empty percepts rather than false ones: more than maxOccupiedShare of
// the samples black (lens covered, camera dark) or more than maxWhiteShare white (overexposed).
// An invalid camera matrix, a missing image or one that does not match CameraInfo do the same.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "ColorClassifier.h"
#include "fovea/Module.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/Gaussian2.h"
#include "fovea/math/GroundProjection.h"
#include "representations/perception/BallPercept.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/perception/VisionDebugImage.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"

struct ScanlineVisionParameters {
  int minScanlinesPerBall = 3;       ///< columns a ball must span
  int minSamplesPerBall = 2;         ///< samples along a column a ball must span
  int minScanlineSpacing = 2;        ///< px, finest column spacing
  int maxScanlineSpacing = 32;       ///< px, coarsest column spacing
  int maxSampleStep = 12;            ///< px, largest step along a column
  int minObstacleRun = 3;            ///< occupied samples that end a scanline on an obstacle
  int minLandmarkRun = 2;            ///< yellow or blue samples that end a scanline at a landmark
  int maxUnknownRun = 4;             ///< unknown samples that mean the carpet has ended
  double minBallSizeRatio = 0.5;     ///< smallest accepted measured / expected ball diameter
  double maxBallSizeRatio = 1.8;     ///< largest accepted measured / expected ball diameter
  double minGoalPostHeight = 0.35;   ///< m of one colour that make a goal post rather than a band
  double maxOccupiedShare = 0.9;     ///< share of black samples above which the image is rejected
  double maxWhiteShare = 0.8;        ///< share of white samples above which the image is rejected
  bool debugImage = false;           ///< draw VisionDebugImage
  std::map<std::string, std::vector<double>> colors = ColorClassifier::defaultRanges();  ///< HSV ranges
};

namespace {

bool isFree(ColorClass c) { return c == ColorClass::green || c == ColorClass::white; }
bool isLandmark(ColorClass c) { return c == ColorClass::yellow || c == ColorClass::blue; }

struct LandmarkFoot {
  int column = 0;   // px
  int footRow = 0;  // px, lowest landmark-coloured pixel
  ColorClass colour = ColorClass::unknown;
  bool startedOnGround = false;
};

struct BallCandidate {
  double u = 0.0, v = 0.0;  // px, centre
  double diameter = 0.0;    // px
};

}  // namespace

class ScanlineVision : public fovea::Module<ScanlineVisionParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&ScanlineVision::cameraImage_).require(&ScanlineVision::info_).require(&ScanlineVision::matrix_).require(&ScanlineVision::field_);
    d.provide(&ScanlineVision::obstacles_).provide(&ScanlineVision::ball_).provide(&ScanlineVision::landmarks_).provide(&ScanlineVision::debug_);
    d.parameter("minScanlinesPerBall", &Params::minScanlinesPerBall, "scanlines a ball at any distance must span").range(1, 20);
    d.parameter("minSamplesPerBall", &Params::minSamplesPerBall, "samples along a scanline a ball must span").range(1, 20);
    d.parameter("minScanlineSpacing", &Params::minScanlineSpacing, "finest scanline spacing").withUnit("px").range(1, 64);
    d.parameter("maxScanlineSpacing", &Params::maxScanlineSpacing, "coarsest scanline spacing").withUnit("px").range(1, 256);
    d.parameter("maxSampleStep", &Params::maxSampleStep, "largest step between samples on a scanline").withUnit("px").range(1, 64);
    d.parameter("minObstacleRun", &Params::minObstacleRun, "occupied (black) samples that end a scanline on an obstacle").range(1, 50);
    d.parameter("minLandmarkRun", &Params::minLandmarkRun, "yellow or blue samples that end a scanline at a goal post or pole").range(1, 50);
    d.parameter("maxUnknownRun", &Params::maxUnknownRun, "unknown samples after which the carpet has ended").range(1, 50);
    d.parameter("minBallSizeRatio", &Params::minBallSizeRatio, "smallest accepted measured / expected ball diameter").range(0.05, 1.0);
    d.parameter("maxBallSizeRatio", &Params::maxBallSizeRatio, "largest accepted measured / expected ball diameter").range(1.0, 10.0);
    d.parameter("minGoalPostHeight", &Params::minGoalPostHeight, "height of one colour that makes a goal post").withUnit("m").range(0.0, 5.0);
    d.parameter("maxOccupiedShare", &Params::maxOccupiedShare, "share of black samples above which the image is rejected").range(0.0, 1.0);
    d.parameter("maxWhiteShare", &Params::maxWhiteShare, "share of white samples above which the image is rejected (overexposed)").range(0.0, 1.0);
    d.parameter("debugImage", &Params::debugImage, "draw the scan grid, samples and percepts into VisionDebugImage");
    d.parameter("colors", &Params::colors,
                "HSV range per colour class (black, white, green, orange, yellow, blue): [hMin, hMax] deg, [sMin, sMax], [vMin, vMax]");
  }

  void initialize() override {
    if (params.minScanlineSpacing > params.maxScanlineSpacing) {
      throw std::invalid_argument("minScanlineSpacing must not exceed maxScanlineSpacing");
    }
    classifier_ = ColorClassifier(params.colors);
  }

  void update() override {
    const auto& img = *cameraImage_;
    const auto& info = *info_;
    const auto& matrix = *matrix_;
    const auto& field = *field_;
    auto& obstacles = *obstacles_;
    auto& ball = *ball_;
    auto& landmarks = *landmarks_;
    auto& debug = *debug_;
    obstacles = ObstaclePercept{};
    obstacles.time = img.timestamp;
    ball = BallPercept{};
    ball.time = img.timestamp;
    landmarks = LandmarkPercept{};
    landmarks.time = img.timestamp;
    debug.timestamp = img.timestamp;
    debugSamples_.clear();
    if (params.debugImage) {
      debug.image = img.image.empty() ? cv::Mat() : img.image.clone();
    } else {
      debug.image.release();
    }

    if (img.image.empty() || img.image.type() != CV_8UC3 || img.image.cols != info.width || img.image.rows != info.height ||
        !matrix.valid || !(field.ballDiameter > 0.0)) {
      return;
    }
    if (!updateCamera(info)) return;
    image_ = &img.image;
    pose_ = matrix.cameraInRobot;
    sigmaTilt_ = matrix.sigmaTilt;
    sigmaPan_ = matrix.sigmaPan;
    ballDiameter_ = field.ballDiameter;
    whiteGoals_ = std::any_of(field.goals.begin(), field.goals.end(), [](const FieldGoal& g) { return g.colour == "white"; });

    buildGrid();
    std::vector<ObstacleScanline> scanlines;
    scan(scanlines);
    const double total = std::max<double>(1.0, static_cast<double>(samples_));
    const bool plausible = samples_ > 0 && blackSamples_ / total <= params.maxOccupiedShare &&
                           whiteSamples_ / total <= params.maxWhiteShare;
    if (plausible) {
      obstacles.scanlines = std::move(scanlines);
      detectBall(ball);
      detectLandmarks(field, landmarks);
    }
    if (params.debugImage && !debug.image.empty()) drawDebug(debug.image, obstacles, ball, landmarks, plausible);
  }

 private:
  fovea::In<CameraImage> cameraImage_;
  fovea::In<CameraInfo> info_;
  fovea::In<CameraMatrix> matrix_;
  fovea::In<FieldDimensions> field_;
  fovea::Out<ObstaclePercept> obstacles_;
  fovea::Out<BallPercept> ball_;
  fovea::Out<LandmarkPercept> landmarks_;
  fovea::Out<VisionDebugImage> debug_;

  bool updateCamera(const CameraInfo& info) {
    if (camera_ && camera_->width() == info.width && camera_->height() == info.height &&
        camera_->horizontalFov() == info.horizontalFov) {
      return true;
    }
    try {
      camera_ = fovea::CameraModel(info.width, info.height, info.horizontalFov);
    } catch (const std::invalid_argument&) {
      camera_.reset();
      return false;
    }
    return true;
  }

  ColorClass classAt(int u, int v) const { return classifier_.classify(image_->ptr<std::uint8_t>(v) + 3 * u); }

  // Per-row sampling step and, per column level, the lowest row the column starts at.
  void buildGrid() {
    const int width = camera_->width();
    const int height = camera_->height();
    const int s0 = params.minScanlineSpacing;
    maxLevel_ = 1;
    while (maxLevel_ * 2 * s0 <= params.maxScanlineSpacing) maxLevel_ *= 2;
    rowStep_.assign(static_cast<std::size_t>(height), 1);
    std::vector<int> rowLevel(static_cast<std::size_t>(height), 0);  // 0: above the horizon at the centre
    for (int v = 0; v < height; ++v) {
      // A row maps to a straight line on the ball-centre plane, along which the distance to the
      // camera is convex: the smallest ball of the row is at one of its ends (about 19 % smaller
      // than in the centre at 65 deg of field of view). A row that crosses the horizon has balls
      // down to no size at all and gets the finest spacing.
      const double left = fovea::apparentDiameter(*camera_, pose_, {0.5, v + 0.5}, ballDiameter_, 0.5 * ballDiameter_);
      const double right = fovea::apparentDiameter(*camera_, pose_, {width - 0.5, v + 0.5}, ballDiameter_, 0.5 * ballDiameter_);
      if (left <= 0.0 && right <= 0.0 &&
          fovea::apparentDiameter(*camera_, pose_, {0.5 * width, v + 0.5}, ballDiameter_, 0.5 * ballDiameter_) <= 0.0) {
        continue;
      }
      const double d = left > 0.0 && right > 0.0 ? std::min(left, right) : 0.0;
      rowStep_[v] = std::clamp(static_cast<int>(d / params.minSamplesPerBall), 1, params.maxSampleStep);
      const double spacing = d / params.minScanlinesPerBall;
      int level = 1;
      while (level < maxLevel_ && 2 * level * s0 <= spacing) level *= 2;
      rowLevel[v] = level;
    }
    // A column of level k runs from the lowest row whose level is at most k; levels grow
    // towards the image bottom, so scan from the bottom for the first row that allows k.
    levelBottom_.assign(static_cast<std::size_t>(maxLevel_ + 1), -1);
    for (int k = 1; k <= maxLevel_; k *= 2) {
      if (k == maxLevel_) {
        levelBottom_[k] = height - 1;
        continue;
      }
      for (int v = height - 1; v >= 0; --v) {
        if (rowLevel[v] > 0 && rowLevel[v] <= k) {
          levelBottom_[k] = v;
          break;
        }
      }
    }
    columns_.clear();
    for (int i = 0; i * s0 < width; ++i) {
      int level = maxLevel_;
      if (i != 0) {
        level = 1;
        while (level < maxLevel_ && i % (2 * level) == 0) level *= 2;
      }
      if (levelBottom_[level] >= 0) columns_.push_back({i * s0 + s0 / 2, levelBottom_[level]});
    }
  }

  void scan(std::vector<ObstacleScanline>& out) {
    samples_ = blackSamples_ = whiteSamples_ = 0;
    orangeHits_.clear();
    landmarkFeet_.clear();
    whiteTops_.clear();
    const fovea::HorizonLine horizon = camera_->horizon(pose_);
    const int height = camera_->height();
    for (const auto& [u, bottom] : columns_) {
      const double uc = u + 0.5;
      int lastFree = -1;
      int firstFree = -1;
      int occRun = 0, occFirst = -1;
      int colRun = 0, colFirst = -1;
      ColorClass colClass = ColorClass::unknown;
      int unkRun = 0;
      int whiteRun = 0, whiteFirst = -1;
      bool obstacle = false;
      int footRow = -1;
      for (int v = bottom; v >= 0; v -= rowStep_[v]) {
        if (!horizon.belowHorizon(uc, v + 0.5)) break;
        const ColorClass c = classAt(u, v);
        ++samples_;
        if (params.debugImage) debugSamples_.push_back({u, v, static_cast<int>(c)});
        if (c == ColorClass::white) {
          if (whiteRun++ == 0) whiteFirst = v;
        } else {
          whiteRun = 0;
        }
        if (isFree(c)) {
          if (c == ColorClass::white) ++whiteSamples_;
          if (firstFree < 0) firstFree = v;
          lastFree = v;
          occRun = colRun = unkRun = 0;
          continue;
        }
        if (c == ColorClass::black) {
          ++blackSamples_;
          if (occRun++ == 0) occFirst = v;
          if (occRun >= params.minObstacleRun) {
            footRow = refineEdge(u, lastFree, occFirst, [](ColorClass k) { return k == ColorClass::black; });
            // A column that meets the obstacle's side rather than its foot (the silhouette
            // is steep there) sees black further down in its neighbours: the scan then ends
            // free at the last carpet sample, which is truthful, instead of a foot far behind.
            obstacle = !blackBelow(u, footRow);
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
            const int foot = refineEdge(u, lastFree, colFirst, [c](ColorClass k) { return k == c; });
            landmarkFeet_.push_back({u, foot, c, firstFree >= 0});
            break;
          }
          continue;
        }
        if (c == ColorClass::orange) {
          orangeHits_.push_back({u, v});
          continue;
        }
        if (++unkRun >= params.maxUnknownRun) break;
      }
      // Ground markings end where the carpet does, below the horizon; a white run that lasts up
      // to the horizon or the image top stands up from the ground: a white goal post.
      if (whiteGoals_ && whiteRun >= params.minLandmarkRun) whiteTops_.push_back({u, whiteFirst, ColorClass::white, firstFree >= 0});
      // A scanline whose first sample is not free does not start on the ground; the one
      // exception is a column from the image bottom that sees black at once.
      ObstacleScanline s;
      if (firstFree >= 0) {
        s.imageStart = {uc, firstFree + 0.5};
        s.imageEnd = obstacle ? Eigen::Vector2d(uc, footRow + 1.0) : Eigen::Vector2d(uc, lastFree + 0.5);
      } else if (obstacle && bottom == height - 1 && occFirst == bottom) {
        s.imageStart = s.imageEnd = {uc, double(height)};
      } else {
        continue;
      }
      s.endsOnObstacle = obstacle;
      const auto start = fovea::imageToGround(*camera_, pose_, s.imageStart);
      const auto end = fovea::imageToGround(*camera_, pose_, s.imageEnd);
      if (!start || !end) continue;
      s.groundStart = *start;
      s.groundEnd = *end;
      s.endCovariance = fovea::groundPointCovariance(pose_, *end, sigmaTilt_, sigmaPan_);
      out.push_back(s);
    }
  }

  bool blackBelow(int u, int footRow) const {
    const int v = footRow + kSideProbeRows;
    if (v >= camera_->height()) return false;
    return (u >= kSideProbeColumns && classAt(u - kSideProbeColumns, v) == ColorClass::black) ||
           (u + kSideProbeColumns < camera_->width() && classAt(u + kSideProbeColumns, v) == ColorClass::black);
  }
  static constexpr int kSideProbeColumns = 2;  // px; a foot edge steeper than 5 rows per 2 columns is a side
  static constexpr int kSideProbeRows = 5;     // px

  // Lowest row of the object between the last free sample below it (or none) and the first
  // object sample: walks pixel by pixel, so the foot does not depend on the sampling step.
  template <class IsObject>
  int refineEdge(int u, int lastFree, int firstObject, IsObject isObject) const {
    if (lastFree < 0) return firstObject;
    for (int v = lastFree - 1; v > firstObject; --v) {
      if (isObject(classAt(u, v))) return v;
    }
    return firstObject;
  }

  // Extent of the run of class c through (u, v) along a row or column, allowing a gap of one
  // pixel (noise); limited to maxLength pixels each way.
  template <class Is>
  std::pair<int, int> extent(int u, int v, bool horizontal, int maxLength, Is is) const {
    const int limit = horizontal ? camera_->width() : camera_->height();
    auto at = [&](int k) { return horizontal ? classAt(k, v) : classAt(u, k); };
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

  void detectBall(BallPercept& ball) const {
    const auto isOrange = [](ColorClass c) { return c == ColorClass::orange; };
    std::optional<BallCandidate> best;
    std::vector<BallCandidate> seen;
    for (const auto& [u, v] : orangeHits_) {
      const bool covered = std::any_of(seen.begin(), seen.end(), [&](const BallCandidate& b) {
        return std::hypot(u + 0.5 - b.u, v + 0.5 - b.v) <= 0.75 * b.diameter + 1.0;
      });
      if (covered) continue;
      const double expected0 = fovea::apparentDiameter(*camera_, pose_, {u + 0.5, v + 0.5}, ballDiameter_, 0.5 * ballDiameter_);
      const int maxLength = static_cast<int>(3.0 * std::max(expected0, 4.0));
      auto [l0, r0] = extent(u, v, true, maxLength, isOrange);
      const int cu0 = (l0 + r0) / 2;
      const auto [top, bottom] = extent(cu0, v, false, maxLength, isOrange);
      const int cv = (top + bottom) / 2;
      const auto [l, r] = classAt(cu0, cv) == ColorClass::orange ? extent(cu0, cv, true, maxLength, isOrange) : std::pair{l0, r0};
      BallCandidate b{0.5 * (l + r + 1), 0.5 * (top + bottom + 1), double(std::max(r - l + 1, bottom - top + 1))};
      seen.push_back(b);
      const double expected = fovea::apparentDiameter(*camera_, pose_, {b.u, b.v}, ballDiameter_, 0.5 * ballDiameter_);
      if (expected <= 0.0) continue;
      // Very small balls are quantised to whole pixels; allow one pixel either way.
      const double ratioLo = (b.diameter + 1.0) / expected;
      const double ratioHi = std::max(b.diameter - 1.0, 1.0) / expected;
      if (ratioLo < params.minBallSizeRatio || ratioHi > params.maxBallSizeRatio) continue;
      if (!best || b.diameter > best->diameter) best = b;
    }
    if (!best) return;
    const auto position = fovea::imageToGround(*camera_, pose_, {best->u, best->v}, 0.5 * ballDiameter_);
    if (!position) return;
    ball.seen = true;
    ball.position = *position;
    ball.covariance = fovea::groundPointCovariance(pose_, *position, sigmaTilt_, sigmaPan_, 0.5 * ballDiameter_);
    ball.imageCentre = {best->u, best->v};
    ball.imageRadius = 0.5 * best->diameter;
    ball.bearing = std::atan2(position->y(), position->x());
    ball.distance = position->norm();
  }

  struct Band {
    ColorClass colour;
    int top, bottom;  // px rows, inclusive
  };

  // One detection before merging: image interval, foot and what was seen.
  struct LandmarkCandidate {
    double left = 0.0, right = 0.0;  // px, column interval
    double footRow = 0.0;            // px
    std::size_t bands = 0;           // colour bands (1 for a goal post)
    bool footVisible = false;
    bool isPole = false;
    GoalPostPercept post;
    PolePercept pole;
  };

  void detectLandmarks(const FieldDimensions& field, LandmarkPercept& out) const {
    std::vector<LandmarkCandidate> found;
    // Feet of one object come from neighbouring columns whatever colour each column met first:
    // coarse columns start below a pole's foot and meet its bottom band, finer ones start higher
    // and meet a band above. Grouping by colour as well split one pole into one group per column.
    for (const auto& g : groupByColumn(landmarkFeet_)) {
      const auto lowest = *std::max_element(g.begin(), g.end(), [](const LandmarkFoot& a, const LandmarkFoot& b) { return a.footRow < b.footRow; });
      if (auto c = colouredLandmark(field, lowest)) found.push_back(*c);
    }
    for (const auto& g : groupByColumn(whiteTops_)) {
      if (auto c = whitePost(field, g[g.size() / 2])) found.push_back(*c);
    }
    // Several groups can still come from one object (a column that stopped elsewhere splits its
    // feet): detections whose columns overlap are one object, and the most complete one is kept.
    std::sort(found.begin(), found.end(), [](const LandmarkCandidate& a, const LandmarkCandidate& b) { return a.left < b.left; });
    std::vector<LandmarkCandidate> merged;
    for (auto& c : found) {
      if (!merged.empty() && c.left <= merged.back().right && c.isPole == merged.back().isPole) {
        auto& m = merged.back();
        const bool better = std::tuple(c.bands, c.footVisible, c.footRow) > std::tuple(m.bands, m.footVisible, m.footRow);
        const double right = std::max(m.right, c.right);
        if (better) m = c;
        m.right = right;
        continue;
      }
      merged.push_back(c);
    }
    for (auto& c : merged) {
      if (c.isPole) {
        out.poles.push_back(std::move(c.pole));
      } else {
        out.goalPosts.push_back(std::move(c.post));
      }
    }
    assignSidesByPairs(field, out.goalPosts);
  }

  std::vector<std::vector<LandmarkFoot>> groupByColumn(std::vector<LandmarkFoot> feet) const {
    std::sort(feet.begin(), feet.end(), [](const LandmarkFoot& a, const LandmarkFoot& b) { return a.column < b.column; });
    std::vector<std::vector<LandmarkFoot>> groups;
    for (const auto& f : feet) {
      const int gap = 3 * std::max(params.minScanlineSpacing, rowSpacing(f.footRow));
      if (!groups.empty() && f.column - groups.back().back().column <= gap) {
        groups.back().push_back(f);
      } else {
        groups.push_back({f});
      }
    }
    return groups;
  }

  std::optional<LandmarkCandidate> colouredLandmark(const FieldDimensions& field, const LandmarkFoot& lowest) const {
    const ColorClass colour = lowest.colour;
    const auto same = [colour](ColorClass c) { return c == colour; };
    const int probeRow = std::max(0, lowest.footRow - 2);
    const auto [l, r] = extent(lowest.column, probeRow, true, camera_->width(), same);
    const int uc = (l + r) / 2;
    const double widthPx = r - l + 1;
    // Down through every band: a column that started on the object met a band above the foot.
    int foot = probeRow;
    while (foot + 1 < camera_->height() && isLandmark(classAt(uc, foot + 1))) ++foot;
    const bool footVisible = foot + 1 < camera_->height() && isFree(classAt(uc, std::min(foot + 2, camera_->height() - 1)));
    std::vector<Band> bands = followBands(uc, foot, widthPx);
    if (bands.empty()) return std::nullopt;
    const bool reachesTop = bands.back().top <= 1;
    LandmarkCandidate c;
    c.isPole = bands.size() >= 2;
    const ColorClass footColour = bands.front().colour;
    const double diameter = c.isPole ? poleDiameter(field) : postDiameter(field, colorClassName(footColour));
    LandmarkObservation obs;
    if (!observe(uc + 0.5, foot + 1.0, widthPx, diameter, footVisible, obs)) return std::nullopt;
    c.left = l;
    c.right = r + 1.0;
    c.footRow = foot;
    c.footVisible = obs.footVisible;
    c.bands = bands.size();
    if (c.isPole) {
      for (const auto& b : bands) c.pole.bands.push_back(colorClassName(b.colour));
      c.pole.observation = obs;
      return c;
    }
    const double range = obs.distance;
    const double heightM = (bands[0].bottom - bands[0].top + 1) * range / camera_->focalLength();
    if (heightM < params.minGoalPostHeight && !(reachesTop && heightM > 0.5 * params.minGoalPostHeight)) return std::nullopt;
    c.post.colour = colorClassName(footColour);
    c.post.observation = obs;
    const auto sameAsPost = [footColour](ColorClass k) { return k == footColour; };
    if (!reachesTop) c.post.side = crossbarSide(uc, bands[0].top, widthPx, range, diameter, sameAsPost);
    return c;
  }

  // A white goal post: the white run that reached the horizon is followed across (width) and
  // down (foot) pixel by pixel; the goal line it stands on is horizontal, the post vertical.
  std::optional<LandmarkCandidate> whitePost(const FieldDimensions& field, const LandmarkFoot& top) const {
    const auto white = [](ColorClass c) { return c == ColorClass::white; };
    const int height = camera_->height();
    const auto horizonRow = camera_->horizon(pose_).rowAt(top.column + 0.5);
    const int upper = std::clamp(horizonRow ? static_cast<int>(*horizonRow) : 0, 0, top.footRow);
    // Halfway between the lowest white sample and the horizon: above the goal line, so that
    // the width is the post's and not the line's.
    const int probeRow = (upper + top.footRow) / 2;
    if (!white(classAt(top.column, probeRow))) return std::nullopt;
    const auto [l, r] = extent(top.column, probeRow, true, camera_->width(), white);
    const int uc = (l + r) / 2;
    const double widthPx = r - l + 1;
    // Along the post's axis, not the column: with the camera pitched, verticals lean towards the
    // image sides (the 80 deg lens shifts a post near the edge by a tenth of its height).
    const double slope = verticalSlope(uc + 0.5, probeRow + 0.5);
    const auto axisColumn = [&](int v) { return std::clamp(static_cast<int>(std::floor(uc + 0.5 + slope * (v - probeRow))), 0, camera_->width() - 1); };
    int foot = probeRow;
    while (foot + 1 < height && white(classAt(axisColumn(foot + 1), foot + 1))) ++foot;
    int postTop = probeRow;
    while (postTop > 0 && white(classAt(axisColumn(postTop - 1), postTop - 1))) --postTop;
    const int footColumn = axisColumn(foot);
    const bool footVisible = foot + 1 < height && classAt(footColumn, std::min(foot + 2, height - 1)) == ColorClass::green;
    const double diameter = postDiameter(field, "white");
    LandmarkObservation obs;
    if (!observe(footColumn + 0.5, foot + 1.0, widthPx, diameter, footVisible, obs)) return std::nullopt;
    // A post is as wide as its diameter at its range; a white area much wider is something else.
    const double expected = camera_->focalLength() * diameter / std::max(obs.distance, 1e-3);
    if (obs.footVisible && (widthPx > 2.0 * expected + 2.0 || widthPx < 0.4 * expected - 1.0)) return std::nullopt;
    LandmarkCandidate c;
    c.left = l;
    c.right = r + 1.0;
    c.footRow = foot;
    c.footVisible = obs.footVisible;
    c.bands = 1;
    c.post.colour = "white";
    c.post.observation = obs;
    if (postTop > 1) c.post.side = crossbarSide(axisColumn(postTop), postTop, widthPx, obs.distance, diameter, white);
    return c;
  }

  // du/dv of the image of the vertical world line through pixel (u, v): the ray's point moved
  // along the robot's z axis, differentiated through the projection.
  double verticalSlope(double u, double v) const {
    const Eigen::Vector3d ray = camera_->pixelToRay({u, v});
    const Eigen::Vector3d up = pose_.rotation.transpose() * Eigen::Vector3d::UnitZ();
    const double dv = up.z() - ray.z() * up.x();
    return std::abs(dv) > 1e-9 ? (up.y() - ray.y() * up.x()) / dv : 0.0;
  }

  // Which post the crossbar makes this one: left if the bar leaves it towards the image's right.
  // The bar (as thick as the post) is looked for at several distances beside the post in a window
  // of rows that widens with the distance, because seen obliquely the bar slopes in the image.
  template <class Same>
  GoalPostPercept::Side crossbarSide(int uc, int top, double widthPx, double range, double barThickness, Same same) const {
    const double w = std::max(3.0, widthPx);
    const int barPx = std::max(2, static_cast<int>(barThickness * camera_->focalLength() / std::max(range, 1e-3)));
    int hits[2] = {0, 0};
    for (int side = 0; side < 2; ++side) {
      for (int k = 2; k <= 6; ++k) {
        const int offset = static_cast<int>(0.5 * k * w) + 1;
        const int u = side == 0 ? uc - offset : uc + offset;
        if (u < 0 || u >= camera_->width()) continue;
        const int slack = offset / 2 + 1;
        const int lo = std::max(0, top - slack);
        const int hi = std::min(camera_->height() - 1, top + barPx + slack);
        for (int v = lo; v <= hi; ++v) {
          if (same(classAt(u, v))) {
            ++hits[side];
            break;
          }
        }
      }
    }
    if (hits[1] >= 3 && hits[0] == 0) return GoalPostPercept::Side::left;
    if (hits[0] >= 3 && hits[1] == 0) return GoalPostPercept::Side::right;
    return GoalPostPercept::Side::unknown;
  }

  // Two posts of one colour as far apart as a goal's posts are that goal's: seen from the field,
  // the left one in the image is the left post. Image order cannot be mistaken, where the
  // crossbar test can be (a bar seen edge-on, clipped at the image top), so it takes precedence.
  static void assignSidesByPairs(const FieldDimensions& field, std::vector<GoalPostPercept>& posts) {
    for (std::size_t i = 0; i < posts.size(); ++i) {
      for (std::size_t j = i + 1; j < posts.size(); ++j) {
        auto& a = posts[i];
        auto& b = posts[j];
        if (a.colour != b.colour) continue;
        const double apart = (a.observation.position - b.observation.position).norm();
        const bool pair = std::any_of(field.goals.begin(), field.goals.end(), [&](const FieldGoal& g) {
          return g.colour == a.colour && std::abs(apart - (g.leftPost - g.rightPost).norm()) <= 0.35 * (g.leftPost - g.rightPost).norm();
        });
        if (!pair) continue;
        const bool aLeft = a.observation.imageFoot.x() < b.observation.imageFoot.x();
        a.side = aLeft ? GoalPostPercept::Side::left : GoalPostPercept::Side::right;
        b.side = aLeft ? GoalPostPercept::Side::right : GoalPostPercept::Side::left;
      }
    }
  }

  int rowSpacing(int row) const {
    const double d = fovea::apparentDiameter(*camera_, pose_, {0.5 * camera_->width(), row + 0.5}, ballDiameter_, 0.5 * ballDiameter_);
    return static_cast<int>(d / params.minScanlinesPerBall);
  }

  // Colour bands up the column from the foot: runs of yellow or blue at least a quarter of the
  // object's width long, until the object ends (a longer run of other colours) or the image does.
  std::vector<Band> followBands(int u, int foot, double widthPx) const {
    const int minRun = std::max(2, static_cast<int>(0.25 * widthPx));
    const int maxGap = std::max(3, static_cast<int>(0.5 * widthPx));
    std::vector<Band> bands;
    ColorClass current = ColorClass::unknown;
    int runStart = foot, gap = 0, lastObject = foot;
    auto close = [&](int top) {
      if (current == ColorClass::unknown || runStart - top + 1 < minRun) return;
      if (!bands.empty() && bands.back().colour == current) {
        bands.back().top = top;
      } else {
        bands.push_back({current, top, runStart});
      }
    };
    for (int v = foot; v >= 0; --v) {
      const ColorClass c = classAt(u, v);
      if (!isLandmark(c)) {
        if (++gap > maxGap) break;
        continue;
      }
      if (c != current) {
        close(lastObject);
        current = c;
        runStart = v;
      }
      gap = 0;
      lastObject = v;
    }
    close(lastObject);
    return bands;
  }

  bool observe(double u, double footV, double widthPx, double diameter, bool footVisible, LandmarkObservation& obs) const {
    const Eigen::Vector3d ray = pose_.rotation * camera_->pixelToRay({u, footV});
    if (ray.head<2>().norm() < 1e-9) return false;
    const Eigen::Vector2d camFoot = pose_.translation.head<2>();
    Eigen::Vector2d axis;
    Eigen::Matrix2d covariance;
    const auto ground = footVisible ? fovea::imageToGround(*camera_, pose_, {u, footV}) : std::nullopt;
    if (ground) {
      // The foot point seen is the front of the cylinder; its axis lies a radius further.
      const Eigen::Vector2d dir = (*ground - camFoot).normalized();
      axis = *ground + 0.5 * diameter * dir;
      covariance = fovea::groundPointCovariance(pose_, axis, sigmaTilt_, sigmaPan_);
    } else {
      if (widthPx < 2.0) return false;
      const double range = camera_->focalLength() * diameter / widthPx;
      const Eigen::Vector2d dir = ray.head<2>().normalized();
      axis = camFoot + range * dir;
      // One pixel of width error is range / width of range error.
      const double radial = std::max(range / widthPx, 0.05 * range);
      const double bearing = std::atan2(dir.y(), dir.x());
      covariance = fovea::Gaussian2::covarianceFromAxes(bearing, radial, std::tan(sigmaPan_) * range);
    }
    if (!axis.allFinite() || !covariance.allFinite()) return false;
    obs.position = axis;
    obs.bearing = std::atan2(axis.y(), axis.x());
    obs.distance = axis.norm();
    obs.covariance = covariance;
    obs.footVisible = ground.has_value();
    obs.imageFoot = {u, footV};
    obs.imageWidth = widthPx;
    return true;
  }

  static double poleDiameter(const FieldDimensions& field) { return field.poles.empty() ? 0.2 : field.poles.front().diameter; }
  static double postDiameter(const FieldDimensions& field, const std::string& colour) {
    for (const auto& g : field.goals)
      if (g.colour == colour) return g.postDiameter;
    return field.goals.empty() ? 0.1 : field.goals.front().postDiameter;
  }

  void drawDebug(cv::Mat& image, const ObstaclePercept& obstacles, const BallPercept& ball, const LandmarkPercept& landmarks,
                 bool plausible) const {
    for (const auto& s : obstacles.scanlines) {
      cv::line(image, cv::Point2d(s.imageStart.x(), s.imageStart.y()), cv::Point2d(s.imageEnd.x(), s.imageEnd.y()),
               cv::Scalar(255, 255, 0), 1);
    }
    for (const auto& s : debugSamples_) {
      const auto c = static_cast<ColorClass>(s.colour);
      if (isFree(c)) image.at<cv::Vec3b>(s.v, s.u) = cv::Vec3b(255, 255, 255);
    }
    for (const auto& s : obstacles.scanlines) {
      if (s.endsOnObstacle) cv::circle(image, cv::Point2d(s.imageEnd.x(), s.imageEnd.y()), 3, cv::Scalar(0, 0, 255), cv::FILLED);
    }
    if (ball.seen) {
      cv::circle(image, cv::Point2d(ball.imageCentre.x(), ball.imageCentre.y()), static_cast<int>(std::lround(ball.imageRadius)) + 2,
                 cv::Scalar(255, 0, 255), 2);
    }
    auto mark = [&](const LandmarkObservation& o, const std::string& label) {
      const cv::Point2d p(o.imageFoot.x(), o.imageFoot.y());
      cv::rectangle(image, p - cv::Point2d(0.5 * o.imageWidth, 0), p + cv::Point2d(0.5 * o.imageWidth, -4), cv::Scalar(255, 0, 255), 2);
      cv::putText(image, label, p + cv::Point2d(-0.5 * o.imageWidth, -10), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 0, 255), 1);
    };
    for (const auto& p : landmarks.goalPosts) {
      const char* side = p.side == GoalPostPercept::Side::left ? "L" : p.side == GoalPostPercept::Side::right ? "R" : "?";
      mark(p.observation, p.colour + " post " + side);
    }
    for (const auto& p : landmarks.poles) {
      std::string name;
      for (const auto& b : p.bands) name += b.substr(0, 1);
      mark(p.observation, "pole " + name);
    }
    if (!plausible) cv::putText(image, "image rejected", {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 255), 2);
  }

  struct Column {
    int u;       // px, column index
    int bottom;  // px, row the scan starts at
  };
  struct DebugSample {
    int u, v, colour;
  };

  ColorClassifier classifier_;
  std::optional<fovea::CameraModel> camera_;
  const cv::Mat* image_ = nullptr;
  fovea::Pose3 pose_;
  double sigmaTilt_ = 0.0;
  double sigmaPan_ = 0.0;
  double ballDiameter_ = 0.065;
  int maxLevel_ = 1;
  std::vector<int> rowStep_;
  std::vector<int> levelBottom_;
  std::vector<Column> columns_;
  std::vector<std::pair<int, int>> orangeHits_;
  std::vector<LandmarkFoot> landmarkFeet_;
  std::vector<LandmarkFoot> whiteTops_;  // lowest sample of white runs that reached the horizon
  bool whiteGoals_ = false;              // the field has white goals, so white can stand up
  std::vector<DebugSample> debugSamples_;
  std::size_t samples_ = 0;
  std::size_t blackSamples_ = 0;
  std::size_t whiteSamples_ = 0;
};

FOVEA_MODULE(ScanlineVision, "Scanline-based colour vision: obstacles, ball, goal posts and landmark poles")
