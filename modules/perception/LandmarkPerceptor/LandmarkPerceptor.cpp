// Goal posts and landmark poles from the colour scanlines (paper section V-B).
//
// Scanlines that stopped at yellow or blue are grouped by column, whatever colour each met first;
// from the group's lowest foot the object is followed down through all its bands to its foot and
// then up pixel by pixel, split into colour bands. Two or more alternating bands are a landmark
// pole (bands bottom up identify it); one band taller than minGoalPostHeight (or leaving the image
// at the top) is a goal post. On fields with white goals, a white run that lasts up to the horizon
// is a post standing up from the ground (markings end with the carpet); it is followed along the
// image of the vertical through it, which leans with the camera's pitch. Detections whose columns
// overlap are one object; the most complete is kept. A post's side comes from the order of two
// same-coloured posts as far apart as a goal's, else from the crossbar's direction near its top.
// A goal post stands on the carpet: one whose foot lies above the FieldBoundary (a white door
// frame, a pillar in the hall) is none. A post whose foot is hidden stands between the carpet seen
// below its lowest pixel and that pixel's ground point, whatever its width says.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "LandmarkGeometry.h"
#include "fovea/Module.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/GroundProjection.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/ColorTable.h"
#include "representations/perception/FieldBoundary.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"

struct LandmarkPerceptorParameters {
  double minGoalPostHeight = 0.35;  ///< m of one colour that make a goal post rather than a band
  double boundaryMargin = 4.0;      ///< px a goal post's foot may lie above the field boundary
};

// px of carpet between a post's foot and the field boundary that make the width measurable in
// front of the carpet: two rows above the goal line's few, and a few rows of post.
constexpr int kMinCarpetBehindPost = 6;
// px a white run must reach above the field boundary to stand up from the carpet: more than the
// boundary's own row, which a line meeting it shares. Chosen, not fitted.
constexpr int kMinRiseAboveBoundary = 2;

class LandmarkPerceptor : public fovea::Module<LandmarkPerceptorParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&LandmarkPerceptor::scanlines_).require(&LandmarkPerceptor::image_).require(&LandmarkPerceptor::info_);
    d.require(&LandmarkPerceptor::matrix_).require(&LandmarkPerceptor::field_).require(&LandmarkPerceptor::table_);
    d.require(&LandmarkPerceptor::boundary_);
    d.provide(&LandmarkPerceptor::percept_);
    d.parameter("minGoalPostHeight", &Params::minGoalPostHeight, "height of one colour that makes a goal post")
        .withUnit("m")
        .range(0.0, 5.0);
    d.parameter("boundaryMargin", &Params::boundaryMargin,
                "how far a goal post's foot may lie above the field boundary (the boundary is sampled)")
        .withUnit("px")
        .range(0.0, 100.0);
  }

  void update() override {
    LandmarkPercept& out = *percept_;
    out = LandmarkPercept{};
    out.time = image_->timestamp;
    if (!scanlines_->plausible) return;
    camera_ = fovea::CameraModel(info_->width, info_->height, info_->horizontalFov);
    pose_ = matrix_->cameraInRobot;
    collectFeet();
    detectLandmarks(*field_, out);
  }

 private:
  struct LandmarkFoot {
    int column = 0;   // px
    int footRow = 0;  // px, lowest landmark-coloured pixel
    ColorClass colour = ColorClass::unknown;
    bool startedOnGround = false;
  };

  // Where the scanlines met yellow or blue, and (on fields with white goals) white runs that
  // lasted up to the horizon: ground markings end where the carpet does, below the horizon, so
  // such a run stands up from the ground. It must be as long as a run that ends a scanline at a
  // coloured landmark.
  void collectFeet() {
    landmarkFeet_.clear();
    whiteTops_.clear();
    const bool whiteGoals =
        std::any_of(field_->goals.begin(), field_->goals.end(), [](const FieldGoal& g) { return g.colour == "white"; });
    for (const ColorScanline& line : scanlines_->scanlines) {
      if (line.runs.empty()) continue;
      int firstFree = -1;
      int lastFree = -1;
      for (const ColorRun& run : line.runs) {
        if (!isFree(run.colour)) continue;
        if (firstFree < 0) firstFree = run.bottom;
        lastFree = run.top;
      }
      const ColorRun& last = line.runs.back();
      if (line.end == ColorScanline::End::landmark) {
        const ColorClass c = last.colour;
        const int foot = lowestObjectRow(*table_, image_->image, line.u, lastFree, line.objectBottom,
                                         [c](ColorClass k) { return k == c; });
        landmarkFeet_.push_back({line.u, foot, c, firstFree >= 0});
      }
      if (whiteGoals && last.colour == ColorClass::white && last.samples >= scanlines_->landmarkRun &&
          risesAboveCarpet(line.u, last.top)) {
        whiteTops_.push_back({line.u, last.bottom, ColorClass::white, firstFree >= 0});
      }
    }
  }

  // A post stands up from the carpet into what lies beyond it; a marking ends with the carpet.
  // Where the image shows carpet up to its top (the camera looking down), a white run reaching
  // the top is as likely a line as a post: a robot looking at the ball at its feet took the
  // centre circle leaving the image for a post 1 m away (docs/vision.md). Without a boundary
  // (no carpet found) the run reaching the horizon is all there is to go by.
  bool risesAboveCarpet(int column, int runTop) const {
    if (!boundary_->valid) return true;
    return runTop < static_cast<int>(boundary_->rowAt(column + 0.5)) - kMinRiseAboveBoundary;
  }

  ColorClass classAt(int u, int v) const { return table_->at(image_->image, u, v); }

  // px, the first row at or below v in column u where the carpet shows (two green pixels, so that
  // a stray one in a robot or a shadow does not count), if any.
  std::optional<int> carpetBelow(int u, int v) const {
    for (; v + 1 < camera_.height(); ++v)
      if (classAt(u, v) == ColorClass::green && classAt(u, v + 1) == ColorClass::green) return v;
    return std::nullopt;
  }

  template <class Is>
  std::pair<int, int> extent(int u, int v, bool horizontal, int maxLength, Is is) const {
    return colorExtent(*table_, image_->image, u, v, horizontal, maxLength, is);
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
      const auto lowest = *std::max_element(
          g.begin(), g.end(), [](const LandmarkFoot& a, const LandmarkFoot& b) { return a.footRow < b.footRow; });
      if (auto c = colouredLandmark(field, lowest)) found.push_back(*c);
    }
    for (const auto& g : groupByColumn(whiteTops_)) {
      if (auto c = whitePost(field, g[g.size() / 2])) found.push_back(*c);
    }
    // Several groups can still come from one object (a column that stopped elsewhere splits its
    // feet): detections whose columns overlap are one object, and the most complete one is kept.
    std::sort(found.begin(), found.end(),
              [](const LandmarkCandidate& a, const LandmarkCandidate& b) { return a.left < b.left; });
    std::vector<LandmarkCandidate> merged;
    for (auto& c : found) {
      if (!merged.empty() && c.left <= merged.back().right && c.isPole == merged.back().isPole) {
        auto& m = merged.back();
        const bool better =
            std::tuple(c.bands, c.footVisible, c.footRow) > std::tuple(m.bands, m.footVisible, m.footRow);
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
      } else if (boundary_->onField(c.post.observation.imageFoot.x(), c.post.observation.imageFoot.y(),
                                    params.boundaryMargin)) {
        out.goalPosts.push_back(std::move(c.post));
      }
    }
    assignSidesByPairs(field, out.goalPosts);
  }

  std::vector<std::vector<LandmarkFoot>> groupByColumn(std::vector<LandmarkFoot> feet) const {
    std::sort(feet.begin(), feet.end(),
              [](const LandmarkFoot& a, const LandmarkFoot& b) { return a.column < b.column; });
    std::vector<std::vector<LandmarkFoot>> groups;
    for (const auto& f : feet) {
      const int gap = 3 * std::max(scanlines_->columnSpacing, rowSpacing(f.footRow));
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
    const auto [l, r] = extent(lowest.column, probeRow, true, camera_.width(), same);
    const int uc = (l + r) / 2;
    const double widthPx = r - l + 1;
    // Down through every band: a column that started on the object met a band above the foot.
    int foot = probeRow;
    while (foot + 1 < camera_.height() && isLandmark(classAt(uc, foot + 1))) ++foot;
    const bool footVisible =
        foot + 1 < camera_.height() && isFree(classAt(uc, std::min(foot + 2, camera_.height() - 1)));
    std::vector<Band> bands = followBands(uc, foot, widthPx);
    if (bands.empty()) return std::nullopt;
    const bool reachesTop = bands.back().top <= 1;
    LandmarkCandidate c;
    c.isPole = bands.size() >= 2;
    const ColorClass footColour = bands.front().colour;
    const double diameter = c.isPole ? poleDiameter(field) : postDiameter(field, colorClassName(footColour));
    LandmarkObservation obs;
    if (!observeLandmark(camera_, *matrix_, uc + 0.5, foot + 1.0, widthPx, diameter, footVisible, obs))
      return std::nullopt;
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
    const double heightM = (bands[0].bottom - bands[0].top + 1) * range / camera_.focalLength();
    if (heightM < params.minGoalPostHeight && !(reachesTop && heightM > 0.5 * params.minGoalPostHeight))
      return std::nullopt;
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
    const int height = camera_.height();
    const auto horizonRow = camera_.horizon(pose_).rowAt(top.column + 0.5);
    const int upper = std::clamp(horizonRow ? static_cast<int>(*horizonRow) : 0, 0, top.footRow);
    // Halfway between the lowest white sample and the horizon: above the goal line, so that
    // the width is the post's and not the line's. Where the field boundary lies well above the
    // foot, halfway between the two instead: there the carpet is behind the post, while higher
    // up a white wall or door behind it would merge with it and hide its width.
    int probeRow = (upper + top.footRow) / 2;
    if (boundary_->valid) {
      const int boundaryRow = static_cast<int>(boundary_->rowAt(top.column + 0.5));
      if (top.footRow - boundaryRow >= kMinCarpetBehindPost)
        probeRow = std::max(probeRow, (boundaryRow + top.footRow) / 2);
    }
    if (!white(classAt(top.column, probeRow))) return std::nullopt;
    const auto [l, r] = extent(top.column, probeRow, true, camera_.width(), white);
    const int uc = (l + r) / 2;
    const double widthPx = r - l + 1;
    // Along the post's axis, not the column: with the camera pitched, verticals lean towards the
    // image sides (the 80 deg lens shifts a post near the edge by a tenth of its height).
    const double slope = verticalSlope(camera_, pose_, uc + 0.5, probeRow + 0.5);
    const auto axisColumn = [&](int v) {
      return std::clamp(static_cast<int>(std::floor(uc + 0.5 + slope * (v - probeRow))), 0, camera_.width() - 1);
    };
    int foot = probeRow;
    while (foot + 1 < height && white(classAt(axisColumn(foot + 1), foot + 1))) ++foot;
    int postTop = probeRow;
    while (postTop > 0 && white(classAt(axisColumn(postTop - 1), postTop - 1))) --postTop;
    const int footColumn = axisColumn(foot);
    const bool footVisible =
        foot + 1 < height && classAt(footColumn, std::min(foot + 2, height - 1)) == ColorClass::green;
    const double diameter = postDiameter(field, "white");
    LandmarkObservation obs;
    if (!observeLandmark(camera_, *matrix_, footColumn + 0.5, foot + 1.0, widthPx, diameter, footVisible, obs))
      return std::nullopt;
    // A post is as wide as its diameter at its range; a white area much wider is something else.
    const auto expectedAt = [&](double range) { return camera_.focalLength() * diameter / std::max(range, 1e-3); };
    const auto tooWide = [&](double range) { return widthPx > 2.0 * expectedAt(range) + 2.0; };
    if (obs.footVisible && (tooWide(obs.distance) || widthPx < 0.4 * expectedAt(obs.distance) - 1.0))
      return std::nullopt;
    if (!obs.footVisible) {
      // The foot is hidden (a ball or a robot in front of it, or the image ends), so the range came
      // from the width. The post stands no farther than the ground point of its lowest pixel seen,
      // whatever the width says: in the hall's shade 2 of a post's 9 px were white, and a post
      // behind the ball was put 19 m away, beyond the wall (docs/vision.md).
      const auto lowest = fovea::imageToGround(camera_, pose_, {footColumn + 0.5, foot + 1.0});
      if (lowest && obs.distance > lowest->norm()) {
        if (!observeLandmark(camera_, *matrix_, footColumn + 0.5, foot + 1.0, widthPx, diameter, true, obs))
          return std::nullopt;
        obs.footVisible = false;
      } else if (const auto carpet = carpetBelow(footColumn, foot + 1)) {
        // And no nearer than carpet seen below it, which it would hide: a white wall or door above
        // the carpet's edge, a few px of floor below it, was 95-151 px wide and put 0.3-0.5 m away.
        const auto ground = fovea::imageToGround(camera_, pose_, {footColumn + 0.5, *carpet + 0.5});
        if (ground && tooWide(ground->norm())) return std::nullopt;
      }
    }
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

  // Which post the crossbar makes this one: left if the bar leaves it towards the image's right.
  // The bar (as thick as the post) is looked for at several distances beside the post in a window
  // of rows that widens with the distance, because seen obliquely the bar slopes in the image.
  template <class Same>
  GoalPostPercept::Side crossbarSide(int uc, int top, double widthPx, double range, double barThickness,
                                     Same same) const {
    const double w = std::max(3.0, widthPx);
    const int barPx = std::max(2, static_cast<int>(barThickness * camera_.focalLength() / std::max(range, 1e-3)));
    int hits[2] = {0, 0};
    for (int side = 0; side < 2; ++side) {
      for (int k = 2; k <= 6; ++k) {
        const int offset = static_cast<int>(0.5 * k * w) + 1;
        const int u = side == 0 ? uc - offset : uc + offset;
        if (u < 0 || u >= camera_.width()) continue;
        const int slack = offset / 2 + 1;
        const int lo = std::max(0, top - slack);
        const int hi = std::min(camera_.height() - 1, top + barPx + slack);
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

  int rowSpacing(int row) const {
    const double d = fovea::apparentDiameter(camera_, pose_, {0.5 * camera_.width(), row + 0.5}, field_->ballDiameter,
                                             0.5 * field_->ballDiameter);
    return static_cast<int>(d / scanlines_->scanlinesPerBall);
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

  fovea::In<ColorScanlines> scanlines_;
  fovea::In<CameraImage> image_;
  fovea::In<CameraInfo> info_;
  fovea::In<CameraMatrix> matrix_;
  fovea::In<FieldDimensions> field_;
  fovea::In<ColorTable> table_;
  fovea::In<FieldBoundary> boundary_;
  fovea::Out<LandmarkPercept> percept_;
  fovea::CameraModel camera_;
  fovea::Pose3 pose_;
  std::vector<LandmarkFoot> landmarkFeet_;
  std::vector<LandmarkFoot> whiteTops_;  // lowest sample of white runs that reached the horizon
};

FOVEA_MODULE(LandmarkPerceptor,
             "Goal posts (side from pairs or crossbar) and landmark poles (band order) from the colour scanlines")
