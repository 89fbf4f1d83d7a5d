// The fused entropy map and the gaze candidate list (paper section VI, equations (2)-(6);
// docs/gaze.md).
//
// Entropy map, per cell of the ObstacleMap's grid:
//   H = f_occ * H_occ(p) + sum of the landmark and ball blobs at the cell + path gain   [bits]
// H_occ is equation (2), read from a 4096-entry table over p (the error of the table is below
// 0.01 bit except within 1e-3 of p = 0 and 1, where it is below 0.015). Static knowledge: one
// isotropic Gaussian blob (landmarkSigma) per goal post and landmark pole, of height
//   f_landmark * landmarkGain * min(1, sqrt(u^T P u) / poseSigmaFull + sigma_theta / headingSigmaFull),
// u the unit vector from the robot to the landmark and P the position covariance from RobotPose's
// principal axes (u^T P u = sum_k lambda_k (u . e_k)^2): a landmark seen along the most uncertain
// direction constrains the pose where it is least known, so it weighs most; heading uncertainty
// makes every landmark worth seeing. Field line features (FieldFeatures.h: every L, T and X
// intersection and the centre circle, within lineFeatureRange of the robot and not nearer than
// minDistance) get blobs of the same shape, of height
//   f_landmark * lineFeatureGain * min(1, sqrt(lambda_max) / poseSigmaFull + sigma_theta / headingSigmaFull),
// lambda_max the largest eigenvalue of P. What a feature is worth differs from a post's: a post
// seen from the robot is one point whose distance is the least certain part of its percept, so
// it is weighed by the uncertainty along its direction; an intersection fixes the position along
// both of its lines, and the circle with the halfway line through its centre fixes it along any
// direction, so they are weighed by the position's most uncertain axis wherever they lie; an L's
// or T's orientation (and the halfway line across the circle) gives the heading as well. A
// straight line without an end in view fixes only the offset across it and the heading modulo a
// half turn; lines are not targets of their own: the robot sees some line wherever it looks on
// the field, and the intersections are where the lines meet. The penalty and centre marks are
// left out: a 10 cm cross that LinePerceptor finds in about half the views within 3 m
// (docs/vision.md), where the circle round the centre mark is found in two of three.
// lineFeatureRange (3 m) is where that table's found share of intersections falls from 90 % to
// about 60 % and their position error grows from 0.015 to 0.06-0.09 m. lineFeatureGain 0 switches
// the features off, and is the default: at 0.5 and 1 bit no localization figure improved on the
// 2024 loops, the calibrated Table II or an uncertain start, while Table II's front lost 0.3
// points (fitted, docs/gaze.md "Line features, measured"). The paper's method keeps them off in
// any case: its static knowledge is the posts and poles.
// Dynamic knowledge: the ball's position covariance widened by ballMinSigma (so a fresh, precise
// ball is still a target, not a single cell) and shrunk to at most ballMaxSigma (an unknown ball
// must not paint the whole field), of height
//   f_ball * ballGain * max(ballMinWeight, min(1, age / ballAgeFull), min(1, sigma_max / ballSigmaFull)),
// so the ball pulls the gaze back as its estimate ages or spreads. A ball never seen adds nothing:
// the occupancy entropy already drives the search. The role factors (f_occ, f_landmark, f_ball)
// come from `roleFactors` for the RobotRole (or the `role` parameter without a role provider).
// The way ahead, the cells along the next metres of the planned Path, gains bits with the time
// they were last in the camera's view (PathFront): what the robot is about to walk into is what it
// should have seen; a robot with no path (standing) adds nothing.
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
// Pan sectors (fovea's addition to equation (6)'s list, panSectorWidth 0 switches it off): the
// head's pan range is cut into equal sectors no wider than panSectorWidth (1.6 rad: three sectors
// of 1.57 rad on the +-135 deg head; fitted, chosen over 1.1 rad, about the camera's horizontal
// field of view, on Table II's ball validity on the calibrated robot and map-quality's recall,
// seeds 1-5, docs/experiments.md), and a sector that holds no
// candidate of the best-K list adds its best-scoring cell. The weights still rank the cells inside
// a sector; the sectors only make sure that the list spans the whole reachable range. Without
// them all K candidates lay beside the current gaze (the pan-change triangle gives a cell 1 rad
// away about 0.1 while a cell's entropy is at most 1 bit), so FOVE, which integrates the
// footprint's information, never got an unseen area to choose (docs/mapping.md "The gaze that
// never looks left"). A sector's cell may lie closer than suppressionDistance to a list candidate
// in the neighbouring sector.
//
// Cost per cycle: the table lookup over the whole grid (what equation (2) needs for the full map
// and the Fig. 5 panels), the blobs' few thousand cells, and the feasible disc at candidateSpacing
// (about 6000 cells at 4.5 m and 0.1 m), where a cell is rejected by one comparison when its H
// cannot beat the K-th score (w <= 1). Nothing is done per cell outside the grid or the disc.
// With line features on, the field's features are derived on the first cycle and kept (the field
// file does not change during a run; SelfLocator keeps its model the same way); their blobs cost
// a few microseconds (GazeBench's lines:1 against lines:0, docs/gaze.md).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "EntropyMapProviderParameters.h"
#include "GazeCandidateSearch.h"
#include "PathFront.h"
#include "fovea/Module.h"
#include "fovea/math/GaussianStamp.h"
#include "representations/behavior/EntropyMap.h"
#include "representations/behavior/GazeCandidates.h"
#include "representations/behavior/Path.h"
#include "representations/behavior/RobotRole.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FieldFeatures.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/RobotDescription.h"

namespace {

constexpr int kTableSize = 4096;

}  // namespace

class EntropyMapProvider : public fovea::Module<EntropyMapProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&EntropyMapProvider::obstacleMap_)
        .require(&EntropyMapProvider::pose_)
        .require(&EntropyMapProvider::field_)
        .require(&EntropyMapProvider::robot_);
    d.require(&EntropyMapProvider::joints_).require(&EntropyMapProvider::frame_);
    d.use(&EntropyMapProvider::ball_)
        .use(&EntropyMapProvider::role_)
        .use(&EntropyMapProvider::cameraMatrix_)
        .use(&EntropyMapProvider::cameraInfo_)
        .use(&EntropyMapProvider::path_);
    d.provide(&EntropyMapProvider::entropy_).provide(&EntropyMapProvider::candidates_);
    d.parameter("roleFactors", &Params::roleFactors,
                "per role (goalie, striker, defender): factors for [occupancy entropy, landmarks, ball]")
        .range(0.0, 100.0);
    d.parameter("role", &Params::role, "role whose factors apply when no module provides RobotRole");
    d.parameter("landmarkGain", &Params::landmarkGain, "landmark blob height at full pose uncertainty")
        .withUnit("bit")
        .range(0.0, 100.0);
    d.parameter("landmarkSigma", &Params::landmarkSigma, "radius (1 sigma) of a landmark blob")
        .withUnit("m")
        .range(0.01, 5.0);
    d.parameter("poseSigmaFull", &Params::poseSigmaFull, "position sigma along a landmark at which it weighs fully")
        .withUnit("m")
        .range(1e-3, 100.0);
    d.parameter("headingSigmaFull", &Params::headingSigmaFull, "heading sigma at which every landmark weighs fully")
        .withUnit("rad")
        .range(1e-3, 10.0);
    d.parameter("lineFeatureGain", &Params::lineFeatureGain,
                "blob height of a line intersection or the centre circle at full pose uncertainty (0: off)")
        .withUnit("bit")
        .range(0.0, 100.0);
    d.parameter("lineFeatureRange", &Params::lineFeatureRange,
                "farthest line intersection or centre circle, from the robot, that gets a blob")
        .withUnit("m")
        .range(0.0, 20.0);
    d.parameter("ballGain", &Params::ballGain, "ball blob height at full ball uncertainty")
        .withUnit("bit")
        .range(0.0, 100.0);
    d.parameter("ballMinSigma", &Params::ballMinSigma, "sigma added to the ball's position uncertainty")
        .withUnit("m")
        .range(0.01, 5.0);
    d.parameter("ballMaxSigma", &Params::ballMaxSigma, "largest sigma of the ball blob")
        .withUnit("m")
        .range(0.01, 10.0);
    d.parameter("ballSigmaFull", &Params::ballSigmaFull, "ball position sigma at which the ball weighs fully")
        .withUnit("m")
        .range(1e-3, 100.0);
    d.parameter("ballAgeFull", &Params::ballAgeFull,
                "time since the ball was seen at which it weighs fully (0: no age term)")
        .withUnit("s")
        .range(0.0, 1000.0);
    d.parameter("ballMinWeight", &Params::ballMinWeight, "share of the ball weight kept right after seeing it")
        .range(0.0, 1.0);
    d.parameter("pathGain", &Params::pathGain,
                "bits a cell along the planned path gains when out of view for pathWindow (0: off)")
        .withUnit("bit")
        .range(0.0, 100.0);
    d.parameter("pathWindow", &Params::pathWindow, "time out of view at which a path cell's gain is full")
        .withUnit("s")
        .range(1e-3, 600.0);
    d.parameter("pathLength", &Params::pathLength, "how far along the planned path, from the robot, cells gain")
        .withUnit("m")
        .range(0.0, 20.0);
    d.parameter("pathCorridor", &Params::pathCorridor, "half-width of the corridor along the path whose cells gain")
        .withUnit("m")
        .range(0.0, 5.0);
    d.parameter("stampSigmas", &Params::stampSigmas, "Mahalanobis radius up to which blobs are laid on the map")
        .range(0.5, 5.0);
    d.parameter("candidates", &Params::candidates, "size K of the candidate list").range(1, 64);
    d.parameter("suppressionDistance", &Params::suppressionDistance, "least distance between two candidates")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("candidateSpacing", &Params::candidateSpacing,
                "lattice spacing of the cells tried as candidates (at least one cell)")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("minDistance", &Params::minDistance, "nearest feasible gaze point").withUnit("m").range(0.0, 20.0);
    d.parameter("maxDistance", &Params::maxDistance, "farthest feasible gaze point").withUnit("m").range(0.1, 20.0);
    d.parameter("preferredDistance", &Params::preferredDistance, "peak of the distance triangle w_d")
        .withUnit("m")
        .range(0.0, 20.0);
    d.parameter("distanceHalfWidth", &Params::distanceHalfWidth, "half width of w_d").withUnit("m").range(1e-3, 100.0);
    d.parameter("bearingHalfWidth", &Params::bearingHalfWidth, "half width of w_beta (peak straight ahead)")
        .withUnit("rad")
        .range(1e-3, 10.0);
    d.parameter("tiltChangeHalfWidth", &Params::tiltChangeHalfWidth, "half width of w_head,alpha over the tilt change")
        .withUnit("rad")
        .range(1e-3, 10.0);
    d.parameter("panChangeHalfWidth", &Params::panChangeHalfWidth, "half width of w_head,beta over the pan change")
        .withUnit("rad")
        .range(1e-3, 10.0);
    d.parameter("weightFloor", &Params::weightFloor, "least value of each triangular weight").range(0.0, 1.0);
    d.parameter("panSectorWidth", &Params::panSectorWidth,
                "widest pan sector whose best cell joins the candidates when the list has none there (0: off, the "
                "paper's list only)")
        .withUnit("rad")
        .range(0.0, 10.0);
  }

  void initialize() override {
    for (const char* role : {"goalie", "striker", "defender"}) {
      const auto it = params.roleFactors.find(role);
      if (it == params.roleFactors.end())
        throw std::invalid_argument(std::string("roleFactors: no entry for role '") + role + "'");
      if (it->second.size() != 3) {
        throw std::invalid_argument(std::string("roleFactors.") + role +
                                    ": expected [occupancy, landmarks, ball], got " +
                                    std::to_string(it->second.size()) + " values");
      }
    }
    for (const auto& entry : params.roleFactors) {
      if (!roleFromName(entry.first)) {
        throw std::invalid_argument("roleFactors: unknown role '" + entry.first +
                                    "' (expected goalie, striker or defender)");
      }
    }
    if (!roleFromName(params.role)) throw std::invalid_argument("role: unknown role '" + params.role + "'");
    if (params.minDistance >= params.maxDistance) throw std::invalid_argument("minDistance must be below maxDistance");
    for (int i = 0; i < kTableSize; ++i)
      table_[i] = static_cast<float>(shannonEntropy(static_cast<double>(i) / (kTableSize - 1)));
  }

  void update() override {
    const ObstacleMap& map = *obstacleMap_;
    EntropyMap& out = *entropy_;
    const std::string role = role_.provided() ? std::string(roleName(role_->role)) : params.role;
    const std::vector<double>& factors = params.roleFactors.at(role);
    out.role = role;
    out.time = frame_->time;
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
    front_.add(out, *pose_, robot_->body.radius, path_.provided() ? &*path_ : nullptr,
               cameraMatrix_.provided() ? &*cameraMatrix_ : nullptr, cameraInfo_.provided() ? &*cameraInfo_ : nullptr,
               params);

    GazeCandidates& candidates = *candidates_;
    candidates.time = out.time;
    findGazeCandidates(out, *pose_, robot_->head, *joints_, params, candidates.candidates);
  }

 private:
  void addLandmarks(EntropyMap& out, double factor) {
    const RobotPose& pose = *pose_;
    const FieldDimensions& field = *field_;
    if (!(factor > 0.0) || !std::isfinite(pose.x) || !std::isfinite(pose.y)) return;
    const double headingSigma = std::sqrt(std::max(0.0, pose.covariance(2, 2)));
    const double headingTerm = std::isfinite(headingSigma) ? headingSigma / params.headingSigmaFull : 1.0;
    const Eigen::Matrix2d cov = Eigen::Matrix2d::Identity() * (params.landmarkSigma * params.landmarkSigma);
    const Eigen::Vector2d robot(pose.x, pose.y);
    // positionSigma: m, the pose's position uncertainty that seeing the target would reduce.
    auto add = [&](const Eigen::Vector2d& position, double gain, double positionSigma) {
      double uncertainty = positionSigma / params.poseSigmaFull + headingTerm;
      if (!std::isfinite(uncertainty)) uncertainty = 1.0;
      const double weight = factor * gain * std::min(1.0, uncertainty);
      if (weight > 0.0) out.sources.push_back({EntropySource::Kind::landmark, position, cov, weight});
    };
    auto addPost = [&](const Eigen::Vector2d& position) {
      const Eigen::Vector2d toLandmark = position - robot;
      const double distance = toLandmark.norm();
      double along = 0.0;  // m^2, u^T P u
      if (distance > 1e-6) {
        const Eigen::Vector2d u = toLandmark / distance;
        for (int k = 0; k < 2; ++k) {
          const double projection = u.dot(pose.positionEigenvectors.col(k));
          along += std::max(0.0, pose.positionEigenvalues[k]) * projection * projection;
        }
      }
      add(position, params.landmarkGain, std::sqrt(along));
    };
    for (const FieldGoal& goal : field.goals) {
      addPost(goal.leftPost);
      addPost(goal.rightPost);
    }
    for (const FieldPole& pole : field.poles) addPost(pole.position);

    if (!(params.lineFeatureGain > 0.0)) return;
    const Eigen::Vector2d& lambda = pose.positionEigenvalues;  // m^2
    const double positionSigma =
        lambda.allFinite() ? std::sqrt(std::max({0.0, lambda[0], lambda[1]})) : params.poseSigmaFull;
    auto addFeature = [&](const Eigen::Vector2d& position) {
      const double distance = (position - robot).norm();
      if (distance >= params.minDistance && distance <= params.lineFeatureRange)
        add(position, params.lineFeatureGain, positionSigma);
    };
    // The field file does not change during a run: its features are derived once.
    if (!features_) features_ = fieldFeatures(field);
    for (const FieldIntersection& x : features_->intersections) addFeature(x.position);
    if (features_->hasCircle()) addFeature(features_->circleCentre);
  }

  void addBall(EntropyMap& out, double factor) const {
    if (!(factor > 0.0) || !ball_.provided()) return;
    const BallModel& ball = *ball_;
    if (!ball.everSeen || !ball.position.allFinite()) return;
    Eigen::Matrix2d cov = ball.covariance.topLeftCorner<2, 2>();
    if (!cov.allFinite()) cov = Eigen::Matrix2d::Identity() * (params.ballMaxSigma * params.ballMaxSigma);
    cov = 0.5 * (cov + cov.transpose());
    const double largest =
        0.5 * (cov.trace() + std::sqrt(std::pow(cov(0, 0) - cov(1, 1), 2) + 4.0 * cov(0, 1) * cov(0, 1)));
    const double sigma = std::sqrt(std::max(0.0, largest));
    // ballAgeFull 0 switches the age term off (the paper weighs the ball by its estimate only).
    const double age = std::isfinite(ball.timeSinceLastSeen) ? ball.timeSinceLastSeen : params.ballAgeFull;
    const double ageWeight = params.ballAgeFull > 0.0 ? std::min(1.0, age / params.ballAgeFull) : 0.0;
    const double uncertainty = std::max({params.ballMinWeight, ageWeight, std::min(1.0, sigma / params.ballSigmaFull)});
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

  fovea::In<ObstacleMap> obstacleMap_;
  fovea::In<RobotPose> pose_;
  fovea::In<FieldDimensions> field_;
  std::optional<FieldFeatures> features_;  ///< fieldFeatures(*field_), on first use
  fovea::In<RobotDescription> robot_;
  fovea::In<JointAngles> joints_;
  fovea::In<FrameInfo> frame_;
  fovea::In<BallModel> ball_;
  fovea::In<RobotRole> role_;
  fovea::In<CameraMatrix> cameraMatrix_;
  fovea::In<CameraInfo> cameraInfo_;
  fovea::In<Path> path_;
  fovea::Out<EntropyMap> entropy_;
  fovea::Out<GazeCandidates> candidates_;

  std::array<float, kTableSize> table_{};
  PathFront front_;
};

FOVEA_MODULE(EntropyMapProvider,
             "Fused entropy map (occupancy entropy, landmarks by pose uncertainty, ball by age and spread, role "
             "factors) and the best-K gaze candidates")
