#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "VisionRig.h"
#include "representations/perception/LinePercept.h"
#include "representations/platform/FieldFeatures.h"

/// Line perception against the field's true markings on rendered 2024-field images, per
/// distance band; shared by the tests and fovea-vision-report, so that the figures the report
/// prints are the ones the tests assert.
struct LineBandFigures {
  double lo = 0.0, hi = 0.0;           ///< m, band of distances from the robot
  int endpoints = 0;                   ///< segment ends in the band
  double meanEndpointError = 0.0;      ///< m, distance of an end from the nearest painted line (centre)
  double maxEndpointError = 0.0;       ///< m
  int visibleIntersections = 0;        ///< true L/T/X whose every arm shows in the image
  int found = 0;                       ///< of those, found with the right type
  int falseIntersections = 0;          ///< detections with no true one of their type nearby
  double meanIntersectionError = 0.0;  ///< m, over the found ones
};

struct LineFigures {
  int frames = 0;
  std::array<LineBandFigures, 3> bands{{{0.0, 1.0}, {1.0, 2.0}, {2.0, 4.0}}};
  int circleVisible = 0;         ///< frames whose image shows at least a quarter of the circle within 3 m
  int circleFound = 0;           ///< of those, the circle found within 0.3 m
  int circleFalse = 0;           ///< circles reported more than 0.3 m from the true one
  double meanCircleError = 0.0;  ///< m, centre error over the found ones
  int marksVisible = 0;          ///< painted crosses in the image within 3 m
  int marksFound = 0;            ///< of those, a mark found within 0.15 m + 5 % of the distance
  int marksFalse = 0;            ///< marks reported with no painted cross nearby
};

namespace line_measures {

struct TrueIntersection {
  LineIntersection::Type type;
  Eigen::Vector2d position;           // field frame
  std::vector<Eigen::Vector2d> arms;  // unit directions of the lines leaving it
};

inline double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

/// The field's intersections as FieldFeatures derives them (the localization's and the gaze's
/// model), each with the directions of the line arms that leave it.
inline std::vector<TrueIntersection> trueIntersections(const FieldDimensions& f) {
  const FieldFeatures features = fieldFeatures(f);
  std::vector<TrueIntersection> out;
  for (const FieldIntersection& fx : features.intersections) {
    TrueIntersection x{fx.type, fx.position, {}};
    for (const int index : {fx.first, fx.second}) {
      const FieldLine& line = features.lines[static_cast<std::size_t>(index)];
      for (const Eigen::Vector2d& end : {line.from, line.to})
        if ((end - fx.position).norm() > 1e-6) x.arms.push_back((end - fx.position).normalized());
    }
    out.push_back(x);
  }
  return out;
}

inline int band(double d) { return d < 1.0 ? 0 : d < 2.0 ? 1 : d < 4.0 ? 2 : -1; }

}  // namespace line_measures

/// `frames` views from random places on the 2024 field (modern KidSize robot, seeded), head
/// turned and tilted at random so that lines from 0.3 m to beyond 4 m are in view; in flat light
/// or in the sports hall of configs/scenarios/kidsize-2024-hall.yaml (the same views).
inline LineFigures measureLines(int frames, std::uint64_t seed = 1, bool hall = false) {
  using namespace line_measures;
  LineFigures fig;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-4.0, 4.0), uy(-2.8, 2.8), uth(-3.14159, 3.14159), upan(-0.8, 0.8),
      utilt(0.15, 0.7);
  std::array<double, 3> endpointSum{}, intersectionSum{};
  double circleSum = 0.0;
  for (int frame = 0; frame < frames; ++frame) {
    const double x = ux(rng), y = uy(rng), theta = uth(rng);
    VisionRig::Setup setup =
        hall ? hall2024Setup(fovea::Pose2(x, y, theta)) : field2024Setup(fovea::Pose2(x, y, theta));
    setup.seed = seed * 1000 + static_cast<std::uint64_t>(frame);
    VisionRig rig(setup);
    rig.setHead(upan(rng), utilt(rng));
    rig.frame();
    ++fig.frames;
    const FieldDimensions& field = rig.world().field();
    const LinePercept& lines = rig.blackboard().get<LinePercept>();
    const fovea::Pose2 robot = rig.world().robotPose(0);
    const auto toField = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(robot * p); };
    const double radius = 0.5 * field.centreCircleDiameter;
    for (const auto& s : lines.segments) {
      for (const Eigen::Vector2d& end : {s.from, s.to}) {
        const int b = band(end.norm());
        if (b < 0) continue;
        const Eigen::Vector2d p = toField(end);
        double e = std::abs(p.norm() - radius);
        for (const auto& l : field.lines) e = std::min(e, segmentDistance(p, l.from, l.to));
        auto& fb = fig.bands[static_cast<std::size_t>(b)];
        ++fb.endpoints;
        endpointSum[static_cast<std::size_t>(b)] += e;
        fb.maxEndpointError = std::max(fb.maxEndpointError, e);
      }
    }
    // True intersections whose every arm shows 0.25 m of line inside the image.
    const fovea::CameraModel& camera = rig.world().camera(0);
    const fovea::Pose3 pose = rig.world().cameraPose(0);
    const auto inImage = [&](const Eigen::Vector2d& p, double margin) {
      const auto px = camera.project(pose, {p.x(), p.y(), 0.0});
      return px && px->x() >= margin && px->y() >= margin && px->x() < camera.width() - margin &&
             px->y() < camera.height() - margin;
    };
    const auto truth = trueIntersections(field);
    std::vector<bool> matched(truth.size(), false);
    std::vector<double> matchError(truth.size(), 0.0);
    for (const auto& x : lines.intersections) {
      const Eigen::Vector2d p = toField(x.position);
      const double d = x.position.norm();
      int best = -1;
      for (std::size_t k = 0; k < truth.size(); ++k) {
        if (truth[k].type != x.type || (truth[k].position - p).norm() > 0.3 + 0.1 * d) continue;
        if (best < 0 || (truth[k].position - p).norm() < (truth[static_cast<std::size_t>(best)].position - p).norm())
          best = static_cast<int>(k);
      }
      if (best < 0) {
        const int db = band(d);
        if (db >= 0) ++fig.bands[static_cast<std::size_t>(db)].falseIntersections;
        continue;
      }
      const auto k = static_cast<std::size_t>(best);
      if (!matched[k] || (truth[k].position - p).norm() < matchError[k]) matchError[k] = (truth[k].position - p).norm();
      matched[k] = true;
    }
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const int b = band((robot.inverse() * truth[k].position).norm());
      if (b < 0) continue;
      bool visible = inImage(truth[k].position, 10.0);
      for (const auto& arm : truth[k].arms) visible = visible && inImage(truth[k].position + 0.25 * arm, 5.0);
      auto& fb = fig.bands[static_cast<std::size_t>(b)];
      if (visible) ++fb.visibleIntersections;
      // One found though not all of its arms were in view is neither false nor counted.
      if (visible && matched[k]) {
        ++fb.found;
        intersectionSum[static_cast<std::size_t>(b)] += matchError[k];
      }
    }
    // The circle: visible when a quarter of its points (every 10 deg) are in the image within 3 m.
    int circlePoints = 0;
    for (int k = 0; k < 36; ++k) {
      const Eigen::Vector2d p = radius * Eigen::Vector2d(std::cos(k * 0.1745), std::sin(k * 0.1745));
      if (inImage(p, 2.0) && (robot.inverse() * p).norm() < 3.0) ++circlePoints;
    }
    const bool circleVisible = circlePoints >= 9;
    if (circleVisible) ++fig.circleVisible;
    if (lines.circle.seen) {
      const double e = toField(lines.circle.centre).norm();
      if (e > 0.3) {
        ++fig.circleFalse;
      } else if (circleVisible) {
        ++fig.circleFound;
        circleSum += e;
      }
    }
    for (const auto& m : field.marks) {
      const double d = (robot.inverse() * m.position).norm();
      if (d > 3.0 || !inImage(m.position, 10.0)) continue;
      ++fig.marksVisible;
      const bool found = std::any_of(
          lines.penaltyMarks.begin(), lines.penaltyMarks.end(),
          [&](const MarkObservation& o) { return (toField(o.position) - m.position).norm() < 0.15 + 0.05 * d; });
      if (found) ++fig.marksFound;
    }
    for (const auto& o : lines.penaltyMarks) {
      const Eigen::Vector2d p = toField(o.position);
      const bool near = std::any_of(field.marks.begin(), field.marks.end(), [&](const FieldMark& m) {
        return (p - m.position).norm() < 0.15 + 0.05 * o.position.norm();
      });
      if (!near) ++fig.marksFalse;
    }
  }
  for (std::size_t b = 0; b < 3; ++b) {
    auto& fb = fig.bands[b];
    if (fb.endpoints) fb.meanEndpointError = endpointSum[b] / fb.endpoints;
    if (fb.found) fb.meanIntersectionError = intersectionSum[b] / fb.found;
  }
  if (fig.circleFound) fig.meanCircleError = circleSum / fig.circleFound;
  return fig;
}
