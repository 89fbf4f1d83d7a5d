// Learns the vision obstacle layer online from camera scanlines (paper section V-C).
//
// Per cycle, for every scanline of the ObstaclePercept, both ends are moved from the robot frame
// into the field frame with the RobotPose mean. Then:
//  - scanlines that ended on an obstacle lay a 2D Gaussian of occupied evidence around the
//    endpoint (GaussianStamp, out to `stampSigmas`); a cell at Mahalanobis distance d gets the
//    weight w = exp(-d^2 / 2) and the evidence (c_o, c_f) += (0.5 + w / 2, 0.5 - w / 2): certain
//    occupancy at the mean, an undecided observation at the rim, never evidence for free space;
//  - a scanline whose obstacle fills the image's bottom row (footBelowImage) says only that the
//    foot lies somewhere on the ground between groundNear (the robot's body) and groundEnd (the
//    bottom row): its Gaussian is the moment match of a foot spread uniformly over that segment,
//    centred on the segment's middle with the segment's variance L^2 / 12 added along it, and
//    laid only on cells whose centres lie alongside the segment. The middle is at most L / 2 off
//    wherever the foot is; the far end, where such a scanline used to be stamped, up to L. Where
//    a cell on the segment is already occupied (explainedOccupancy, on the evidence before the
//    fading), that obstacle, mapped while its foot was in view, is the one below the image:
//    nothing is added, so that no phantom appears between it and the robot. The other scanlines
//    of a run of neighbouring such columns one of which is explained are the same body's sides,
//    whose lines of sight pass beside the front arc the map holds: their segments start at that
//    front's range (markExplainedRuns);
//  - every other scanline marks the cells of its Bresenham line from start to end free,
//    (c_f) += 1 (a foot below the image saw no ground free).
// Update rule: each cell changes at most once per cycle, and occupied wins over free. The mapper
// keeps a per-cell stamp (the number of the cycle that last touched the cell): the Gaussians are
// laid first and record the largest weight per cell; a ray then frees only cells not yet
// stamped this cycle; finally each stamped cell receives its single occupied update. Every
// touched cell counts as observed now. The cost is the cells touched, not the map's area.
//
// Endpoint covariance in the field frame: Sigma = R Sigma_robot R^T + J Sigma_pose J^T +
// (cellSize^2 / 12) I, where R rotates by the pose heading, J = [I | R (-y, x)^T] is the Jacobian
// of the endpoint with respect to the pose (x, y, theta) at the robot-frame endpoint (x, y), and
// the last term is the spread of a point within a cell, which keeps a very precise endpoint from
// falling between cell centres. The free rays ignore the uncertainty, as in the paper.
//
// updateRule "octomap" accumulates OctoMap's clamped log-odds instead (hit 0.7 scaled by w, miss
// 0.4, clamped to [0.12, 0.97]) and leaves everything else the same; with reliabilityTimeout 0 it
// is OctoMap's rule exactly, the baseline for ghost lifetime.
//
// Bad input never reaches the map: a scanline with a non-finite coordinate or covariance, or an
// endpoint covariance wider than maxEndpointSigma, is skipped and counted in the layer's
// rejectedObservations; a cycle with an invalid or non-finite pose changes nothing.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/Bresenham.h"
#include "fovea/math/GaussianStamp.h"
#include "fovea/math/Grid.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

namespace {

constexpr double kExplained = -2.0;  ///< runRange_ of a scanline whose own segment is explained

float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

}  // namespace

struct VisionObstacleMapperParameters {
  double cellSize = 0.05;           ///< m
  double reliabilityTimeout = 4.0;  ///< s
  std::string updateRule = "counting";
  double stampSigmas = 3.0;  ///< Mahalanobis radius of the endpoint Gaussian
  /// p above which a cell is an obstacle that explains a foot below the image: ObstacleMapFusion's
  /// and PathPlanner's default threshold, not varied; the rule was added looking at the
  /// navigation figures (fitted-values list, docs/experiments.md).
  double explainedOccupancy = 0.7;
  double evidenceLimit = 0.0;     ///< largest c_f + c_o per cell, 0: unlimited
  double freePrior = 0.0;         ///< c_0, free evidence a cell holds before it is observed
  double maxEndpointSigma = 1.0;  ///< m
  bool usePoseCovariance = true;
  double hitProbability = 0.7;   ///< octomap rule
  double missProbability = 0.4;  ///< octomap rule
  double clampMin = 0.12;        ///< octomap rule
  double clampMax = 0.97;        ///< octomap rule
};

class VisionObstacleMapper : public fovea::Module<VisionObstacleMapperParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&VisionObstacleMapper::percept_).require(&VisionObstacleMapper::pose_);
    d.require(&VisionObstacleMapper::frame_).require(&VisionObstacleMapper::field_);
    d.provide(&VisionObstacleMapper::layer_, "VisionObstacleLayer");
    d.parameter("cellSize", &Params::cellSize, "grid resolution").withUnit("m").range(0.005, 0.5);
    d.parameter(
         "reliabilityTimeout", &Params::reliabilityTimeout,
         "time without observation after which a cell is unknown again (linear decay of the reliability); 0: never")
        .withUnit("s")
        .range(0.0, 3600.0);
    d.parameter("updateRule", &Params::updateRule, "'counting' (the paper's model) or 'octomap' (clamped log-odds)");
    d.parameter("explainedOccupancy", &Params::explainedOccupancy,
                "a foot below the image adds nothing where a cell on its segment holds evidence above this occupancy "
                "(before the fading); 1: always adds")
        .range(0.5, 1.0);
    d.parameter("stampSigmas", &Params::stampSigmas,
                "Mahalanobis radius out to which an obstacle endpoint adds evidence")
        .range(1.0, 5.0);
    d.parameter("evidenceLimit", &Params::evidenceLimit,
                "counting rule: largest c_f + c_o per cell, older evidence is scaled down beyond it; 0: unlimited")
        .range(0.0, 1e9);
    d.parameter("freePrior", &Params::freePrior,
                "counting rule: free evidence c_0 a cell holds before it is observed, p = c_o / (c_f + c_o + c_0), "
                "so that one frame's stamp is no obstacle; 0: the paper's model")
        .range(0.0, 100.0);
    d.parameter("maxEndpointSigma", &Params::maxEndpointSigma,
                "scanlines whose endpoint standard deviation (largest axis, robot frame) exceeds this are skipped")
        .withUnit("m")
        .range(0.0, 100.0);
    d.parameter("usePoseCovariance", &Params::usePoseCovariance, "spread endpoints by the robot pose's covariance too");
    d.parameter("hitProbability", &Params::hitProbability, "octomap rule: p of a hit").range(0.5, 0.999);
    d.parameter("missProbability", &Params::missProbability, "octomap rule: p of a miss").range(0.001, 0.5);
    d.parameter("clampMin", &Params::clampMin, "octomap rule: lower probability clamp").range(0.001, 0.5);
    d.parameter("clampMax", &Params::clampMax, "octomap rule: upper probability clamp").range(0.5, 0.999);
  }

  void initialize() override {
    if (params.updateRule == "counting") {
      model_ = OccupancyLayer::Model::counting;
    } else if (params.updateRule == "octomap") {
      model_ = OccupancyLayer::Model::logOdds;
    } else {
      throw std::invalid_argument("updateRule '" + params.updateRule +
                                  "' is unknown (expected 'counting' or 'octomap')");
    }
    hitLogOdds_ = logit(params.hitProbability);
    missLogOdds_ = logit(params.missProbability);
  }

  void update() override {
    const double now = frame_->time;
    OccupancyLayer& layer = *layer_;
    prepare(*field_, layer);
    layer.time = now;
    const RobotPose& pose = *pose_;
    if (!pose.valid || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) ||
        !pose.covariance.allFinite()) {
      return;
    }
    // A dropped frame hands the cycle the previous image again; its scanlines carry that image's
    // time and were stamped already (a second stamp would count one view as two).
    if (lastPerceptTime_ && percept_->time <= *lastPerceptTime_) return;
    lastPerceptTime_ = percept_->time;
    if (++cycle_ == 0) {  // the stamp counter wrapped: forget every stamp once
      std::fill(stamp_.begin(), stamp_.end(), 0u);
      cycle_ = 1;
    }

    const fovea::GridGeometry& grid = layer.geometry;
    const Eigen::Rotation2Dd rotation(pose.theta);
    const Eigen::Matrix2d r = rotation.toRotationMatrix();
    const Eigen::Vector2d position(pose.x, pose.y);
    const Eigen::Matrix2d cellSpread = Eigen::Matrix2d::Identity() * (grid.cellSize() * grid.cellSize() / 12.0);
    const double maxVariance = params.maxEndpointSigma * params.maxEndpointSigma;
    // The hot loops work on local copies: a store into the uint32 stamps could otherwise alias
    // the grid's int sizes and the cycle counter and force their reload on every cell.
    std::uint32_t* const stamp = stamp_.data();
    float* const weight = weight_.data();
    std::uint8_t* const footSeen = footSeen_.data();
    const std::uint32_t cycle = cycle_;
    const std::size_t columns = static_cast<std::size_t>(grid.columns());
    auto index = [columns](int column, int row) {
      return static_cast<std::size_t>(row) * columns + static_cast<std::size_t>(column);
    };

    // 1. Accept or reject each scanline; lay the Gaussians of those ending on an obstacle.
    rays_.clear();
    stamped_.clear();
    const std::vector<ObstacleScanline>& scanlines = percept_->scanlines;
    markExplainedRuns(layer, scanlines, position, r, now);
    for (std::size_t k = 0; k < scanlines.size(); ++k) {
      const ObstacleScanline& s = scanlines[k];
      if (!s.groundStart.allFinite() || !s.groundEnd.allFinite() ||
          (s.endsOnObstacle && !s.endCovariance.allFinite()) || (s.footBelowImage && !s.groundNear.allFinite())) {
        ++layer.rejectedObservations;
        continue;
      }
      if (s.endsOnObstacle) {
        // Largest eigenvalue of the symmetrised 2x2 covariance, in closed form,
        // 0.5 (a + c) + sqrt(0.25 (a - c)^2 + b^2) <= maxVariance, tested without the root.
        const double a = s.endCovariance(0, 0);
        const double c = s.endCovariance(1, 1);
        const double b = 0.5 * (s.endCovariance(0, 1) + s.endCovariance(1, 0));
        const double margin = maxVariance - 0.5 * (a + c);
        if (!(margin >= 0.0 && 0.25 * (a - c) * (a - c) + b * b <= margin * margin)) {
          ++layer.rejectedObservations;
          continue;
        }
      }
      const bool segment = s.endsOnObstacle && s.footBelowImage;
      if (!segment) rays_.push_back({position + r * s.groundStart, position + r * s.groundEnd});
      if (!s.endsOnObstacle) continue;
      Eigen::Vector2d near = s.groundNear;  // robot frame
      if (segment && runRange_[k] == kExplained) continue;
      if (segment && runRange_[k] >= 0.0) {
        // A neighbour in its run met the body's mapped front at this range: the foot is no nearer.
        const double n = s.groundNear.norm();
        const double f = s.groundEnd.norm();
        const double t = f > n ? std::clamp((runRange_[k] - n) / (f - n), 0.0, 1.0) : 1.0;
        near = s.groundNear + t * (s.groundEnd - s.groundNear);
      }
      Eigen::Vector2d foot = s.groundEnd;  // robot frame
      Eigen::Matrix2d footCovariance = s.endCovariance;
      const Eigen::Vector2d along = s.groundEnd - near;
      if (segment) {
        foot = 0.5 * (near + s.groundEnd);
        footCovariance += along * along.transpose() / 12.0;
      }
      const Eigen::Vector2d end = position + r * foot;
      Eigen::Matrix2d covariance = r * footCovariance * r.transpose() + cellSpread;
      if (params.usePoseCovariance) {
        // J Sigma_pose J^T with J = [I | j], written out: the position block, the two
        // position-heading cross terms and the heading variance along j.
        const Eigen::Vector2d j = r * Eigen::Vector2d(-foot.y(), foot.x());
        const Eigen::Matrix3d& p = pose.covariance;
        covariance += p.topLeftCorner<2, 2>() + p.block<2, 1>(0, 2) * j.transpose() + j * p.block<1, 2>(2, 0) +
                      p(2, 2) * (j * j.transpose());
      }
      // The segment in the field frame, as its middle and its half length along a unit direction;
      // a cell alongside it projects within half a cell beyond its ends.
      const Eigen::Vector2d direction =
          along.norm() > 0.0 ? Eigen::Vector2d(r * along.normalized()) : Eigen::Vector2d::Zero();
      const double reach = 0.5 * along.norm() + 0.5 * grid.cellSize();
      fovea::GaussianStamp(end, covariance, params.stampSigmas).visit(grid, [&](int column, int row, double w, double) {
        if (segment && std::abs((grid.centreOf({column, row}) - end).dot(direction)) > reach) return;
        const std::size_t i = index(column, row);
        if (stamp[i] != cycle) {
          stamp[i] = cycle;
          weight[i] = static_cast<float>(w);
          footSeen[i] = segment ? 0 : 1;
          stamped_.push_back(i);
        } else {
          weight[i] = std::max(weight[i], static_cast<float>(w));
          if (!segment) footSeen[i] = 1;
        }
      });
    }

    // 2. Free space along every ray, for the cells no Gaussian claimed this cycle.
    const OccupancyLayer::Observer observe(layer, now);
    const float missLogOdds = missLogOdds_;
    for (const Ray& ray : rays_) {
      fovea::bresenhamLine(grid, ray.start, ray.end, [=](int column, int row) {
        const std::size_t i = index(column, row);
        if (stamp[i] == cycle) return;
        stamp[i] = cycle;
        observe(i, 0.0f, 1.0f, missLogOdds);
      });
    }

    // 3. One occupied update per stamped cell, with its largest weight. A segment's evidence
    // never lowers a cell's occupancy: where the foot is below the image nothing was seen free,
    // and its undecided rim, (0.5 + w/2, 0.5 - w/2) with a small w, would otherwise wear down the
    // obstacle mapped there while its foot was in view (a pole the robot passes was eroded
    // below the planner's threshold and walked into). Adding (a, 1 - a) raises c_o / (c_f + c_o +
    // c_0) exactly when a is at least that ratio.
    for (const std::size_t i : stamped_) {
      const float w = weight[i];
      if (!footSeen[i] && model_ == OccupancyLayer::Model::counting && layer.known(i, now) &&
          layer.cells[i].occupied >=
              (0.5f + 0.5f * w) * (layer.cells[i].occupied + layer.cells[i].free + static_cast<float>(layer.freePrior)))
        continue;
      observe(i, 0.5f + 0.5f * w, 0.5f - 0.5f * w, w * hitLogOdds_);
    }
  }

 private:
  /// Per scanline, in runRange_: kExplained for a foot below the image whose segment meets an
  /// obstacle already mapped (explained); for the other scanlines of its run, the nearest range
  /// (m from the robot) at which a scanline of the run met it; -1 otherwise. A run is consecutive
  /// foot-below-image scanlines (neighbouring image columns, left to right, each filled by black
  /// from the bottom row up, no column between them that saw the ground): one body filling the
  /// bottom of the image, or bodies overlapping in view with nothing seen between them. Its outer
  /// columns are the body's sides, whose lines of sight pass beside the front arc the map holds
  /// (the foot points seen, not the hidden sides): their foot is no nearer than that front, and
  /// their segments start there. Stamped from the robot's body on, their middles were a phantom
  /// between the body and the robot (look-at-ball, goal scene, seed 1: docs/navigation.md).
  void markExplainedRuns(const OccupancyLayer& layer, const std::vector<ObstacleScanline>& scanlines,
                         const Eigen::Vector2d& position, const Eigen::Matrix2d& r, double now) {
    runRange_.assign(scanlines.size(), -1.0);
    if (params.explainedOccupancy >= 1.0) return;
    auto belowImage = [](const ObstacleScanline& s) {
      return s.endsOnObstacle && s.footBelowImage && s.groundNear.allFinite() && s.groundEnd.allFinite();
    };
    for (std::size_t k = 0; k < scanlines.size();) {
      if (!belowImage(scanlines[k])) {
        ++k;
        continue;
      }
      std::size_t e = k;
      double nearest = std::numeric_limits<double>::infinity();
      for (; e < scanlines.size() && belowImage(scanlines[e]); ++e) {
        const double range = explained(layer, position + r * scanlines[e].groundNear,
                                       position + r * scanlines[e].groundEnd, position, now);
        if (range < 0.0) continue;
        runRange_[e] = kExplained;
        nearest = std::min(nearest, range);
      }
      if (std::isfinite(nearest)) {
        for (std::size_t m = k; m < e; ++m)
          if (runRange_[m] != kExplained) runRange_[m] = nearest;
      }
      k = e;
    }
  }

  /// The distance from `origin` of the nearest cell on the segment from `near` to `far` (field
  /// frame) that is already mapped occupied (p above explainedOccupancy at `now`), -1 if none: "an
  /// obstacle somewhere on the segment" is then the obstacle mapped there while its foot was in
  /// view, and says nothing new about any cell.
  double explained(const OccupancyLayer& layer, const Eigen::Vector2d& near, const Eigen::Vector2d& far,
                   const Eigen::Vector2d& origin, double now) const {
    double found = -1.0;
    fovea::bresenhamLine(layer.geometry, near, far, [&](int column, int row) {
      if (found >= 0.0) return;
      // The evidence's own occupancy, p before the fading: fading says how current the cell is,
      // not whether an obstacle was seen there, and the faded p fell below explainedOccupancy
      // 2.4 s after the last look, while the gaze was elsewhere.
      const std::size_t i = layer.geometry.index(column, row);
      const double reliability = layer.reliability(i, now);
      if (reliability > 0.0 && 0.5 + (layer.probability(i, now) - 0.5) / reliability > params.explainedOccupancy)
        found = (layer.geometry.centreOf({column, row}) - origin).norm();
    });
    return found;
  }

  fovea::In<ObstaclePercept> percept_;
  fovea::In<RobotPose> pose_;
  fovea::In<FrameInfo> frame_;
  fovea::In<FieldDimensions> field_;
  fovea::Out<OccupancyLayer> layer_;

  struct Ray {
    Eigen::Vector2d start;
    Eigen::Vector2d end;
  };

  // The grid covers the carpet (field plus border strip); it is rebuilt, and the layer reset,
  // only when the field or the resolution changes.
  void prepare(const FieldDimensions& field, OccupancyLayer& layer) {
    const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
    const fovea::GridGeometry grid = fovea::GridGeometry::covering(-half, half, params.cellSize);
    layer.model = model_;
    layer.reliabilityTimeout = params.reliabilityTimeout;
    layer.evidenceLimit = params.evidenceLimit;
    layer.freePrior = params.freePrior;
    layer.logOddsMin = logit(params.clampMin);
    layer.logOddsMax = logit(params.clampMax);
    if (grid == layer.geometry && layer.cells.size() == grid.cellCount()) return;
    layer.reset(grid);
    stamp_.assign(grid.cellCount(), 0u);
    weight_.assign(grid.cellCount(), 0.0f);
    footSeen_.assign(grid.cellCount(), 0);
    cycle_ = 0;
  }

  OccupancyLayer::Model model_ = OccupancyLayer::Model::counting;
  float hitLogOdds_ = 0.0f;
  float missLogOdds_ = 0.0f;
  std::vector<std::uint32_t> stamp_;    ///< per cell: the cycle that last touched it
  std::vector<float> weight_;           ///< per cell: largest Gaussian weight of the stamping cycle
  std::vector<std::uint8_t> footSeen_;  ///< per cell: 1 if a seen foot's Gaussian, not only a segment, stamped it
  std::vector<std::size_t> stamped_;    ///< cells stamped by a Gaussian this cycle
  std::vector<double> runRange_;        ///< per scanline of the percept: markExplainedRuns
  std::vector<Ray> rays_;
  std::uint32_t cycle_ = 0;
  std::optional<double> lastPerceptTime_;  ///< s, image time of the last percept stamped
};

FOVEA_MODULE(VisionObstacleMapper, "Counting-model occupancy layer from camera scanlines")
