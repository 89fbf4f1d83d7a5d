#include "GazeCandidateSearch.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

/// atan2 within 0.004 rad (a quadratic approximation of atan on [0, 1] and octant symmetry):
/// the candidate weights are coarse triangles, and std::atan2 would dominate the candidate loop.
double fastAtan2(double y, double x) {
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double mx = std::max(ax, ay);
  if (mx == 0.0) return 0.0;
  const double t = std::min(ax, ay) / mx;
  double a = t * (std::numbers::pi / 4.0 + 0.273 * (1.0 - t));
  if (ay > ax) a = std::numbers::pi / 2.0 - a;
  if (x < 0.0) a = std::numbers::pi - a;
  return y < 0.0 ? -a : a;
}

double triangle(double x, double peak, double halfWidth, double floor) {
  return std::max(floor, 1.0 - std::abs(x - peak) / halfWidth);
}

/// Equation (6) order with suppression (greedy non-maximum suppression, see EntropyMapProvider.cpp).
void insert(std::vector<GazeCandidate>& list, const GazeCandidate& candidate, std::size_t k, double suppression2) {
  if (list.size() == k && candidate.score <= list.back().score) return;
  for (const GazeCandidate& other : list) {
    if ((other.position - candidate.position).squaredNorm() < suppression2 && other.score >= candidate.score) return;
  }
  std::erase_if(list, [&](const GazeCandidate& other) {
    return (other.position - candidate.position).squaredNorm() < suppression2;
  });
  const auto at =
      std::find_if(list.begin(), list.end(), [&](const GazeCandidate& other) { return other.score < candidate.score; });
  list.insert(at, candidate);
  if (list.size() > k) list.pop_back();
}

}  // namespace

void findGazeCandidates(const EntropyMap& map, const RobotPose& pose, const RobotDescription::Head& head,
                        const JointAngles& joints, const EntropyMapProviderParameters& params,
                        std::vector<GazeCandidate>& list) {
  list.clear();
  const fovea::GridGeometry& grid = map.geometry;
  if (grid.cellCount() == 0 || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) return;
  const double currentPan = std::isfinite(joints.headPan) ? joints.headPan : 0.0;
  const double currentTilt = std::isfinite(joints.headTilt) ? joints.headTilt : 0.0;
  const double cameraHeight = head.neckOffset.z() + head.cameraOffset.z();
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const std::size_t k = static_cast<std::size_t>(params.candidates);
  const double suppression2 = params.suppressionDistance * params.suppressionDistance;
  const double min2 = params.minDistance * params.minDistance;
  const double max2 = params.maxDistance * params.maxDistance;
  const int stride = std::max(1, static_cast<int>(std::lround(params.candidateSpacing / grid.cellSize())));

  // Pan sectors (fovea's addition, not the paper's; panSectorWidth 0: off): the best-scoring cell
  // of every sector of the reachable pan range is kept beside the best-K list. The list alone lies
  // where the weights are high, next to the current gaze, so an area one camera width away never
  // reached FOVE (docs/gaze.md "Pan sectors").
  const double panRange = head.panMax - head.panMin;
  const int sectors = params.panSectorWidth > 0.0 && panRange > 0.0
                          ? std::max(1, static_cast<int>(std::ceil(panRange / params.panSectorWidth - 1e-9)))
                          : 0;
  const double sectorSize = sectors > 0 ? panRange / sectors : 1.0;
  std::vector<GazeCandidate> sectorBest(static_cast<std::size_t>(sectors));
  double sectorFloor = 0.0;  // lowest score among the sectors' best, 0 while one is empty
  auto sectorOf = [&](double pan) {
    return std::clamp(static_cast<int>(std::floor((pan - head.panMin) / sectorSize)), 0, sectors - 1);
  };

  const fovea::CellIndex low = grid.clamp(grid.cellOf({pose.x - params.maxDistance, pose.y - params.maxDistance}));
  const fovea::CellIndex high = grid.clamp(grid.cellOf({pose.x + params.maxDistance, pose.y + params.maxDistance}));
  // Lattice aligned to the grid origin, so that the sampled cells do not jitter with the robot.
  const int firstColumn = (low.x() + stride - 1) / stride * stride;
  const int firstRow = (low.y() + stride - 1) / stride * stride;
  for (int row = firstRow; row <= high.y(); row += stride) {
    const double dy = grid.origin().y() + (row + 0.5) * grid.cellSize() - pose.y;
    for (int column = firstColumn; column <= high.x(); column += stride) {
      const double h = map.entropy[grid.index(column, row)];
      const double listFloor = list.size() == k ? list.back().score : 0.0;
      if (!(h > 0.0) || h <= std::min(listFloor, sectors > 0 ? sectorFloor : listFloor)) continue;
      const double dx = grid.origin().x() + (column + 0.5) * grid.cellSize() - pose.x;
      const double d2 = dx * dx + dy * dy;
      if (d2 < min2 || d2 > max2) continue;
      const Eigen::Vector2d relative(c * dx + s * dy, -s * dx + c * dy);
      const double pan = fastAtan2(relative.y() - head.neckOffset.y(), relative.x() - head.neckOffset.x());
      if (pan < head.panMin || pan > head.panMax) continue;
      const double distance = std::sqrt(d2);
      const double tilt = fastAtan2(cameraHeight, distance) - head.cameraPitch;
      if (tilt < head.tiltMin || tilt > head.tiltMax) continue;
      const double weight = triangle(distance, params.preferredDistance, params.distanceHalfWidth, params.weightFloor) *
                            triangle(pan, 0.0, params.bearingHalfWidth, params.weightFloor) *
                            triangle(tilt - currentTilt, 0.0, params.tiltChangeHalfWidth, params.weightFloor) *
                            triangle(pan - currentPan, 0.0, params.panChangeHalfWidth, params.weightFloor);
      GazeCandidate candidate;
      candidate.position = grid.centreOf({column, row});
      candidate.relative = relative;
      candidate.entropy = h;
      candidate.weight = weight;
      candidate.score = weight * h;
      if (sectors > 0) {
        GazeCandidate& best = sectorBest[static_cast<std::size_t>(sectorOf(pan))];
        if (candidate.score > best.score) {
          best = candidate;
          sectorFloor = std::min_element(sectorBest.begin(), sectorBest.end(), [](const auto& a, const auto& b) {
                          return a.score < b.score;
                        })->score;
        }
      }
      insert(list, candidate, k, suppression2);
    }
  }
  if (sectors == 0) return;
  // A sector without a candidate of the list contributes its best cell; the list stays best first.
  std::vector<bool> represented(static_cast<std::size_t>(sectors), false);
  for (const GazeCandidate& c : list)
    represented[static_cast<std::size_t>(
        sectorOf(fastAtan2(c.relative.y() - head.neckOffset.y(), c.relative.x() - head.neckOffset.x())))] = true;
  for (int i = 0; i < sectors; ++i) {
    const GazeCandidate& best = sectorBest[static_cast<std::size_t>(i)];
    if (represented[static_cast<std::size_t>(i)] || !(best.score > 0.0)) continue;
    list.insert(
        std::find_if(list.begin(), list.end(), [&](const GazeCandidate& other) { return other.score < best.score; }),
        best);
  }
}
