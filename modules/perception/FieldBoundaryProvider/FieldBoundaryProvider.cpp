// The field boundary of one image from the carpet the colour scanlines found in it.
//
// Boundary spots: each scanline's highest green sample that is still reached from the carpet
// (the scanline provider stops where the carpet has ended), refined upwards pixel by pixel to the
// last green pixel before the next sample, so that the boundary does not depend on the step. Lines, the ball and robots
// standing on the field interrupt the green; white walls, doors and people above the carpet are not green and so never
// lift a spot. A robot standing at the carpet's edge hides the boundary behind it and pulls the spots of its columns
// down; because the carpet is convex, so is its image, and the boundary is the lower convex hull (in row numbers: the
// upper envelope in the image) of the spots, which spans such dips. A single spot far above both its neighbours (a
// green-looking pixel in the hall) would lift the hull over a whole stretch, so spots without a neighbour within
// `maxSpotJump` (plus the sampling step) are dropped first.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "fovea/Module.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/ColorTable.h"
#include "representations/perception/FieldBoundary.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"

struct FieldBoundaryProviderParameters {
  int minSpots = 4;        ///< boundary spots needed for a boundary
  int maxSpotJump = 12;    ///< px, largest row difference to a neighbouring spot that still supports a spot
  int neighbourSpots = 2;  ///< spots on either side that may support a spot
};

class FieldBoundaryProvider : public fovea::Module<FieldBoundaryProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&FieldBoundaryProvider::scanlines_).require(&FieldBoundaryProvider::info_);
    d.require(&FieldBoundaryProvider::image_).require(&FieldBoundaryProvider::table_);
    d.provide(&FieldBoundaryProvider::boundary_);
    d.parameter("minSpots", &Params::minSpots, "boundary spots (green scanline ends) needed for a boundary")
        .range(2, 1000);
    d.parameter("maxSpotJump", &Params::maxSpotJump,
                "largest row difference to a neighbouring spot that still supports a spot (plus the sampling step)")
        .withUnit("px")
        .range(0, 480);
    d.parameter("neighbourSpots", &Params::neighbourSpots, "spots on either side that may support a spot").range(1, 20);
  }

  void update() override {
    const ColorScanlines& scan = *scanlines_;
    FieldBoundary& out = *boundary_;
    out.time = scan.time;
    out.valid = false;
    out.imageHeight = info_->height;
    out.points.clear();
    if (!scan.scanned || !scan.plausible) return;
    collectSpots(scan);
    keepSupportedSpots();
    if (static_cast<int>(kept_.size()) < params.minSpots) return;
    lowerHull(out.points);
    // The ends of the hull are the outermost scanlines; the boundary goes on level to the edges.
    out.points.insert(out.points.begin(), Eigen::Vector2d(0.0, out.points.front().y()));
    out.points.emplace_back(static_cast<double>(info_->width), out.points.back().y());
    out.valid = true;
  }

 private:
  struct Spot {
    double u, v;  // px, pixel centre column and top row of the green
    int step;     // px, sampling step at the spot
  };

  void collectSpots(const ColorScanlines& scan) {
    spots_.clear();
    for (const ColorScanline& line : scan.scanlines) {
      const ColorRun* top = nullptr;
      for (const ColorRun& run : line.runs)
        if (run.colour == ColorClass::green) top = &run;
      if (!top) continue;
      const int step = scan.rowStep[static_cast<std::size_t>(top->top)];
      int v = top->top;
      for (int k = 1; k < step && v > 0 && table_->at(image_->image, line.u, v - 1) == ColorClass::green; ++k) --v;
      // The carpet begins at the top edge of its highest pixel.
      spots_.push_back({line.u + 0.5, static_cast<double>(v), step});
    }
    std::sort(spots_.begin(), spots_.end(), [](const Spot& a, const Spot& b) { return a.u < b.u; });
  }

  void keepSupportedSpots() {
    kept_.clear();
    const int n = static_cast<int>(spots_.size());
    for (int i = 0; i < n; ++i) {
      const Spot& s = spots_[i];
      bool supported = false;
      for (int k = std::max(0, i - params.neighbourSpots);
           k <= std::min(n - 1, i + params.neighbourSpots) && !supported; ++k) {
        // A neighbour lower in the image also supports: the carpet comes towards the camera there
        // (or a robot hides it), which only a spot far above everything around it contradicts.
        if (k != i) supported = s.v - spots_[k].v >= -(params.maxSpotJump + std::max(s.step, spots_[k].step));
      }
      if (supported) kept_.push_back(s);
    }
  }

  // Andrew's monotone chain over the spots sorted by column, keeping the chain that turns
  // towards smaller rows: the largest convex function of u below every spot's row.
  void lowerHull(std::vector<Eigen::Vector2d>& hull) const {
    hull.clear();
    for (const Spot& s : kept_) {
      const Eigen::Vector2d p(s.u, s.v);
      while (hull.size() >= 2) {
        const Eigen::Vector2d& a = hull[hull.size() - 2];
        const Eigen::Vector2d& b = hull.back();
        const double cross = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
        if (cross > 0.0) break;
        hull.pop_back();
      }
      if (!hull.empty() && hull.back().x() == p.x()) {
        hull.back().y() = std::min(hull.back().y(), p.y());
        continue;
      }
      hull.push_back(p);
    }
  }

  fovea::In<ColorScanlines> scanlines_;
  fovea::In<CameraInfo> info_;
  fovea::In<CameraImage> image_;
  fovea::In<ColorTable> table_;
  fovea::Out<FieldBoundary> boundary_;
  std::vector<Spot> spots_;
  std::vector<Spot> kept_;
};

FOVEA_MODULE(
    FieldBoundaryProvider,
    "The field boundary: lower convex hull of the scanlines' highest green samples, robust to robots at the edge")
