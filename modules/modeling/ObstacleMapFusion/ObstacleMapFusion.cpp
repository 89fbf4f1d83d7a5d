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
//
// Two kinds of neighbours touch in the map and must still be listed apart:
// - A robot beside a goal post. The layers named in separateLayers (StaticObstacleLayer in
//   configs/default.yaml) hold objects whose place is known exactly; vision never maps them
//   (ObstaclePerceptor ends a scanline free at a post's foot), so evidence of another layer that
//   touches such an object is something else. A cell such a layer claims (knows with
//   p > obstacleThreshold) only connects with cells that layer claims too, and the rest of the
//   region with the rest: the post and the robot beside it are two obstacles.
// - Two robots side by side, whose stamps form one region. With coreDepth > 0 a region is split
//   by its occupancy maxima: flooded from the top down, a maximum whose peak rises at least
//   coreDepth above the saddle where it meets a higher one is an obstacle of its own, a lower
//   bump on a flank joins its higher neighbour; each cell goes to the part it is flooded from (a
//   cell between two parts to the one with the higher peak; ties: the lower cell index). A depth
//   rather than an absolute core threshold: a far robot's stamp is a flat hill that may not reach
//   a fixed level at all, and a near pair's two hills may both exceed it joined by a saddle just
//   below, where a small bump of one stamp is just as deep.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <bit>
#include <boost/sort/spreadsort/integer_sort.hpp>
#include <cstdint>
#include <optional>
#include <span>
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
  std::vector<std::string> separateLayers;  ///< layers of exactly placed objects, never joined to other evidence
  /// Depth of an occupancy maximum below its peak at which it is an obstacle of its own; 0: no splitting.
  /// 0.08 in configs/default.yaml, fitted (docs/experiments.md).
  double coreDepth = 0.0;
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
    d.parameter("separateLayers", &Params::separateLayers,
                "fused layers of exactly placed objects (posts): their cells never join other layers' evidence");
    d.parameter("coreDepth", &Params::coreDepth,
                "an occupancy maximum rising this far above the saddle to a higher one is an obstacle of its own (0: "
                "one obstacle per region)")
        .range(0.0, 0.5);
  }

  void initialize() override {
    if (params.layers.empty()) throw std::invalid_argument("'layers' names no OccupancyLayer to fuse");
    separate_.assign(params.layers.size(), 0);
    for (const std::string& name : params.separateLayers) {
      const auto it = std::find(params.layers.begin(), params.layers.end(), name);
      if (it == params.layers.end())
        throw std::invalid_argument("'separateLayers' names '" + name + "', which 'layers' does not fuse");
      separate_[static_cast<std::size_t>(it - params.layers.begin())] = 1;
    }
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
    claimed_.assign(n, 0);
    std::fill(map.probability.begin(), map.probability.end(), 0.5f);
    std::fill(map.known.begin(), map.known.end(), std::uint8_t{0});
    // Layer by layer through raw pointers: most cells of a layer were never observed, and the
    // byte stores into `known` would otherwise make the compiler reload every vector's data
    // pointer per cell (a char may alias anything).
    float* probability = map.probability.data();
    std::uint8_t* known = map.known.data();
    std::uint8_t* claimed = claimed_.data();
    for (std::size_t k = 0; k < layers_.size(); ++k) {
      const OccupancyLayer& layer = layers_[k];
      const bool separate = separate_[k] != 0;
      for (std::size_t i = 0; i < n; ++i) {
        const std::optional<double> q = layer.knownProbability(i, now);
        if (!q) continue;  // never observed, or expired: no say
        // max() of the floats is the float of the max: rounding to float keeps the order.
        const float p = static_cast<float>(*q);
        probability[i] = known[i] ? std::max(probability[i], p) : p;
        known[i] = 1;
        if (separate && *q > params.obstacleThreshold) claimed[i] = 1;
      }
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
    Neighbours around{};
    list.time = map.time;
    list.obstacles.clear();
    // visited_: 0 a cell still to flood, 1 flooded or not an obstacle cell (raw pointers: see update()).
    visited_.resize(n);
    std::uint8_t* visited = visited_.data();
    const std::uint8_t* known = map.known.data();
    const float* probability = map.probability.data();
    const std::uint8_t* claimed = claimed_.data();
    for (std::size_t i = 0; i < n; ++i) visited[i] = known[i] && probability[i] > threshold ? 0 : 1;
    for (std::size_t seed = 0; seed < n; ++seed) {
      if (visited[seed]) continue;
      // Breadth-first flood fill over the 8-neighbourhood.
      region_.assign(1, seed);
      visited[seed] = 1;
      for (std::size_t head = 0; head < region_.size(); ++head) {
        const int count = neighbours(grid, region_[head], around);
        for (int k = 0; k < count; ++k) {
          const std::size_t j = around[static_cast<std::size_t>(k)];
          if (visited[j] || claimed[j] != claimed[seed]) continue;
          visited[j] = 1;
          region_.push_back(j);
        }
      }
      if (static_cast<int>(region_.size()) < params.minCells) continue;
      if (!(params.coreDepth > 0.0) || !splitByMaxima(map)) {
        list.obstacles.push_back(describeRegion(map, region_));
        continue;
      }
      for (const std::vector<std::size_t>& part : parts_)
        if (!part.empty()) list.obstacles.push_back(describeRegion(map, part));
    }
  }

  /// Splits region_ into parts_, one per maximum at least coreDepth deep; false (parts_ unused)
  /// if it has fewer than two.
  bool splitByMaxima(const ObstacleMap& map) {
    const fovea::GridGeometry& grid = map.geometry;
    const float depth = static_cast<float>(params.coreDepth);
    Neighbours around{};
    label_.resize(grid.cellCount(), kOutside);
    for (const std::size_t i : region_) label_[i] = kUnassigned;
    // A part's peak is a local maximum of the region at least coreDepth above obstacleThreshold
    // (its saddle lies above it); with fewer than two such cells there is nothing to split, which
    // spares most regions the sort.
    const float lowestPeak = static_cast<float>(params.obstacleThreshold) + depth;
    int peaks = 0;
    for (const std::size_t i : region_) {
      const float p = map.probability[i];
      if (!(p > lowestPeak)) continue;
      bool highest = true;
      const int count = neighbours(grid, i, around);
      for (int k = 0; k < count && highest; ++k) {
        const std::size_t j = around[static_cast<std::size_t>(k)];
        highest = label_[j] == kOutside || map.probability[j] <= p;
      }
      if (highest && ++peaks >= 2) break;
    }
    if (peaks < 2) {
      for (const std::size_t i : region_) label_[i] = kOutside;
      return false;
    }
    // By falling p, ties by rising cell index, as one integer key each: a positive float's bits
    // order as the float does, so the complement of p's bits above the index sorts as the pair
    // (-p, i) would, and integer keys can be radix sorted (spreadsort: half std::sort's time
    // on the benchmark's regions). A grid has fewer than 2^32 cells.
    order_.clear();
    for (const std::size_t i : region_)
      order_.push_back((std::uint64_t{0xffffffffu - std::bit_cast<std::uint32_t>(map.probability[i])} << 32) | i);
    boost::sort::spreadsort::integer_sort(order_.begin(), order_.end());
    parent_.clear();
    peak_.clear();
    for (const std::uint64_t key : order_) {
      const std::size_t i = key & 0xffffffffu;
      const float level = map.probability[i];
      // The flooded parts around the cell, by their roots.
      std::array<int, 8> roots{};
      int rootCount = 0;
      const int count = neighbours(grid, i, around);
      for (int k = 0; k < count; ++k) {
        const int label = label_[around[static_cast<std::size_t>(k)]];
        if (label < 0) continue;
        const int r = root(label);
        if (std::find(roots.begin(), roots.begin() + rootCount, r) == roots.begin() + rootCount)
          roots[static_cast<std::size_t>(rootCount++)] = r;
      }
      if (rootCount == 0) {
        label_[i] = static_cast<int>(parent_.size());
        parent_.push_back(label_[i]);
        peak_.push_back(level);
        continue;
      }
      const auto flooded = std::span(roots).first(static_cast<std::size_t>(rootCount));
      int highest = flooded.front();
      for (const int r : flooded)
        if (peak_[r] > peak_[highest] || (peak_[r] == peak_[highest] && r < highest)) highest = r;
      // A maximum less than coreDepth above this saddle is a bump on the higher one's flank.
      for (const int r : flooded)
        if (r != highest && peak_[r] - level < depth) parent_[r] = highest;
      label_[i] = highest;
    }
    // Parts: the roots left, numbered in the order they were flooded (their peaks' order).
    int parts = 0;
    part_.assign(parent_.size(), 0);
    for (std::size_t c = 0; c < parent_.size(); ++c)
      if (parent_[c] == static_cast<int>(c)) part_[c] = parts++;
    if (parts >= 2) {
      parts_.assign(static_cast<std::size_t>(parts), {});
      for (const std::size_t i : region_) parts_[static_cast<std::size_t>(part_[root(label_[i])])].push_back(i);
    }
    for (const std::size_t i : region_) label_[i] = kOutside;
    return parts >= 2;
  }

  int root(int c) {
    while (parent_[c] != c) c = parent_[c] = parent_[parent_[c]];
    return c;
  }

  using Neighbours = std::array<std::size_t, 8>;

  /// The 8-neighbours of cell i inside the grid into `out`, in row-major order; their count. An
  /// array the caller loops over rather than a visitor: the loops stay inline in the hot paths.
  static int neighbours(const fovea::GridGeometry& grid, std::size_t i, Neighbours& out) {
    const fovea::CellIndex c = grid.cellAt(i);
    const std::size_t columns = static_cast<std::size_t>(grid.columns());
    if (c.x() > 0 && c.y() > 0 && c.x() + 1 < grid.columns() && c.y() + 1 < grid.rows()) {
      // Interior cell (nearly all): index offsets, no bounds checks.
      out = {i - columns - 1, i - columns,     i - columns + 1, i - 1,
             i + 1,           i + columns - 1, i + columns,     i + columns + 1};
      return 8;
    }
    int count = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const fovea::CellIndex nb(c.x() + dx, c.y() + dy);
        if ((dx || dy) && grid.contains(nb)) out[static_cast<std::size_t>(count++)] = grid.index(nb);
      }
    }
    return count;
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
  static constexpr int kUnassigned = -2;  ///< label_: in the region, not flooded yet
  std::vector<std::uint8_t> separate_;    ///< per entry of layers: named in separateLayers
  std::vector<std::uint8_t> claimed_;     ///< per cell: a separate layer holds it above obstacleThreshold
  std::vector<int> label_;                ///< per cell: the flooded part (see kOutside, kUnassigned)
  std::vector<int> parent_;               ///< per flooded part: the part it joined (itself: a root)
  std::vector<float> peak_;               ///< per flooded part: its highest p
  std::vector<int> part_;                 ///< per root: its number among the parts
  std::vector<std::uint64_t> order_;      ///< the region's cells by falling p, ties by index (see splitByMaxima)
  std::vector<std::vector<std::size_t>> parts_;
  std::vector<std::uint8_t> visited_;
  std::vector<std::size_t> region_;
};

FOVEA_MODULE(ObstacleMapFusion, "Fuses obstacle layers into one map (maximum over known cells) and lists the obstacles")
