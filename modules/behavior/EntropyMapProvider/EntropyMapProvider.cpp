// The fused entropy map and the gaze candidate list (paper section VI, equations (2)-(6);
// docs/gaze.md).
//
// Entropy map, per cell of the ObstacleMap's grid:
//   H = f_occ * H_occ(p) + sum of the landmark and ball blobs at the cell + front gain   [bits]
// H_occ is equation (2), read from a 4096-entry table over p (the error of the table is below
// 0.01 bit except within 1e-3 of p = 0 and 1, where it is below 0.015). Static knowledge: one
// isotropic Gaussian blob (landmarkSigma) per goal post and landmark pole, of height
//   f_landmark * landmarkGain * min(1, sqrt(u^T P u) / poseSigmaFull + sigma_theta / headingSigmaFull),
// u the unit vector from the robot to the landmark and P the position covariance from RobotPose's
// principal axes (u^T P u = sum_k lambda_k (u . e_k)^2): a landmark seen along the most uncertain
// direction constrains the pose where it is least known, so it weighs most; heading uncertainty
// makes every landmark worth seeing. Dynamic knowledge: the ball's position covariance widened by
// ballMinSigma (so a fresh, precise ball is still a target, not a single cell) and shrunk to at
// most ballMaxSigma (an unknown ball must not paint the whole field), of height
//   f_ball * ballGain * max(ballMinWeight, min(1, age / ballAgeFull), min(1, sigma_max / ballSigmaFull)),
// so the ball pulls the gaze back as its estimate ages or spreads. A ball never seen adds nothing:
// the occupancy entropy already drives the search. The role factors (f_occ, f_landmark, f_ball)
// come from `roleFactors` for the RobotRole (or the `role` parameter without a role provider).
// The robot's front gains bits with the time its cells were last in the camera's view (addFront).
//
// Candidates (equations (3)-(6)): every cell on a candidateSpacing lattice inside the feasible gaze
// area (distance from the robot in [minDistance, maxDistance], head pan and tilt to look at it
// within the joint limits) gets
//   w = w_d(d) w_beta(bearing) * w_tilt(|tilt - current tilt|) w_pan(|pan - current pan|),
// each a triangle max(weightFloor, 1 - |x - peak| / halfWidth) with its peak at the preferred
// distance and at zero bearing and zero joint change; score = w * H. A cell enters the best-K list
// if no candidate lies within suppressionDistance; if one does, the better of the two stays and
// every weaker one within reach of the winner is dropped (greedy non-maximum suppression). The
// joint angles for the weights use the neck height and the camera offset's height without the
// fixed-point IK (ActiveGazeControl does the exact one): the weights are coarse triangles anyway.
//
// Cost per cycle: the table lookup over the whole grid (what equation (2) needs for the full map
// and the Fig. 5 panels), the blobs' few thousand cells, and the feasible disc at candidateSpacing
// (about 6000 cells at 4.5 m and 0.1 m), where a cell is rejected by one comparison when its H
// cannot beat the K-th score (w <= 1). Nothing is done per cell outside the grid or the disc.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fovea/Module.h"
#include "fovea/math/GaussianStamp.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/Pose2.h"
#include "fovea/math/Pose3.h"
#include "fovea/math/Rotation.h"
#include "representations/behavior/EntropyMap.h"
#include "representations/behavior/GazeCandidates.h"
#include "representations/behavior/RobotRole.h"
#include "representations/modeling/BallModel.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/platform/CameraInfo.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/RobotDescription.h"
#include "representations/platform/WalkRequest.h"

struct EntropyMapProviderParameters {
  /// role -> [occupancy, landmarks, ball] factors
  std::map<std::string, std::vector<double>> roleFactors = {
      {"goalie", {0.6, 0.6, 1.5}}, {"striker", {0.6, 1.0, 1.0}}, {"defender", {1.2, 0.8, 0.8}}};
  std::string role = "striker";
  double landmarkGain = 2.0;
  double landmarkSigma = 0.25;
  double poseSigmaFull = 0.3;
  double headingSigmaFull = 0.3;
  double ballGain = 8.0;
  double ballMinSigma = 0.2;
  double ballMaxSigma = 0.75;
  double ballSigmaFull = 0.5;
  double ballAgeFull = 1.5;
  double ballMinWeight = 0.1;
  double frontGain = 6.0;
  double frontBearing = 0.785;
  double frontMinDistance = 0.2;
  double frontMaxDistance = 1.5;
  double frontWindow = 2.0;
  double frontMargin = 0.6;
  double frontLookahead = 1.0;
  double stampSigmas = 2.5;
  int candidates = 8;
  double suppressionDistance = 0.6;
  double candidateSpacing = 0.1;
  double minDistance = 0.3;
  double maxDistance = 4.5;
  double preferredDistance = 0.8;
  double distanceHalfWidth = 2.0;
  double bearingHalfWidth = 2.5;
  double tiltChangeHalfWidth = 1.0;
  double panChangeHalfWidth = 2.0;
  double weightFloor = 0.05;
};

namespace {

constexpr int kTableSize = 4096;

/// atan2 within 0.004 rad (a quadratic approximation of atan on [0, 1] and octant symmetry):
/// the candidate weights are coarse triangles, and std::atan2 would dominate the candidate loop.
inline double fastAtan2(double y, double x) {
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

}  // namespace

class EntropyMapProvider : public fovea::Module<EntropyMapProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require<ObstacleMap>().require<RobotPose>().require<FieldDimensions>().require<RobotDescription>();
    d.require<JointAngles>().require<FrameInfo>();
    d.use<BallModel>().use<RobotRole>().use<CameraMatrix>().use<CameraInfo>().use<WalkRequest>();
    d.provide<EntropyMap>().provide<GazeCandidates>();
    d.parameter("roleFactors", &Params::roleFactors,
                "per role (goalie, striker, defender): factors for [occupancy entropy, landmarks, ball]")
        .range(0.0, 100.0);
    d.parameter("role", &Params::role, "role whose factors apply when no module provides RobotRole");
    d.parameter("landmarkGain", &Params::landmarkGain, "landmark blob height at full pose uncertainty").withUnit("bit").range(0.0, 100.0);
    d.parameter("landmarkSigma", &Params::landmarkSigma, "radius (1 sigma) of a landmark blob").withUnit("m").range(0.01, 5.0);
    d.parameter("poseSigmaFull", &Params::poseSigmaFull, "position sigma along a landmark at which it weighs fully")
        .withUnit("m")
        .range(1e-3, 100.0);
    d.parameter("headingSigmaFull", &Params::headingSigmaFull, "heading sigma at which every landmark weighs fully")
        .withUnit("rad")
        .range(1e-3, 10.0);
    d.parameter("ballGain", &Params::ballGain, "ball blob height at full ball uncertainty").withUnit("bit").range(0.0, 100.0);
    d.parameter("ballMinSigma", &Params::ballMinSigma, "sigma added to the ball's position uncertainty").withUnit("m").range(0.01, 5.0);
    d.parameter("ballMaxSigma", &Params::ballMaxSigma, "largest sigma of the ball blob").withUnit("m").range(0.01, 10.0);
    d.parameter("ballSigmaFull", &Params::ballSigmaFull, "ball position sigma at which the ball weighs fully").withUnit("m").range(1e-3, 100.0);
    d.parameter("ballAgeFull", &Params::ballAgeFull, "time since the ball was seen at which it weighs fully").withUnit("s").range(1e-3, 1000.0);
    d.parameter("ballMinWeight", &Params::ballMinWeight, "share of the ball weight kept right after seeing it").range(0.0, 1.0);
    d.parameter("frontGain", &Params::frontGain, "bits a front cell gains when out of view for frontWindow (0: off)")
        .withUnit("bit")
        .range(0.0, 100.0);
    d.parameter("frontWindow", &Params::frontWindow, "time out of view at which a front cell's gain is full").withUnit("s").range(1e-3, 600.0);
    d.parameter("frontLookahead", &Params::frontLookahead, "while turning, the front extends to where it will be this much later")
        .withUnit("s")
        .range(0.0, 10.0);
    d.parameter("frontMargin", &Params::frontMargin, "distance beyond the front within which footprints are recorded")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("frontBearing", &Params::frontBearing, "half-angle of the robot's front").withUnit("rad").range(0.0, 1.5708);
    d.parameter("frontMinDistance", &Params::frontMinDistance, "inner radius of the robot's front").withUnit("m").range(0.0, 10.0);
    d.parameter("frontMaxDistance", &Params::frontMaxDistance, "outer radius of the robot's front").withUnit("m").range(0.0, 10.0);
    d.parameter("stampSigmas", &Params::stampSigmas, "Mahalanobis radius up to which blobs are laid on the map").range(0.5, 5.0);
    d.parameter("candidates", &Params::candidates, "size K of the candidate list").range(1, 64);
    d.parameter("suppressionDistance", &Params::suppressionDistance, "least distance between two candidates").withUnit("m").range(0.0, 10.0);
    d.parameter("candidateSpacing", &Params::candidateSpacing, "lattice spacing of the cells tried as candidates (at least one cell)")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("minDistance", &Params::minDistance, "nearest feasible gaze point").withUnit("m").range(0.0, 20.0);
    d.parameter("maxDistance", &Params::maxDistance, "farthest feasible gaze point").withUnit("m").range(0.1, 20.0);
    d.parameter("preferredDistance", &Params::preferredDistance, "peak of the distance triangle w_d").withUnit("m").range(0.0, 20.0);
    d.parameter("distanceHalfWidth", &Params::distanceHalfWidth, "half width of w_d").withUnit("m").range(1e-3, 100.0);
    d.parameter("bearingHalfWidth", &Params::bearingHalfWidth, "half width of w_beta (peak straight ahead)").withUnit("rad").range(1e-3, 10.0);
    d.parameter("tiltChangeHalfWidth", &Params::tiltChangeHalfWidth, "half width of w_head,alpha over the tilt change")
        .withUnit("rad")
        .range(1e-3, 10.0);
    d.parameter("panChangeHalfWidth", &Params::panChangeHalfWidth, "half width of w_head,beta over the pan change")
        .withUnit("rad")
        .range(1e-3, 10.0);
    d.parameter("weightFloor", &Params::weightFloor, "least value of each triangular weight").range(0.0, 1.0);
  }

  void initialize() override {
    for (const char* role : {"goalie", "striker", "defender"}) {
      const auto it = params.roleFactors.find(role);
      if (it == params.roleFactors.end()) throw std::invalid_argument(std::string("roleFactors: no entry for role '") + role + "'");
      if (it->second.size() != 3) {
        throw std::invalid_argument(std::string("roleFactors.") + role + ": expected [occupancy, landmarks, ball], got " +
                                    std::to_string(it->second.size()) + " values");
      }
    }
    for (const auto& entry : params.roleFactors) {
      if (!roleFromName(entry.first)) {
        throw std::invalid_argument("roleFactors: unknown role '" + entry.first + "' (expected goalie, striker or defender)");
      }
    }
    if (!roleFromName(params.role)) throw std::invalid_argument("role: unknown role '" + params.role + "'");
    if (params.minDistance >= params.maxDistance) throw std::invalid_argument("minDistance must be below maxDistance");
    for (int i = 0; i < kTableSize; ++i) table_[i] = static_cast<float>(shannonEntropy(static_cast<double>(i) / (kTableSize - 1)));
  }

  void update() override {
    const ObstacleMap& map = input<ObstacleMap>();
    EntropyMap& out = output<EntropyMap>();
    const std::string role = hasProvider("RobotRole") ? std::string(roleName(input<RobotRole>().role)) : params.role;
    const std::vector<double>& factors = params.roleFactors.at(role);
    out.role = role;
    out.time = input<FrameInfo>().time;
    out.occupancyFactor = factors[0];
    out.stampSigmas = params.stampSigmas;
    out.geometry = map.geometry;
    const std::size_t n = map.geometry.cellCount();
    out.entropy.resize(n);
    const float occupancy = static_cast<float>(factors[0]);
    const std::size_t available = std::min(n, map.probability.size());
    for (std::size_t i = 0; i < available; ++i) {
      float p = map.probability[i];
      if (!(p >= 0.0f && p <= 1.0f)) p = 0.5f;  // a corrupt cell reads as unknown, never as NaN
      const int index = static_cast<int>(p * (kTableSize - 1) + 0.5f);
      out.entropy[i] = occupancy * table_[std::clamp(index, 0, kTableSize - 1)];
    }
    std::fill(out.entropy.begin() + static_cast<std::ptrdiff_t>(available), out.entropy.end(), occupancy);

    out.sources.clear();
    addLandmarks(out, factors[1]);
    addBall(out, factors[2]);
    for (const EntropySource& s : out.sources) stamp(out, s);
    addFront(out);

    GazeCandidates& candidates = output<GazeCandidates>();
    candidates.time = out.time;
    findCandidates(out, candidates.candidates);
  }

 private:
  double triangle(double x, double peak, double halfWidth) const {
    return std::max(params.weightFloor, 1.0 - std::abs(x - peak) / halfWidth);
  }

  /// The robot's front (the cells it walks into next, what path planning needs first): a front
  /// cell not inside the camera's ground footprint for t seconds gains
  /// frontGain * min(1, t / frontWindow) bits. The gain depends on when the cell was last in
  /// view, not on its occupancy, so a cell that stays uncertain while watched (a moving robot)
  /// does not hold the gaze. Footprints are recorded for the cells within frontMaxDistance +
  /// frontMargin of the robot only, so the cost does not grow with the map.
  void addFront(EntropyMap& out) {
    const RobotPose& pose = input<RobotPose>();
    const double now = out.time;
    const fovea::GridGeometry& g = out.geometry;
    if (!(params.frontGain > 0.0) || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) return;
    if (lastInView_.size() != g.cellCount() || !(lastGeometry_ == g)) {
      lastInView_.assign(g.cellCount(), -std::numeric_limits<float>::infinity());
      lastGeometry_ = g;
    }
    const fovea::Pose2 robot(pose.x, pose.y, pose.theta);
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(params.frontMaxDistance + params.frontMargin);
    const fovea::CellIndex low = g.clamp(g.cellOf(robot.translation() - reach));
    const fovea::CellIndex high = g.clamp(g.cellOf(robot.translation() + reach));
    recordFootprint(robot, low, high, static_cast<float>(now));

    // While the robot turns, the front it will have within frontLookahead counts as front too.
    double turn = 0.0;
    if (hasProvider("WalkRequest")) {
      const WalkRequest& walk = input<WalkRequest>();
      if (walk.mode == WalkRequest::Mode::velocity && std::isfinite(walk.vtheta)) {
        turn = walk.vtheta * params.frontLookahead;
      }
    }
    // The sector from bearing `right` to `left` (at most 180 deg wide) in the field frame: a point
    // lies inside if it is left of the right edge and right of the left edge (two cross products).
    const double half = std::min(params.frontBearing, std::numbers::pi / 2.0);
    turn = std::clamp(turn, -(std::numbers::pi - 2.0 * half), std::numbers::pi - 2.0 * half);
    const double right = pose.theta - half + std::min(0.0, turn);
    const double left = pose.theta + half + std::max(0.0, turn);
    const Eigen::Vector2d r(std::cos(right), std::sin(right));
    const Eigen::Vector2d l(std::cos(left), std::sin(left));
    const double near2 = params.frontMinDistance * params.frontMinDistance;
    const double far2 = params.frontMaxDistance * params.frontMaxDistance;
    const Eigen::Vector2d frontReach = Eigen::Vector2d::Constant(params.frontMaxDistance);
    const fovea::CellIndex frontLow = g.clamp(g.cellOf(robot.translation() - frontReach));
    const fovea::CellIndex frontHigh = g.clamp(g.cellOf(robot.translation() + frontReach));
    const double scale = params.frontGain / params.frontWindow;
    for (int row = frontLow.y(); row <= frontHigh.y(); ++row) {
      for (int column = frontLow.x(); column <= frontHigh.x(); ++column) {
        const Eigen::Vector2d d = g.centreOf({column, row}) - robot.translation();
        const double distance2 = d.squaredNorm();
        if (distance2 < near2 || distance2 > far2) continue;
        if (r.x() * d.y() - r.y() * d.x() < 0.0 || d.x() * l.y() - d.y() * l.x() < 0.0) continue;
        const std::size_t i = g.index(column, row);
        const double age = now - static_cast<double>(lastInView_[i]);
        out.entropy[i] += static_cast<float>(std::min(params.frontGain, scale * age));
      }
    }
  }

  /// Marks the cells of [low, high] whose centres lie inside this cycle's camera footprint
  /// (CameraMatrix, clipped at frontMaxDistance + frontMargin). The footprint is convex: per row,
  /// the span between its edges' crossings.
  void recordFootprint(const fovea::Pose2& robot, const fovea::CellIndex& low, const fovea::CellIndex& high, float now) {
    if (!hasProvider("CameraMatrix") || !hasProvider("CameraInfo")) return;
    const CameraMatrix& matrix = input<CameraMatrix>();
    const CameraInfo& info = input<CameraInfo>();
    if (!matrix.valid || info.width <= 0 || info.height <= 0 || !(info.horizontalFov > 0.0)) return;
    const fovea::CameraModel camera(info.width, info.height, info.horizontalFov);
    const fovea::Pose3 robotInField(fovea::rotationZ(robot.theta), Eigen::Vector3d(robot.x, robot.y, 0.0));
    const auto polygon = camera.fieldOfViewPolygon(robotInField * matrix.cameraInRobot, params.frontMaxDistance + params.frontMargin, 4);
    if (polygon.size() < 3) return;
    const fovea::GridGeometry& g = lastGeometry_;
    for (int row = low.y(); row <= high.y(); ++row) {
      const double y = g.centreOf({low.x(), row}).y();
      double from = std::numeric_limits<double>::infinity();
      double to = -std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        const Eigen::Vector2d& a = polygon[k];
        const Eigen::Vector2d& b = polygon[(k + 1) % polygon.size()];
        if ((a.y() > y) == (b.y() > y)) continue;
        const double x = a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        from = std::min(from, x);
        to = std::max(to, x);
      }
      if (!(from <= to)) continue;
      const int c0 = std::max(low.x(), static_cast<int>(std::ceil((from - g.origin().x()) / g.cellSize() - 0.5)));
      const int c1 = std::min(high.x(), static_cast<int>(std::floor((to - g.origin().x()) / g.cellSize() - 0.5)));
      for (int column = c0; column <= c1; ++column) lastInView_[g.index(column, row)] = now;
    }
  }

  void addLandmarks(EntropyMap& out, double factor) const {
    const RobotPose& pose = input<RobotPose>();
    const FieldDimensions& field = input<FieldDimensions>();
    if (!(factor > 0.0) || !std::isfinite(pose.x) || !std::isfinite(pose.y)) return;
    const double headingSigma = std::sqrt(std::max(0.0, pose.covariance(2, 2)));
    const double headingTerm = std::isfinite(headingSigma) ? headingSigma / params.headingSigmaFull : 1.0;
    const Eigen::Matrix2d cov = Eigen::Matrix2d::Identity() * (params.landmarkSigma * params.landmarkSigma);
    auto add = [&](const Eigen::Vector2d& position) {
      const Eigen::Vector2d toLandmark = position - Eigen::Vector2d(pose.x, pose.y);
      const double distance = toLandmark.norm();
      double along = 0.0;  // m^2, u^T P u
      if (distance > 1e-6) {
        const Eigen::Vector2d u = toLandmark / distance;
        for (int k = 0; k < 2; ++k) {
          const double projection = u.dot(pose.positionEigenvectors.col(k));
          along += std::max(0.0, pose.positionEigenvalues[k]) * projection * projection;
        }
      }
      double uncertainty = std::sqrt(along) / params.poseSigmaFull + headingTerm;
      if (!std::isfinite(uncertainty)) uncertainty = 1.0;
      const double weight = factor * params.landmarkGain * std::min(1.0, uncertainty);
      if (weight > 0.0) out.sources.push_back({EntropySource::Kind::landmark, position, cov, weight});
    };
    for (const FieldGoal& goal : field.goals) {
      add(goal.leftPost);
      add(goal.rightPost);
    }
    for (const FieldPole& pole : field.poles) add(pole.position);
  }

  void addBall(EntropyMap& out, double factor) const {
    if (!(factor > 0.0) || !hasProvider("BallModel")) return;
    const BallModel& ball = input<BallModel>();
    if (!ball.everSeen || !ball.position.allFinite()) return;
    Eigen::Matrix2d cov = ball.covariance.topLeftCorner<2, 2>();
    if (!cov.allFinite()) cov = Eigen::Matrix2d::Identity() * (params.ballMaxSigma * params.ballMaxSigma);
    cov = 0.5 * (cov + cov.transpose());
    const double largest = 0.5 * (cov.trace() + std::sqrt(std::pow(cov(0, 0) - cov(1, 1), 2) + 4.0 * cov(0, 1) * cov(0, 1)));
    const double sigma = std::sqrt(std::max(0.0, largest));
    const double age = std::isfinite(ball.timeSinceLastSeen) ? ball.timeSinceLastSeen : params.ballAgeFull;
    const double uncertainty = std::max({params.ballMinWeight, std::min(1.0, age / params.ballAgeFull),
                                         std::min(1.0, sigma / params.ballSigmaFull)});
    Eigen::Matrix2d blob = cov + Eigen::Matrix2d::Identity() * (params.ballMinSigma * params.ballMinSigma);
    const double blobLargest = sigma * sigma + params.ballMinSigma * params.ballMinSigma;
    const double cap = params.ballMaxSigma * params.ballMaxSigma;
    if (blobLargest > cap) blob *= cap / blobLargest;
    out.sources.push_back({EntropySource::Kind::ball, ball.position, blob, factor * params.ballGain * uncertainty});
  }

  void stamp(EntropyMap& out, const EntropySource& s) const {
    const fovea::GaussianStamp blob(s.mean, s.covariance, params.stampSigmas);
    const float weight = static_cast<float>(s.weight);
    blob.visit(out.geometry, [&](int column, int row, double w, double) {
      out.entropy[out.geometry.index(column, row)] += weight * static_cast<float>(w);
    });
  }

  void findCandidates(const EntropyMap& map, std::vector<GazeCandidate>& list) const {
    list.clear();
    const fovea::GridGeometry& grid = map.geometry;
    const RobotPose& pose = input<RobotPose>();
    if (grid.cellCount() == 0 || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) return;
    const RobotDescription::Head& head = input<RobotDescription>().head;
    const JointAngles& joints = input<JointAngles>();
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

    const fovea::CellIndex low = grid.clamp(grid.cellOf({pose.x - params.maxDistance, pose.y - params.maxDistance}));
    const fovea::CellIndex high = grid.clamp(grid.cellOf({pose.x + params.maxDistance, pose.y + params.maxDistance}));
    // Lattice aligned to the grid origin, so that the sampled cells do not jitter with the robot.
    const int firstColumn = (low.x() + stride - 1) / stride * stride;
    const int firstRow = (low.y() + stride - 1) / stride * stride;
    for (int row = firstRow; row <= high.y(); row += stride) {
      const double dy = grid.origin().y() + (row + 0.5) * grid.cellSize() - pose.y;
      for (int column = firstColumn; column <= high.x(); column += stride) {
        const double h = map.entropy[grid.index(column, row)];
        if (!(h > 0.0) || (list.size() == k && h <= list.back().score)) continue;
        const double dx = grid.origin().x() + (column + 0.5) * grid.cellSize() - pose.x;
        const double d2 = dx * dx + dy * dy;
        if (d2 < min2 || d2 > max2) continue;
        const Eigen::Vector2d relative(c * dx + s * dy, -s * dx + c * dy);
        const double pan = fastAtan2(relative.y() - head.neckOffset.y(), relative.x() - head.neckOffset.x());
        if (pan < head.panMin || pan > head.panMax) continue;
        const double distance = std::sqrt(d2);
        const double tilt = fastAtan2(cameraHeight, distance) - head.cameraPitch;
        if (tilt < head.tiltMin || tilt > head.tiltMax) continue;
        const double weight = triangle(distance, params.preferredDistance, params.distanceHalfWidth) *
                              triangle(pan, 0.0, params.bearingHalfWidth) *
                              triangle(tilt - currentTilt, 0.0, params.tiltChangeHalfWidth) *
                              triangle(pan - currentPan, 0.0, params.panChangeHalfWidth);
        GazeCandidate candidate;
        candidate.position = grid.centreOf({column, row});
        candidate.relative = relative;
        candidate.entropy = h;
        candidate.weight = weight;
        candidate.score = weight * h;
        insert(list, candidate, k, suppression2);
      }
    }
  }

  /// Equation (6) order with suppression: see the file comment.
  static void insert(std::vector<GazeCandidate>& list, const GazeCandidate& candidate, std::size_t k, double suppression2) {
    if (list.size() == k && candidate.score <= list.back().score) return;
    for (const GazeCandidate& other : list) {
      if ((other.position - candidate.position).squaredNorm() < suppression2 && other.score >= candidate.score) return;
    }
    std::erase_if(list, [&](const GazeCandidate& other) {
      return (other.position - candidate.position).squaredNorm() < suppression2;
    });
    const auto at = std::find_if(list.begin(), list.end(), [&](const GazeCandidate& other) { return other.score < candidate.score; });
    list.insert(at, candidate);
    if (list.size() > k) list.pop_back();
  }

  std::array<float, kTableSize> table_{};
  std::vector<float> lastInView_;   // s, per map cell: when its centre was last inside the camera footprint (front cells only)
  fovea::GridGeometry lastGeometry_;
};

FOVEA_MODULE(EntropyMapProvider, "Fused entropy map (occupancy entropy, landmarks by pose uncertainty, ball by age and spread, role factors) and the best-K gaze candidates")
