// Learns the vision obstacle layer online from camera scanlines (paper section V-C).
//
// Per cycle, for every scanline of the ObstaclePercept, both ends are moved from the robot frame
// into the field frame with the RobotPose mean. Then:
//  - scanlines that ended on an obstacle lay a 2D Gaussian of occupied evidence around the
//    endpoint (GaussianStamp, out to `stampSigmas`); a cell at Mahalanobis distance d gets the
//    weight w = exp(-d^2 / 2) and the evidence (c_o, c_f) += (0.5 + w / 2, 0.5 - w / 2): certain
//    occupancy at the mean, an undecided observation at the rim, never evidence for free space;
//  - every scanline marks the cells of its Bresenham line from start to end free, (c_f) += 1.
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

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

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

float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

}  // namespace

struct VisionObstacleMapperParameters {
  double cellSize = 0.05;            ///< m
  double reliabilityTimeout = 4.0;   ///< s
  std::string updateRule = "counting";
  double stampSigmas = 3.0;          ///< Mahalanobis radius of the endpoint Gaussian
  double evidenceLimit = 0.0;        ///< largest c_f + c_o per cell, 0: unlimited
  double freePrior = 0.5;            ///< c_0, free evidence a cell holds before it is observed
  double maxEndpointSigma = 1.0;     ///< m
  bool usePoseCovariance = true;
  double hitProbability = 0.7;       ///< octomap rule
  double missProbability = 0.4;      ///< octomap rule
  double clampMin = 0.12;            ///< octomap rule
  double clampMax = 0.97;            ///< octomap rule
};

class VisionObstacleMapper : public fovea::Module<VisionObstacleMapperParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&VisionObstacleMapper::percept_).require(&VisionObstacleMapper::pose_);
    d.require(&VisionObstacleMapper::frame_).require(&VisionObstacleMapper::field_);
    d.provide(&VisionObstacleMapper::layer_, "VisionObstacleLayer");
    d.parameter("cellSize", &Params::cellSize, "grid resolution").withUnit("m").range(0.005, 0.5);
    d.parameter("reliabilityTimeout", &Params::reliabilityTimeout,
                "time without observation after which a cell is unknown again (linear decay of the reliability); 0: never")
        .withUnit("s")
        .range(0.0, 3600.0);
    d.parameter("updateRule", &Params::updateRule, "'counting' (the paper's model) or 'octomap' (clamped log-odds)");
    d.parameter("stampSigmas", &Params::stampSigmas, "Mahalanobis radius out to which an obstacle endpoint adds evidence")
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
      throw std::invalid_argument("updateRule '" + params.updateRule + "' is unknown (expected 'counting' or 'octomap')");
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
    const std::uint32_t cycle = cycle_;
    const std::size_t columns = static_cast<std::size_t>(grid.columns());
    auto index = [columns](int column, int row) {
      return static_cast<std::size_t>(row) * columns + static_cast<std::size_t>(column);
    };

    // 1. Accept or reject each scanline; lay the Gaussians of those ending on an obstacle.
    rays_.clear();
    stamped_.clear();
    for (const ObstacleScanline& s : percept_->scanlines) {
      if (!s.groundStart.allFinite() || !s.groundEnd.allFinite() || (s.endsOnObstacle && !s.endCovariance.allFinite())) {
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
      const Eigen::Vector2d start = position + r * s.groundStart;
      const Eigen::Vector2d end = position + r * s.groundEnd;
      rays_.push_back({start, end});
      if (!s.endsOnObstacle) continue;
      Eigen::Matrix2d covariance = r * s.endCovariance * r.transpose() + cellSpread;
      if (params.usePoseCovariance) {
        // J Sigma_pose J^T with J = [I | j], written out: the position block, the two
        // position-heading cross terms and the heading variance along j.
        const Eigen::Vector2d j = r * Eigen::Vector2d(-s.groundEnd.y(), s.groundEnd.x());
        const Eigen::Matrix3d& p = pose.covariance;
        covariance += p.topLeftCorner<2, 2>() + p.block<2, 1>(0, 2) * j.transpose() + j * p.block<1, 2>(2, 0) +
                      p(2, 2) * (j * j.transpose());
      }
      fovea::GaussianStamp(end, covariance, params.stampSigmas).visit(grid, [&](int column, int row, double w, double) {
        const std::size_t i = index(column, row);
        if (stamp[i] != cycle) {
          stamp[i] = cycle;
          weight[i] = static_cast<float>(w);
          stamped_.push_back(i);
        } else {
          weight[i] = std::max(weight[i], static_cast<float>(w));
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

    // 3. One occupied update per stamped cell, with its largest weight.
    for (const std::size_t i : stamped_) {
      const float w = weight[i];
      observe(i, 0.5f + 0.5f * w, 0.5f - 0.5f * w, w * hitLogOdds_);
    }
  }

 private:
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
    cycle_ = 0;
  }

  OccupancyLayer::Model model_ = OccupancyLayer::Model::counting;
  float hitLogOdds_ = 0.0f;
  float missLogOdds_ = 0.0f;
  std::vector<std::uint32_t> stamp_;  ///< per cell: the cycle that last touched it
  std::vector<float> weight_;         ///< per cell: largest Gaussian weight of the stamping cycle
  std::vector<std::size_t> stamped_;  ///< cells stamped by a Gaussian this cycle
  std::vector<Ray> rays_;
  std::uint32_t cycle_ = 0;
};

FOVEA_MODULE(VisionObstacleMapper, "Counting-model occupancy layer from camera scanlines")
