// Fuses the obstacle layers named in `layers` into one ObstacleMap and extracts the obstacles.
//
// Combination rule, per cell: the maximum occupancy probability over the layers that know the
// cell (OccupancyLayer::known at the current time); a layer that does not know a cell has no say,
// so unknown never overrides known, and a cell no layer knows is unknown (p = 0.5, known = 0).
// Taking the maximum is conservative: a single source that sees an obstacle (vision, the field's
// static posts, a teammate's reported pose) is enough, and no source can clear another's obstacle,
// which matters because the sources are not independent observations of one state (a teammate's
// footprint and vision both see the same robot; Bayesian multiplication would double count it).
// All layers must share one geometry (the same field and cellSize); otherwise update() fails with
// a message naming both geometries.
//
// ObstacleList: the 8-connected components of known cells with p > obstacleThreshold, each
// reported with its probability-weighted centroid, bounding box, covariance and cell count;
// regions smaller than minCells are dropped. Fusion and extraction cost the map's area.
// With coreThreshold below 1, a region holding several cores (8-connected groups of cells with
// p > coreThreshold) is one obstacle per core: every cell of the region goes to the core that
// reaches it first in a breadth-first growth from all cores at once (ties: the lower core, in
// cell order), so two robots whose stamps touch are listed apart.

#include <Eigen/Core>
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/Grid.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/platform/FrameInfo.h"

namespace {

std::string describe(const fovea::GridGeometry& g) {
  std::ostringstream s;
  s << g.columns() << " x " << g.rows() << " cells of " << g.cellSize() << " m from (" << g.origin().x() << ", "
    << g.origin().y() << ")";
  return s.str();
}

}  // namespace

struct ObstacleMapFusionParameters {
  std::vector<std::string> layers = {"VisionObstacleLayer", "StaticObstacleLayer"};
  double obstacleThreshold = 0.7;  ///< p above which a cell belongs to an obstacle
  int minCells = 1;
  double coreThreshold = 1.0;  ///< p above which a cell is a core of its own obstacle; 1: no splitting
};

class ObstacleMapFusion : public fovea::Module<ObstacleMapFusionParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&ObstacleMapFusion::frame_);
    d.requireEach(&ObstacleMapFusion::layers_, "layers");
    d.provide(&ObstacleMapFusion::map_).provide(&ObstacleMapFusion::list_);
    d.parameter("layers", &Params::layers, "the OccupancyLayer representations to fuse");
    d.parameter("obstacleThreshold", &Params::obstacleThreshold, "p above which a known cell belongs to an obstacle")
        .range(0.5, 1.0);
    d.parameter("minCells", &Params::minCells, "smallest region reported as an obstacle").range(1, 1000000);
    d.parameter("coreThreshold", &Params::coreThreshold,
                "p above which connected cells form a core; a region with several cores is one obstacle per core (1: "
                "no splitting)")
        .range(0.5, 1.0);
  }

  void initialize() override {
    if (params.layers.empty()) throw std::invalid_argument("'layers' names no OccupancyLayer to fuse");
  }

  void update() override {
    const double now = frame_->time;
    const fovea::GridGeometry& grid = layers_[0].geometry;
    for (std::size_t k = 0; k < layers_.size(); ++k) {
      if (!(layers_[k].geometry == grid) || layers_[k].cells.size() != grid.cellCount()) {
        throw std::runtime_error("layer '" + params.layers[k] + "' has " + describe(layers_[k].geometry) + ", but '" +
                                 params.layers.front() + "' has " + describe(grid) +
                                 "; fused layers need the same field and cellSize");
      }
    }

    ObstacleMap& map = *map_;
    map.time = now;
    if (!(map.geometry == grid) || map.probability.size() != grid.cellCount()) {
      map.geometry = grid;
      map.probability.assign(grid.cellCount(), 0.5f);
      map.known.assign(grid.cellCount(), 0);
    }
    const std::size_t n = grid.cellCount();
    for (std::size_t i = 0; i < n; ++i) {
      double p = 0.5;
      bool known = false;
      for (const OccupancyLayer* layer : layers_) {
        if (!layer->known(i, now)) continue;
        const double q = layer->probability(i, now);
        p = known ? std::max(p, q) : q;
        known = true;
      }
      map.probability[i] = static_cast<float>(p);
      map.known[i] = known ? 1 : 0;
    }
    extract(map, *list_);
  }

 private:
  fovea::In<FrameInfo> frame_;
  fovea::InList<OccupancyLayer> layers_;
  fovea::Out<ObstacleMap> map_;
  fovea::Out<ObstacleList> list_;

  void extract(const ObstacleMap& map, ObstacleList& list) {
    const fovea::GridGeometry& grid = map.geometry;
    const std::size_t n = grid.cellCount();
    const float threshold = static_cast<float>(params.obstacleThreshold);
    list.time = map.time;
    list.obstacles.clear();
    visited_.assign(n, 0);
    for (std::size_t seed = 0; seed < n; ++seed) {
      if (visited_[seed] || !map.known[seed] || !(map.probability[seed] > threshold)) continue;
      // Breadth-first flood fill over the 8-neighbourhood.
      region_.assign(1, seed);
      visited_[seed] = 1;
      for (std::size_t head = 0; head < region_.size(); ++head) {
        const fovea::CellIndex c = grid.cellAt(region_[head]);
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const fovea::CellIndex nb(c.x() + dx, c.y() + dy);
            if (!grid.contains(nb)) continue;
            const std::size_t j = grid.index(nb);
            if (visited_[j] || !map.known[j] || !(map.probability[j] > threshold)) continue;
            visited_[j] = 1;
            region_.push_back(j);
          }
        }
      }
      if (static_cast<int>(region_.size()) < params.minCells) continue;
      if (params.coreThreshold >= 1.0 || !splitIntoCores(map)) {
        list.obstacles.push_back(describeRegion(map, region_));
        continue;
      }
      for (const std::vector<std::size_t>& part : parts_)
        if (!part.empty()) list.obstacles.push_back(describeRegion(map, part));
    }
  }

  /// Splits region_ into parts_, one per core; false (parts_ unused) if it has fewer than two.
  bool splitIntoCores(const ObstacleMap& map) {
    const fovea::GridGeometry& grid = map.geometry;
    const float core = static_cast<float>(params.coreThreshold);
    label_.resize(grid.cellCount(), kOutside);
    for (const std::size_t i : region_) label_[i] = kUnassigned;
    // Cores: flood fills over the region's cells above the core threshold.
    queue_.clear();
    int cores = 0;
    for (const std::size_t seed : region_) {
      if (label_[seed] != kUnassigned || !(map.probability[seed] > core)) continue;
      const std::size_t first = queue_.size();
      label_[seed] = cores;
      queue_.push_back(seed);
      for (std::size_t head = first; head < queue_.size(); ++head) {
        forEachNeighbour(grid, queue_[head], [&](std::size_t j) {
          if (label_[j] != kUnassigned || !(map.probability[j] > core)) return;
          label_[j] = cores;
          queue_.push_back(j);
        });
      }
      ++cores;
    }
    if (cores >= 2) {
      // The rest of the region grows from all cores at once.
      for (std::size_t head = 0; head < queue_.size(); ++head) {
        const int owner = label_[queue_[head]];
        forEachNeighbour(grid, queue_[head], [&](std::size_t j) {
          if (label_[j] != kUnassigned) return;
          label_[j] = owner;
          queue_.push_back(j);
        });
      }
      parts_.assign(static_cast<std::size_t>(cores), {});
      for (const std::size_t i : region_) parts_[static_cast<std::size_t>(label_[i])].push_back(i);
    }
    for (const std::size_t i : region_) label_[i] = kOutside;
    return cores >= 2;
  }

  template <class Visit>
  static void forEachNeighbour(const fovea::GridGeometry& grid, std::size_t i, Visit&& visit) {
    const fovea::CellIndex c = grid.cellAt(i);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const fovea::CellIndex nb(c.x() + dx, c.y() + dy);
        if ((dx || dy) && grid.contains(nb)) visit(grid.index(nb));
      }
    }
  }

  static Obstacle describeRegion(const ObstacleMap& map, const std::vector<std::size_t>& region) {
    const fovea::GridGeometry& grid = map.geometry;
    const double cell = grid.cellSize();
    Obstacle o;
    o.cellCount = static_cast<int>(region.size());
    o.min = Eigen::Vector2d::Constant(1e300);
    o.max = Eigen::Vector2d::Constant(-1e300);
    double total = 0.0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d sumSquares = Eigen::Matrix2d::Zero();
    for (const std::size_t i : region) {
      const double w = map.probability[i];
      const Eigen::Vector2d centre = grid.centreOf(grid.cellAt(i));
      total += w;
      sum += w * centre;
      sumSquares += w * centre * centre.transpose();
      o.min = o.min.cwiseMin(centre - Eigen::Vector2d::Constant(0.5 * cell));
      o.max = o.max.cwiseMax(centre + Eigen::Vector2d::Constant(0.5 * cell));
      o.maxProbability = std::max(o.maxProbability, w);
    }
    o.centroid = sum / total;
    o.covariance =
        sumSquares / total - o.centroid * o.centroid.transpose() + Eigen::Matrix2d::Identity() * (cell * cell / 12.0);
    return o;
  }

  static constexpr int kOutside = -1;     ///< label_: not in the region being split
  static constexpr int kUnassigned = -2;  ///< label_: in the region, no core yet
  std::vector<int> label_;
  std::vector<std::size_t> queue_;
  std::vector<std::vector<std::size_t>> parts_;
  std::vector<std::uint8_t> visited_;
  std::vector<std::size_t> region_;
};

FOVEA_MODULE(ObstacleMapFusion, "Fuses obstacle layers into one map (maximum over known cells) and lists the obstacles")
