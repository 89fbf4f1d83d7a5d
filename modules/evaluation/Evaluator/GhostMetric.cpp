#include "GhostMetric.h"

#include <algorithm>
#include <stdexcept>

void GhostMetric::update(const OccupancyLayer& layer, const GroundTruth& truth, const std::string& target, double now,
                         const GhostSettings& settings, GhostMetrics& out) {
  const GroundTruthObject* object = nullptr;
  for (const auto* list : {&truth.obstacles, &truth.robots})
    for (const GroundTruthObject& o : *list)
      if (o.name == target) object = &o;
  if (!object) throw std::invalid_argument("ghostTarget '" + target + "' is no robot or obstacle of the ground truth");
  if (!layer.cells.empty() && layer.time > followed_) follow(layer, object->position, object->radius, settings);
  if (!away_ && now >= settings.awayAt) turnAway(layer, now);
  figures_.neverReset = 0;
  for (const Cell& c : cells_)
    if (c.knownAt >= 0.0) ++figures_.neverReset;
  figures_.lifetimeMean = figures_.ghostCells ? lifetimeSum_ / static_cast<double>(figures_.ghostCells) : 0.0;
  figures_.resetMean = resets_ ? resetSum_ / static_cast<double>(resets_) : 0.0;
  out = figures_;
}

void GhostMetric::closeGhost(double lifetime) {
  lifetimeSum_ += lifetime;
  figures_.lifetimeMax = std::max(figures_.lifetimeMax, lifetime);
}

void GhostMetric::follow(const OccupancyLayer& layer, const Eigen::Vector2d& target, double radius,
                         const GhostSettings& settings) {
  const double t = layer.time;
  const double cycle = followed_ >= 0.0 ? t - followed_ : 0.0;
  followed_ = t;
  if (cells_.size() != layer.cells.size()) cells_.assign(layer.cells.size(), Cell{});
  const double reach = radius + settings.margin;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    Cell& c = cells_[i];
    if (away_) {
      if (c.knownAt >= 0.0 && !layer.known(i, t)) {
        // From the last observation, not from turning away: a glance while the head turns renews a cell.
        const double age = t - layer.cells[i].lastObserved;
        resetSum_ += age;
        figures_.resetMax = std::max(figures_.resetMax, age);
        ++resets_;
        c.knownAt = -1.0;
      }
      continue;
    }
    const Eigen::Vector2d centre = layer.geometry.centreOf(layer.geometry.cellAt(i));
    const bool occupied = layer.known(i, t) && layer.probability(i, t) > settings.occupied;
    if ((centre - target).norm() <= reach) {
      c.lastCovered = t;
      c.ghostFrom = -1.0;
      continue;
    }
    // A ghost counts only while in view: the cell was observed after the target left it.
    const bool seenSince = c.lastCovered >= 0.0 && layer.cells[i].lastObserved > c.lastCovered + 0.5 * cycle;
    if (c.ghostFrom < 0.0 && occupied && seenSince) {
      c.ghostFrom = c.lastCovered;
      ++figures_.ghostCells;
    } else if (c.ghostFrom >= 0.0 && !occupied) {
      closeGhost(t - c.ghostFrom);
      c.ghostFrom = -1.0;
      c.lastCovered = -1.0;
    }
  }
}

void GhostMetric::turnAway(const OccupancyLayer& layer, double now) {
  away_ = true;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (cells_[i].ghostFrom >= 0.0) {
      ++figures_.stillOccupied;
      closeGhost(now - cells_[i].ghostFrom);
    }
    if (i < layer.cells.size() && layer.known(i, now)) {
      cells_[i].knownAt = layer.cells[i].lastObserved;
      ++figures_.knownCells;
    }
  }
}
