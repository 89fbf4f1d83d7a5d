#include "UnseenRecall.h"

#include <cmath>
#include <limits>

#include "Scoring.h"

namespace {

// Even-odd rule; the field-of-view polygon is simple (CameraModel::fieldOfViewPolygon).
bool inside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

}  // namespace

void UnseenRecall::observe(const GroundTruth& truth, const std::vector<Eigen::Vector2d>& fieldOfView, double now) {
  const std::size_t count = truth.robots.size() + truth.obstacles.size();
  if (lastSeen_.size() != count) lastSeen_.assign(count, -std::numeric_limits<double>::infinity());
  if (fieldOfView.size() < 3) return;
  const Eigen::Vector2d eye = truth.cameraPose.translation.head<2>();
  const double eyeHeight = truth.cameraPose.translation.z();
  std::size_t k = 0;
  for (const auto* list : {&truth.robots, &truth.obstacles}) {
    for (std::size_t i = 0; i < list->size(); ++i, ++k) {
      const GroundTruthObject& o = (*list)[i];
      const Eigen::Vector2d toEye = eye - o.position;
      if (toEye.norm() <= o.radius) continue;
      // Just outside the circle on the camera's side: the object's own cylinder does not hide it.
      const Eigen::Vector2d foot = o.position + toEye.normalized() * (o.radius + 0.01);
      if (!inside(fieldOfView, foot)) continue;
      occluders_.clear();
      for (const auto* others : {&truth.robots, &truth.obstacles})
        for (const GroundTruthObject& p : *others)
          if (&p != &o) occluders_.push_back(p);
      if (!occluded(occluders_, eye, eyeHeight, foot)) lastSeen_[k] = now;
    }
  }
}

void UnseenRecall::score(const GroundTruth& truth, const std::vector<std::uint8_t>& matched, double now, double window,
                         UnseenMetrics& out) {
  std::size_t k = 0;
  for (const auto* list : {&truth.robots, &truth.obstacles}) {
    for (const GroundTruthObject& o : *list) {
      const std::size_t index = k++;
      if (o.teammate || index >= lastSeen_.size() || index >= matched.size()) continue;
      if (now - lastSeen_[index] <= window) continue;
      ++unseen_;
      if (matched[index]) ++matched_;
    }
  }
  out.window = window;
  out.objects = unseen_;
  out.recall = unseen_ ? static_cast<double>(matched_) / static_cast<double>(unseen_) : 0.0;
}
