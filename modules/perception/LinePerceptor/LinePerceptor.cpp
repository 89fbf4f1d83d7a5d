// Field lines, their intersections, the centre circle and the painted marks (B-Human's line,
// intersection and circle perceptors were the model; this is fovea's own take on the idea).
//
// Spots. A line is a white span with green on both sides. The colour scanlines (vertical) give
// the spans of lines that run across the image; rows every `rowSpacing` px, scanned here, give
// those that run up the image. Each span's edges are refined pixel by pixel; its centre is
// projected onto the ground, and a span much longer on the ground than a line is wide (a line seen
// along the scan, a goal post's foot) is dropped. Only spans below the FieldBoundary count.
//
// Segments. Spots of one scan direction are chained in the image (the next spot along the scan
// order that continues the chain's course), each chain is split where it bends (the point
// farthest from the chord, split-and-merge) and each piece is fitted on the ground by total least
// squares. A chain that is curved but fits a circle of the field's centre-circle radius gives its
// spots to the circle instead. Segments of both scan directions that lie on one line (direction,
// offset, gap) are merged.
//
// Intersections. Two segments at about a right angle meet where their lines cross: at the end
// of both (L), the end of one and the middle of the other (T) or the middle of both (X); a
// crossing farther than `endTolerance` beyond an end is none.
//
// Marks. A white spot on no line whose surroundings at `markClearance` are green all round (24
// samples, closer together than a line is wide) is a painted cross; its position is the centroid
// of the white ground samples around it. Far away, where that circle spans fewer than
// `minMarkPixels` rows, a line slips between the samples, so no marks are looked for there.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/GroundProjection.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ColorScanlines.h"
#include "representations/perception/ColorTable.h"
#include "representations/perception/FieldBoundary.h"
#include "representations/perception/LinePercept.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"

struct LinePerceptorParameters {
  int rowSpacing = 8;  ///< px between the rows scanned for lines running up the image
  /// longest span on the ground, in line widths (plus two pixels' footprint): a white goal post is
  /// two wide at its foot and wider above it, where its pixels project behind it (fitted: docs/experiments.md)
  double maxSpanWidth = 2.0;
  int minSpots = 3;                 ///< spots a segment is fitted to at least
  double maxResidual = 0.03;        ///< m, largest distance of a spot from its segment at the robot
  double residualPerMetre = 0.03;   ///< m per m of distance added to maxResidual
  double maxLinkGap = 0.3;          ///< m between consecutive spots of a chain at the robot (x (1 + d^2 / 4))
  double minSegmentLength = 0.15;   ///< m
  double mergeAngle = 0.12;         ///< rad, largest direction difference of segments on one line
  double mergeDistance = 0.08;      ///< m, largest offset of a segment's ends from the other's line
  double mergeGap = 0.6;            ///< m, largest gap between segments on one line
  double maxRightAngleError = 0.3;  ///< rad, how far from perpendicular two segments may meet
  double endTolerance = 0.2;        ///< m, how far from an end a crossing still counts as at the end
  double circleTolerance = 0.15;    ///< share of the radius a fitted circle may be off
  int minCircleSpots = 6;           ///< spots a circle is fitted to at least
  /// rad, angle around its centre a curved chain must cover to count as the circle's (a corner's
  /// two arms bend through a short arc only)
  double minCircleArc = 0.8;
  double markClearance = 0.14;  ///< m from a mark's centre at which the carpet is green all round
  double minMarkPixels = 8.0;   ///< px the clearance circle must span in the image, radially
};

class LinePerceptor : public fovea::Module<LinePerceptorParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&LinePerceptor::scanlines_).require(&LinePerceptor::image_).require(&LinePerceptor::info_);
    d.require(&LinePerceptor::matrix_).require(&LinePerceptor::field_).require(&LinePerceptor::table_);
    d.require(&LinePerceptor::boundary_);
    d.provide(&LinePerceptor::percept_);
    d.parameter("rowSpacing", &Params::rowSpacing, "rows between the horizontal line scans")
        .withUnit("px")
        .range(1, 64);
    d.parameter("maxSpanWidth", &Params::maxSpanWidth, "longest white span on the ground, in line widths")
        .range(1.0, 50.0);
    d.parameter("minSpots", &Params::minSpots, "spots a segment is fitted to at least").range(2, 100);
    d.parameter("maxResidual", &Params::maxResidual, "largest spot distance from its segment near the robot")
        .withUnit("m")
        .range(0.001, 1.0);
    d.parameter("residualPerMetre", &Params::residualPerMetre, "added to maxResidual per metre of distance")
        .range(0.0, 1.0);
    d.parameter("maxLinkGap", &Params::maxLinkGap, "largest gap between consecutive spots of a chain near the robot")
        .withUnit("m")
        .range(0.01, 5.0);
    d.parameter("minSegmentLength", &Params::minSegmentLength, "shortest segment reported")
        .withUnit("m")
        .range(0.0, 5.0);
    d.parameter("mergeAngle", &Params::mergeAngle, "largest direction difference of segments merged into one line")
        .withUnit("rad")
        .range(0.0, 1.0);
    d.parameter("mergeDistance", &Params::mergeDistance, "largest offset of a segment's ends from the line it joins")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("mergeGap", &Params::mergeGap, "largest gap between segments merged into one line")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("maxRightAngleError", &Params::maxRightAngleError,
                "how far from perpendicular two segments may meet in an intersection")
        .withUnit("rad")
        .range(0.0, 1.5);
    d.parameter("endTolerance", &Params::endTolerance, "how far from a segment's end a crossing counts as at the end")
        .withUnit("m")
        .range(0.0, 2.0);
    d.parameter("circleTolerance", &Params::circleTolerance, "share of the centre circle's radius a fit may be off")
        .range(0.0, 1.0);
    d.parameter("minCircleSpots", &Params::minCircleSpots, "spots the centre circle is fitted to at least")
        .range(3, 1000);
    d.parameter("minCircleArc", &Params::minCircleArc, "angle around its centre a curved chain must cover")
        .withUnit("rad")
        .range(0.0, 6.3);
    d.parameter("markClearance", &Params::markClearance,
                "distance from a mark's centre at which the carpet must be green all round")
        .withUnit("m")
        .range(0.01, 1.0);
    d.parameter("minMarkPixels", &Params::minMarkPixels,
                "image rows the clearance circle must span (far away a line slips between its samples)")
        .withUnit("px")
        .range(1.0, 100.0);
  }

  void update() override {
    LinePercept& out = *percept_;
    out.time = image_->timestamp;
    out.segments.clear();
    out.intersections.clear();
    out.circle = CircleObservation{};
    out.penaltyMarks.clear();
    if (!scanlines_->plausible || !boundary_->valid || !matrix_->valid) return;
    camera_ = fovea::CameraModel(info_->width, info_->height, info_->horizontalFov);
    pose_ = matrix_->cameraInRobot;
    boundaryRow_.resize(static_cast<std::size_t>(info_->width));
    for (int u = 0; u < info_->width; ++u) boundaryRow_[u] = boundary_->rowAt(u + 0.5);
    spots_.clear();
    verticalSpots();
    horizontalSpots();
    circleSpots_.clear();
    std::vector<Segment> segments;
    for (const bool horizontal : {false, true}) {
      for (const auto& chain : chains(horizontal)) fitChain(chain, segments);
    }
    mergeSegments(segments);
    for (const Segment& s : segments) {
      if ((s.to - s.from).norm() >= params.minSegmentLength) out.segments.push_back(toPercept(s));
    }
    findIntersections(out);
    findCircle(out.circle);
    findMarks(out);
  }

 private:
  struct Spot {
    Eigen::Vector2d image;   // px, centre of the span
    Eigen::Vector2d ground;  // m, robot frame
    bool horizontal;         // found by a row scan
    bool onLine = false;     // part of a chain long enough for a segment or the circle
  };
  struct Segment {
    Eigen::Vector2d from, to;  // m, robot frame
    int spots = 0;
  };

  bool white(int u, int v) const { return table_->at(image_->image, u, v) == ColorClass::white; }
  bool green(int u, int v) const { return table_->at(image_->image, u, v) == ColorClass::green; }
  bool onField(int u, double v) const { return v >= boundaryRow_[static_cast<std::size_t>(u)]; }

  // A span [first, last] of white pixels along a column (vertical) or a row, as a spot if it lies
  // on the field and is no longer on the ground than a line seen across.
  void addSpot(int fixed, int first, int last, bool horizontal) {
    const auto pixel = [&](double along) {
      return horizontal ? Eigen::Vector2d(along, fixed + 0.5) : Eigen::Vector2d(fixed + 0.5, along);
    };
    const int u = horizontal ? first : fixed;
    const double vTop = horizontal ? fixed : first;
    if (!onField(u, vTop) || (horizontal && !onField(last, vTop))) return;
    const auto centre = fovea::imageToGround(camera_, pose_, pixel(0.5 * (first + last + 1)));
    const auto a = fovea::imageToGround(camera_, pose_, pixel(first));
    const auto b = fovea::imageToGround(camera_, pose_, pixel(last + 1.0));
    const auto c = fovea::imageToGround(camera_, pose_, pixel(last + 2.0));
    if (!centre || !a || !b || !c) return;
    const double footprint = (*c - *b).norm();
    if ((*b - *a).norm() > params.maxSpanWidth * field_->lineWidth + 2.0 * footprint) return;
    spots_.push_back({pixel(0.5 * (first + last + 1)), *centre, horizontal});
  }

  void verticalSpots() {
    for (const ColorScanline& line : scanlines_->scanlines) {
      const auto& runs = line.runs;
      for (std::size_t k = 1; k + 1 < runs.size(); ++k) {
        if (runs[k].colour != ColorClass::white || runs[k - 1].colour != ColorClass::green ||
            runs[k + 1].colour != ColorClass::green)
          continue;
        int bottom = runs[k].bottom;
        while (bottom + 1 < runs[k - 1].top && white(line.u, bottom + 1)) ++bottom;
        int top = runs[k].top;
        while (top - 1 > runs[k + 1].bottom && white(line.u, top - 1)) --top;
        addSpot(line.u, top, bottom, false);
      }
    }
  }

  // Rows from the image bottom up to the boundary, sampled every second pixel: a line 5 cm wide
  // is wider than that up to about 9 m with an 80 deg lens at 640 px.
  void horizontalSpots() {
    const int width = info_->width;
    const double top = *std::min_element(boundaryRow_.begin(), boundaryRow_.end());
    for (int v = info_->height - 1 - params.rowSpacing / 2; v >= std::max(0.0, top); v -= params.rowSpacing) {
      int lastGreen = -10, whiteStart = -1;
      for (int u = 0; u < width; u += 2) {
        const ColorClass c = table_->at(image_->image, u, v);
        if (c == ColorClass::white) {
          if (whiteStart < 0) whiteStart = u;
          continue;
        }
        if (c == ColorClass::green) {
          if (whiteStart >= 0 && whiteStart - lastGreen <= 4) {
            int first = whiteStart, last = u - 2;
            while (first - 1 > lastGreen && white(first - 1, v)) --first;
            while (last + 1 < u && white(last + 1, v)) ++last;
            addSpot(v, first, last, true);
          }
          lastGreen = u;
        }
        whiteStart = -1;
      }
    }
  }

  double tolerance(const Eigen::Vector2d& p) const { return params.maxResidual + params.residualPerMetre * p.norm(); }

  // Chains of spots of one scan direction: along = the scan order (columns left to right for
  // column spans, rows bottom up for row spans), across = the position within the scan.
  std::vector<std::vector<int>> chains(bool horizontal) const {
    std::vector<int> order;
    for (int i = 0; i < static_cast<int>(spots_.size()); ++i)
      if (spots_[i].horizontal == horizontal) order.push_back(i);
    const auto along = [&](int i) { return horizontal ? -spots_[i].image.y() : spots_[i].image.x(); };
    const auto across = [&](int i) { return horizontal ? spots_[i].image.x() : spots_[i].image.y(); };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return along(a) < along(b); });
    std::vector<std::vector<int>> result;
    for (const int i : order) {
      int best = -1;
      double bestError = 0.0;
      for (int c = 0; c < static_cast<int>(result.size()); ++c) {
        const auto& chain = result[c];
        const int last = chain.back();
        const double step = along(i) - along(last);
        if (step <= 0.0) continue;
        const Eigen::Vector2d& g = spots_[last].ground;
        // The scan's ground spacing grows with the square of the distance.
        if ((spots_[i].ground - g).norm() > params.maxLinkGap * (1.0 + 0.25 * g.squaredNorm())) continue;
        double predicted = across(last), allowed = 1.2 * step + 2.0;
        if (chain.size() >= 2) {
          const int prev = chain[chain.size() - 2];
          predicted += (across(last) - across(prev)) / std::max(along(last) - along(prev), 1e-6) * step;
          allowed = 2.0 + 0.15 * step;
        }
        const double error = std::abs(across(i) - predicted);
        if (error <= allowed && (best < 0 || error < bestError)) {
          best = c;
          bestError = error;
        }
      }
      if (best >= 0) {
        result[best].push_back(i);
      } else {
        result.push_back({i});
      }
    }
    return result;
  }

  // Largest distance of the chain's spots [first, last] from the chord between its ends, and where.
  std::pair<double, int> farthestFromChord(const std::vector<int>& chain, int first, int last) const {
    const Eigen::Vector2d a = spots_[chain[first]].ground, b = spots_[chain[last]].ground;
    const Eigen::Vector2d d = (b - a).normalized();
    double worst = 0.0;
    int at = first;
    for (int k = first + 1; k < last; ++k) {
      const Eigen::Vector2d p = spots_[chain[k]].ground - a;
      const double e = std::abs(d.x() * p.y() - d.y() * p.x()) / tolerance(spots_[chain[k]].ground);
      if (e > worst) {
        worst = e;
        at = k;
      }
    }
    return {worst, at};
  }

  void fitChain(const std::vector<int>& chain, std::vector<Segment>& segments) {
    const int n = static_cast<int>(chain.size());
    if (n < params.minSpots) return;
    if (n >= 5 && farthestFromChord(chain, 0, n - 1).first > 1.0 && onCircle(chain)) {
      circleSpots_.insert(circleSpots_.end(), chain.begin(), chain.end());
      for (const int i : chain) spots_[i].onLine = true;
      return;
    }
    split(chain, 0, n - 1, segments);
  }

  void split(const std::vector<int>& chain, int first, int last, std::vector<Segment>& segments) {
    if (last - first + 1 < params.minSpots) return;
    const auto [worst, at] = farthestFromChord(chain, first, last);
    if (worst > 1.0) {
      split(chain, first, at, segments);
      split(chain, at, last, segments);
      return;
    }
    // Total least squares: the line through the centroid along the spread's main axis.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int k = first; k <= last; ++k) mean += spots_[chain[k]].ground;
    mean /= last - first + 1;
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (int k = first; k <= last; ++k) {
      const Eigen::Vector2d p = spots_[chain[k]].ground - mean;
      scatter += p * p.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
    const Eigen::Vector2d dir = eig.eigenvectors().col(1);
    double lo = 0.0, hi = 0.0;
    for (int k = first; k <= last; ++k) {
      const Eigen::Vector2d p = spots_[chain[k]].ground - mean;
      const double t = p.dot(dir);
      if (std::abs(dir.x() * p.y() - dir.y() * p.x()) > tolerance(spots_[chain[k]].ground)) return;
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    segments.push_back({mean + lo * dir, mean + hi * dir, last - first + 1});
    // A painted mark is shorter than a segment; its spots stay candidates for findMarks.
    if (hi - lo >= params.minSegmentLength)
      for (int k = first; k <= last; ++k) spots_[chain[k]].onLine = true;
  }

  // Algebraic circle fit (Kasa): x^2 + y^2 + D x + E y + F = 0 by least squares.
  static std::optional<std::pair<Eigen::Vector2d, double>> fitCircle(const std::vector<Eigen::Vector2d>& points) {
    if (points.size() < 3) return std::nullopt;
    Eigen::MatrixXd a(static_cast<Eigen::Index>(points.size()), 3);
    Eigen::VectorXd b(static_cast<Eigen::Index>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      a(k, 0) = points[i].x();
      a(k, 1) = points[i].y();
      a(k, 2) = 1.0;
      b(k) = -points[i].squaredNorm();
    }
    const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
    const Eigen::Vector2d centre(-0.5 * s(0), -0.5 * s(1));
    const double r2 = centre.squaredNorm() - s(2);
    if (!std::isfinite(r2) || r2 <= 0.0) return std::nullopt;
    return std::pair{centre, std::sqrt(r2)};
  }

  bool onCircle(const std::vector<int>& chain) const {
    std::vector<Eigen::Vector2d> points;
    for (const int i : chain) points.push_back(spots_[i].ground);
    const auto fit = fitCircle(points);
    const double radius = 0.5 * field_->centreCircleDiameter;
    if (!fit || radius <= 0.0 || std::abs(fit->second - radius) > params.circleTolerance * radius) return false;
    for (const auto& p : points)
      if (std::abs((p - fit->first).norm() - fit->second) > tolerance(p)) return false;
    return arcSpan(points, fit->first) >= params.minCircleArc;
  }

  // rad, the angle around `centre` that the points cover: 2 pi minus the largest gap between them.
  static double arcSpan(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& centre) {
    std::vector<double> angles;
    for (const auto& p : points) angles.push_back(std::atan2(p.y() - centre.y(), p.x() - centre.x()));
    std::sort(angles.begin(), angles.end());
    double gap = angles.front() + 2.0 * std::numbers::pi - angles.back();
    for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
    return 2.0 * std::numbers::pi - gap;
  }

  void mergeSegments(std::vector<Segment>& segments) const {
    const auto offset = [](const Segment& line, const Eigen::Vector2d& p) {
      const Eigen::Vector2d d = (line.to - line.from).normalized();
      const Eigen::Vector2d q = p - line.from;
      return std::abs(d.x() * q.y() - d.y() * q.x());
    };
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t i = 0; i < segments.size() && !merged; ++i) {
        for (std::size_t j = i + 1; j < segments.size() && !merged; ++j) {
          Segment& a = (segments[i].to - segments[i].from).norm() >= (segments[j].to - segments[j].from).norm()
                           ? segments[i]
                           : segments[j];
          const Segment& b = &a == &segments[i] ? segments[j] : segments[i];
          const Eigen::Vector2d da = (a.to - a.from).normalized();
          const Eigen::Vector2d db = (b.to - b.from).normalized();
          if (std::acos(std::min(1.0, std::abs(da.dot(db)))) > params.mergeAngle) continue;
          const double slack = params.mergeDistance + params.residualPerMetre * b.from.norm();
          if (offset(a, b.from) > slack || offset(a, b.to) > slack) continue;
          const double ta0 = 0.0, ta1 = (a.to - a.from).dot(da);
          const double tb0 = (b.from - a.from).dot(da), tb1 = (b.to - a.from).dot(da);
          const double gap = std::max(std::min(tb0, tb1) - ta1, ta0 - std::max(tb0, tb1));
          if (gap > params.mergeGap) continue;
          // The longer segment's line, shifted towards the other by its share of the spots.
          const double w = static_cast<double>(b.spots) / (a.spots + b.spots);
          const Eigen::Vector2d normal(-da.y(), da.x());
          const double shift = w * 0.5 * ((b.from - a.from).dot(normal) + (b.to - a.from).dot(normal));
          const double lo = std::min({ta0, tb0, tb1}), hi = std::max({ta1, tb0, tb1});
          const Eigen::Vector2d origin = a.from + shift * normal;
          Segment m{origin + lo * da, origin + hi * da, a.spots + b.spots};
          const std::size_t keep = std::min(i, j), drop = std::max(i, j);
          segments[keep] = m;
          segments.erase(segments.begin() + static_cast<std::ptrdiff_t>(drop));
          merged = true;
        }
      }
    }
  }

  LineSegment toPercept(const Segment& s) const {
    LineSegment l;
    l.from = s.from;
    l.to = s.to;
    l.fromCovariance = fovea::groundPointCovariance(pose_, s.from, matrix_->sigmaTilt, matrix_->sigmaPan);
    l.toCovariance = fovea::groundPointCovariance(pose_, s.to, matrix_->sigmaTilt, matrix_->sigmaPan);
    l.imageFrom = fovea::groundToImage(camera_, pose_, s.from).value_or(Eigen::Vector2d::Zero());
    l.imageTo = fovea::groundToImage(camera_, pose_, s.to).value_or(Eigen::Vector2d::Zero());
    l.spots = s.spots;
    return l;
  }

  void findIntersections(LinePercept& out) const {
    const auto& segs = out.segments;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      for (std::size_t j = i + 1; j < segs.size(); ++j) {
        const Eigen::Vector2d a0 = segs[i].from, b0 = segs[j].from;
        const Eigen::Vector2d da = segs[i].to - a0, db = segs[j].to - b0;
        const double la = da.norm(), lb = db.norm();
        const double cross = da.x() * db.y() - da.y() * db.x();
        const double sine = std::abs(cross) / (la * lb);
        if (sine < std::cos(params.maxRightAngleError)) continue;
        // Crossing point: a0 + s da = b0 + t db.
        const Eigen::Vector2d w = b0 - a0;
        const double s = (w.x() * db.y() - w.y() * db.x()) / cross;
        const double t = (w.x() * da.y() - w.y() * da.x()) / cross;
        const Eigen::Vector2d p = a0 + s * da;
        const double tol = params.endTolerance + params.residualPerMetre * p.norm();
        // Where the crossing lies on each: -1 beyond an end, 0 at an end, 1 in the middle.
        const auto where = [&](double f, double len) {
          const double before = -f * len, after = (f - 1.0) * len;
          if (before > tol || after > tol) return -1;
          return (before > -tol || after > -tol) ? 0 : 1;
        };
        const int wa = where(s, la), wb = where(t, lb);
        if (wa < 0 || wb < 0) continue;
        // Away from the crossing along a segment: towards its far end.
        const auto away = [&](const LineSegment& seg) {
          return (seg.from - p).norm() > (seg.to - p).norm() ? Eigen::Vector2d(seg.from - p).normalized()
                                                             : Eigen::Vector2d(seg.to - p).normalized();
        };
        LineIntersection x;
        x.position = p;
        x.covariance = fovea::groundPointCovariance(pose_, p, matrix_->sigmaTilt, matrix_->sigmaPan);
        x.first = static_cast<int>(i);
        x.second = static_cast<int>(j);
        Eigen::Vector2d dir;
        if (wa == 0 && wb == 0) {
          x.type = LineIntersection::Type::L;
          dir = away(segs[i]) + away(segs[j]);
        } else if (wa == 1 && wb == 1) {
          x.type = LineIntersection::Type::X;
          dir = da;
        } else {
          x.type = LineIntersection::Type::T;
          if (wa == 0) std::swap(x.first, x.second);
          dir = away(segs[static_cast<std::size_t>(x.second)]);
        }
        x.orientation = std::atan2(dir.y(), dir.x());
        out.intersections.push_back(x);
      }
    }
  }

  void findCircle(CircleObservation& circle) const {
    if (static_cast<int>(circleSpots_.size()) < params.minCircleSpots) return;
    std::vector<Eigen::Vector2d> points;
    for (const int i : circleSpots_) points.push_back(spots_[i].ground);
    const auto fit = fitCircle(points);
    const double radius = 0.5 * field_->centreCircleDiameter;
    if (!fit || std::abs(fit->second - radius) > params.circleTolerance * radius) return;
    circle.seen = true;
    circle.centre = fit->first;
    circle.radius = fit->second;
    circle.spots = static_cast<int>(points.size());
    // The spots' errors come mostly from the camera's common tilt and pan errors, which do not
    // average out over the spots: the centre is as uncertain as a spot.
    Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
    for (const auto& p : points) sum += fovea::groundPointCovariance(pose_, p, matrix_->sigmaTilt, matrix_->sigmaPan);
    circle.covariance = sum / static_cast<double>(points.size());
  }

  std::optional<ColorClass> groundClass(const Eigen::Vector2d& p) const {
    const auto px = fovea::groundToImage(camera_, pose_, p);
    if (!px || !camera_.inImage(*px)) return std::nullopt;
    const int u = static_cast<int>(px->x()), v = static_cast<int>(px->y());
    if (!onField(u, v)) return std::nullopt;
    return table_->at(image_->image, u, v);
  }

  void findMarks(LinePercept& out) const {
    const double r = params.markClearance;
    for (const Spot& s : spots_) {
      if (s.onLine) continue;
      const Eigen::Vector2d radial = s.ground.normalized() * r;
      const auto nearSide = fovea::groundToImage(camera_, pose_, s.ground - radial);
      const auto farSide = fovea::groundToImage(camera_, pose_, s.ground + radial);
      if (!nearSide || !farSide || (*nearSide - *farSide).norm() < params.minMarkPixels) continue;
      bool clear = true;
      for (int k = 0; k < 24 && clear; ++k) {
        const double a = k * std::numbers::pi / 12.0;
        const auto c = groundClass(s.ground + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
        clear = c && *c == ColorClass::green;
      }
      if (!clear) continue;
      // Centroid of the white ground samples within the clearance.
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      int n = 0;
      const double step = 0.02;
      for (double x = -0.7 * r; x <= 0.7 * r; x += step) {
        for (double y = -0.7 * r; y <= 0.7 * r; y += step) {
          const Eigen::Vector2d p = s.ground + Eigen::Vector2d(x, y);
          const auto c = groundClass(p);
          if (c && *c == ColorClass::white) {
            sum += p;
            ++n;
          }
        }
      }
      if (n < 3) continue;
      const Eigen::Vector2d centre = sum / n;
      const bool known = std::any_of(out.penaltyMarks.begin(), out.penaltyMarks.end(),
                                     [&](const MarkObservation& m) { return (m.position - centre).norm() < r; });
      if (known) continue;
      out.penaltyMarks.push_back(
          {centre, fovea::groundPointCovariance(pose_, centre, matrix_->sigmaTilt, matrix_->sigmaPan)});
    }
  }

  fovea::In<ColorScanlines> scanlines_;
  fovea::In<CameraImage> image_;
  fovea::In<CameraInfo> info_;
  fovea::In<CameraMatrix> matrix_;
  fovea::In<FieldDimensions> field_;
  fovea::In<ColorTable> table_;
  fovea::In<FieldBoundary> boundary_;
  fovea::Out<LinePercept> percept_;
  fovea::CameraModel camera_;
  fovea::Pose3 pose_;
  std::vector<double> boundaryRow_;
  std::vector<Spot> spots_;
  std::vector<int> circleSpots_;
};

FOVEA_MODULE(LinePerceptor,
             "Field line segments on the ground, their L/T/X intersections, the centre circle and the painted marks")
