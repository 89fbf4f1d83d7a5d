#pragma once

#include <algorithm>
#include <cereal/types/vector.hpp>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "fovea/Representation.h"
#include "fovea/math/GaussianStamp.h"
#include "fovea/math/Grid.h"

/// One cell of an OccupancyLayer: the evidence gathered since it was last reset.
struct OccupancyCell {
  float free = 0.0f;          ///< c_f: observations of the cell as free (weighted count, dimensionless)
  float occupied = 0.0f;      ///< c_o: observations of the cell as occupied (weighted count, dimensionless)
  float logOdds = 0.0f;       ///< log(p / (1 - p)) for the log-odds model, clamped; 0 is p = 0.5
  float lastObserved = 0.0f;  ///< s, FrameInfo time of the last observation (meaningless while unobserved)

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(free), CEREAL_NVP(occupied), CEREAL_NVP(logOdds), CEREAL_NVP(lastObserved));
  }
};

/// A dense occupancy grid in the field frame from one source of obstacle information (vision,
/// static field knowledge, teammates). Several layers of this type live under different names and
/// are fused by ObstacleMapFusion.
///
/// Occupancy follows the paper's equation (1), a counting model with a reliability r:
///   p = 0.5                                   if c_f + c_o = 0,
///   p = c_o / (c_f + c_o + c_0) * r + 0.5 - r / 2   otherwise,
/// with c_0 = freePrior (0 in the paper; the log-odds model replaces the ratio by
/// 1 / (1 + exp(-logOdds))).
/// Reliability decays linearly with the time since the cell was last observed,
///   r = max(0, 1 - (now - lastObserved) / reliabilityTimeout),
/// so a cell fades to 0.5 over reliabilityTimeout seconds; when r reaches zero the cell counts as
/// reset to the initial state (unknown). The decay is lazy: nothing is aged per cycle, r is computed
/// from the timestamp on every read, and an expired cell's evidence is physically cleared the next
/// time it is observed. A cycle therefore costs the cells it touches, not the map's area.
struct OccupancyLayer {
  /// How observations are accumulated and read.
  enum class Model : std::uint8_t {
    counting,  ///< the paper's modified counting model (c_f, c_o)
    logOdds,   ///< OctoMap's clamped log-odds (a baseline for dynamic behaviour)
  };

  fovea::GridGeometry geometry;  ///< cells over the field and its border, field frame
  Model model = Model::counting;
  /// s without observation until r reaches 0 and the cell is unknown again; 0: never decays.
  double reliabilityTimeout = 4.0;
  /// Counting model: largest c_f + c_o; beyond it both are scaled down, keeping their ratio, so
  /// that old evidence is forgotten geometrically and a moved obstacle clears in bounded time.
  /// 0: unlimited (the paper's model).
  double evidenceLimit = 0.0;
  /// Counting model: c_0, free evidence (a weighted count) that every observed cell holds before
  /// its first observation: occupancy is c_o / (c_f + c_o + c_0), so a cell needs repeated
  /// occupied evidence to approach 1. 0: the paper's model, where one stamp makes a fresh cell
  /// fully occupied.
  double freePrior = 0.0;
  double logOddsMin = -1.99243;      ///< log-odds clamp, logit(0.12) (OctoMap's default)
  double logOddsMax = 3.47610;       ///< log-odds clamp, logit(0.97) (OctoMap's default)
  std::vector<OccupancyCell> cells;  ///< row-major, geometry.cellCount() entries
  double time = 0.0;                 ///< s, FrameInfo time of the last update
  std::uint64_t rejectedObservations =
      0;  ///< inputs the provider skipped as non-finite or implausible, since the start

  /// Discards all evidence and adopts a geometry.
  void reset(const fovea::GridGeometry& g) {
    geometry = g;
    cells.assign(g.cellCount(), OccupancyCell{});
  }

  bool observed(std::size_t i) const { return cells[i].free + cells[i].occupied > 0.0f; }

  /// r in [0, 1] at time `now` (s); 0 for a cell never observed.
  double reliability(std::size_t i, double now) const {
    if (!observed(i)) return 0.0;
    if (reliabilityTimeout <= 0.0) return 1.0;
    const double age = std::max(0.0, now - static_cast<double>(cells[i].lastObserved));
    return std::max(0.0, 1.0 - age / reliabilityTimeout);
  }

  /// True if the cell holds evidence that has not expired at time `now` (s).
  bool known(std::size_t i, double now) const { return reliability(i, now) > 0.0; }

  /// p(m_i) by equation (1) at time `now` (s), in [0, 1]; 0.5 for an unknown cell.
  double probability(std::size_t i, double now) const { return knownProbability(i, now).value_or(0.5); }

  /// p(m_i) at time `now` (s) if the cell is known, else nothing: known() and probability() in
  /// one read of the reliability, for loops that skip unknown cells.
  std::optional<double> knownProbability(std::size_t i, double now) const {
    const double r = reliability(i, now);
    if (r <= 0.0) return std::nullopt;
    const OccupancyCell& c = cells[i];
    const double ratio = model == Model::counting ? c.occupied / (c.free + c.occupied + freePrior)
                                                  : 1.0 / (1.0 + std::exp(-static_cast<double>(c.logOdds)));
    return ratio * r + 0.5 - 0.5 * r;
  }

  /// Adds one observation of cell i at time `now` (s): occupied and free evidence for the counting
  /// model and a log-odds increment for the log-odds model (both are kept; `model` says which is
  /// read). An expired cell is reset first, so old evidence never resurfaces.
  void observe(std::size_t i, double now, float occupiedEvidence, float freeEvidence, float logOddsIncrement) {
    Observer(*this, now)(i, occupiedEvidence, freeEvidence, logOddsIncrement);
  }

  /// observe() for many cells at one time `now` (s): the layer's parameters are read once, the
  /// rule and its results are the same. Valid while the layer's parameters and cells are unchanged
  /// by anything else.
  class Observer {
   public:
    Observer(OccupancyLayer& layer, double now)
        : cells_(layer.cells.data()),
          now_(now),
          timeout_(layer.reliabilityTimeout),
          limit_(layer.evidenceLimit),
          logOddsMin_(static_cast<float>(layer.logOddsMin)),
          logOddsMax_(static_cast<float>(layer.logOddsMax)),
          decays_(layer.reliabilityTimeout > 0.0),
          limited_(layer.evidenceLimit > 0.0) {}

    void operator()(std::size_t i, float occupiedEvidence, float freeEvidence, float logOddsIncrement) const {
      OccupancyCell& c = cells_[i];
      // Expired (r = 0) without computing r: a comparison instead of a division on the hot path.
      if (decays_ && now_ - static_cast<double>(c.lastObserved) >= timeout_) c = OccupancyCell{};
      c.occupied += occupiedEvidence;
      c.free += freeEvidence;
      const float total = c.free + c.occupied;
      if (limited_ && total > limit_) {
        const float scale = static_cast<float>(limit_) / total;
        c.occupied *= scale;
        c.free *= scale;
      }
      c.logOdds = std::clamp(c.logOdds + logOddsIncrement, logOddsMin_, logOddsMax_);
      c.lastObserved = static_cast<float>(now_);
    }

   private:
    OccupancyCell* cells_;
    double now_;
    double timeout_;
    double limit_;
    float logOddsMin_;
    float logOddsMax_;
    bool decays_;
    bool limited_;
  };

  /// Returns cell i to the initial state.
  void clear(std::size_t i) { cells[i] = OccupancyCell{}; }

  /// For a layer of footprints rebuilt every cycle (teammates, shared reports): adopts `g` (and
  /// discards everything) if it differs, otherwise clears only the cells in `touched`, the ones
  /// the last cycle's footprints stamped; `touched` is emptied.
  void restartFootprints(const fovea::GridGeometry& g, std::vector<std::size_t>& touched) {
    if (!(g == geometry) || cells.size() != g.cellCount()) {
      reset(g);
    } else {
      for (const std::size_t i : touched) clear(i);
    }
    touched.clear();
  }

  /// A footprint: cells within `sigmas` Mahalanobis distance of the Gaussian (mean, covariance),
  /// m and m^2, get the weight w = exp(-d^2 / 2) as occupied evidence (c_o, c_f) = (0.5 + w / 2,
  /// 0.5 - w / 2), observed at `time` (s): p >= 0.5, since a footprint says where something is, not
  /// where nothing is. Where footprints overlap the stronger wins (two reports of one obstacle are
  /// not twice the evidence). Cells stamped for the first time since restartFootprints() are
  /// appended to `touched`.
  void stampFootprint(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, double sigmas, double time,
                      std::vector<std::size_t>& touched) {
    fovea::GaussianStamp(mean, covariance, sigmas).visit(geometry, [&](int column, int row, double weight, double) {
      const std::size_t i = geometry.index(column, row);
      const float w = static_cast<float>(weight);
      if (observed(i)) {
        if (2.0f * cells[i].occupied - 1.0f >= w) return;
        clear(i);
      } else {
        touched.push_back(i);
      }
      observe(i, time, 0.5f + 0.5f * w, 0.5f - 0.5f * w, 0.0f);
    });
  }

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(geometry), CEREAL_NVP(model), CEREAL_NVP(reliabilityTimeout), CEREAL_NVP(evidenceLimit),
       CEREAL_NVP(freePrior), CEREAL_NVP(logOddsMin), CEREAL_NVP(logOddsMax), CEREAL_NVP(cells), CEREAL_NVP(time),
       CEREAL_NVP(rejectedObservations));
  }
};
FOVEA_REPRESENTATION(OccupancyLayer, 2);
