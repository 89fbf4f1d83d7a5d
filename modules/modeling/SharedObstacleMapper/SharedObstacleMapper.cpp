// The shared obstacle layer: the robots and obstacles teammates reported having detected (the
// standard message's `others`), so that the map holds what the own camera cannot see.
//
// A report at mean (x, y) with position covariance Sigma (as sent) is laid like a teammate's
// footprint in TeammateObstacleMapper: a Gaussian with covariance Sigma + (obstacleRadius^2 / 4) I
// (the disc of the obstacle spread by the report's uncertainty, moment matched), cells within
// stampSigmas Mahalanobis distance getting the weight w = exp(-d^2 / 2) as occupied evidence
// (c_o, c_f) = (0.5 + w / 2, 0.5 - w / 2). The cells carry the time the message was received and
// the layer's reliability timeout is fadeTime, so a report fades linearly to unknown with the
// message's age. Where several reports cover a cell the strongest wins: two teammates seeing the
// same obstacle are one obstacle, not twice the evidence.
//
// Left out, so that nothing is counted twice or invented:
//  - a report within teammateRadius of a teammate's own reported position: that teammate, which
//    TeammateObstacleMapper already lays from its pose;
//  - a report within selfRadius of the receiving robot's own RobotPose: the receiver itself, seen
//    by a teammate (the robot is no obstacle to itself);
//  - a report whose mean cell VisionObstacleLayer (if provided) observed at or after the message
//    was received: the newer view decides, and the own camera's is newer (an obstacle the
//    teammate saw there has left, or was never there). Older own evidence does not veto a report:
//    a glimpse of the floor past a wall of robots 3 s ago says nothing of what stands there now. The
//    vision layer is USED, not required (a pipeline without vision still maps reports), so it
//    may be last cycle's.
//  - a report whose footprint holds a cell that VisionObstacleLayer or StaticObstacleLayer (each if
//    provided) holds as occupied (p > 0.5): the robot maps that obstacle already, and the report
//    is the same one seen from elsewhere. A teammate's report of an obstacle the own camera sees
//    can land in the cells behind it, which the own camera cannot know; a report of a goal post,
//    which every robot knows, lands beside the static layer's post. Either would stand beside
//    the own obstacle as a second one.
//  - reports from penalised teammates (off the field, their view says nothing about the game).
// The layer is rebuilt every cycle; only the cells stamped last cycle are cleared.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/GaussianStamp.h"
#include "fovea/math/Grid.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

struct SharedObstacleMapperParameters {
  double cellSize = 0.05;       ///< m
  double obstacleRadius = 0.1;  ///< m
  double fadeTime = 2.0;        ///< s
  double stampSigmas = 2.0;
  double teammateRadius = 0.3;  ///< m
  double selfRadius = 0.3;      ///< m
};

class SharedObstacleMapper : public fovea::Module<SharedObstacleMapperParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&SharedObstacleMapper::teammates_)
        .require(&SharedObstacleMapper::frame_)
        .require(&SharedObstacleMapper::field_)
        .use(&SharedObstacleMapper::pose_)
        .use(&SharedObstacleMapper::visionLayer_, "VisionObstacleLayer")
        .use(&SharedObstacleMapper::staticLayer_, "StaticObstacleLayer");
    d.provide(&SharedObstacleMapper::layer_, "SharedObstacleLayer");
    d.parameter("cellSize", &Params::cellSize, "grid resolution; must match the other layers'")
        .withUnit("m")
        .range(0.005, 0.5);
    d.parameter("obstacleRadius", &Params::obstacleRadius,
                "radius of a reported obstacle's footprint (the smallest obstacle, a pole)")
        .withUnit("m")
        .range(0.01, 1.0);
    d.parameter("fadeTime", &Params::fadeTime, "message age at which a report has faded to unknown")
        .withUnit("s")
        .range(0.01, 60.0);
    d.parameter("stampSigmas", &Params::stampSigmas, "Mahalanobis radius of the footprint").range(1.0, 5.0);
    d.parameter("teammateRadius", &Params::teammateRadius,
                "a report this close to a teammate's own position is that teammate and left out")
        .withUnit("m")
        .range(0.0, 2.0);
    d.parameter("selfRadius", &Params::selfRadius, "a report this close to the own pose is this robot and left out")
        .withUnit("m")
        .range(0.0, 2.0);
  }

  void update() override {
    const FieldDimensions& field = *field_;
    const double now = frame_->time;
    OccupancyLayer& layer = *layer_;
    const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
    const fovea::GridGeometry grid = fovea::GridGeometry::covering(-half, half, params.cellSize);
    layer.restartFootprints(grid, touched_);
    layer.model = OccupancyLayer::Model::counting;
    layer.reliabilityTimeout = params.fadeTime;
    layer.time = now;

    const OccupancyLayer* own = sameGrid(visionLayer_, grid);
    const OccupancyLayer* known = sameGrid(staticLayer_, grid);
    const bool selfKnown = pose_.provided() && std::isfinite(pose_->x) && std::isfinite(pose_->y);
    const Eigen::Vector2d self = selfKnown ? Eigen::Vector2d(pose_->x, pose_->y) : Eigen::Vector2d::Zero();
    const Eigen::Matrix2d footprint =
        Eigen::Matrix2d::Identity() * (0.25 * params.obstacleRadius * params.obstacleRadius);
    const std::vector<TeammateData::Teammate>& mates = teammates_->teammates;
    for (const TeammateData::Teammate& sender : mates) {
      if (sender.state == TeammateData::State::penalised || !std::isfinite(sender.timeOfLastMessage)) continue;
      if (now - sender.timeOfLastMessage >= params.fadeTime) continue;
      for (const TeammateData::ReportedObstacle& report : sender.obstacles) {
        if (!report.position.allFinite() || !report.covariance.allFinite() ||
            report.covariance.diagonal().minCoeff() < 0.0) {
          ++layer.rejectedObservations;
          continue;
        }
        if (selfKnown && (report.position - self).norm() < params.selfRadius) continue;
        if (isTeammate(report.position, mates)) continue;
        if (own && seenSince(*own, grid.index(grid.cellOf(report.position)), sender.timeOfLastMessage, now)) continue;
        const fovea::GaussianStamp stamp(report.position, report.covariance + footprint, params.stampSigmas);
        if (holdsOccupied(own, stamp, now) || holdsOccupied(known, stamp, now)) continue;
        layer.stampFootprint(report.position, report.covariance + footprint, params.stampSigmas,
                             sender.timeOfLastMessage, touched_);
      }
    }
  }

 private:
  fovea::In<TeammateData> teammates_;
  fovea::In<FrameInfo> frame_;
  fovea::In<FieldDimensions> field_;
  fovea::In<RobotPose> pose_;
  fovea::In<OccupancyLayer> visionLayer_;
  fovea::In<OccupancyLayer> staticLayer_;
  fovea::Out<OccupancyLayer> layer_;
  std::vector<std::size_t> touched_;

  /// A used layer if it is provided and shares this layer's geometry (the fusion insists on that too).
  static const OccupancyLayer* sameGrid(const fovea::In<OccupancyLayer>& in, const fovea::GridGeometry& grid) {
    if (!in.provided()) return nullptr;
    const OccupancyLayer& v = *in;
    return v.geometry == grid && v.cells.size() == grid.cellCount() ? &v : nullptr;
  }

  /// True if `layer` observed cell i at or after `since` (s) and still knows it at `now`.
  static bool seenSince(const OccupancyLayer& layer, std::size_t i, double since, double now) {
    return layer.known(i, now) && static_cast<double>(layer.cells[i].lastObserved) >= since;
  }

  /// True if a cell of the footprint `stamp` is occupied (p > 0.5) in `layer`.
  static bool holdsOccupied(const OccupancyLayer* layer, const fovea::GaussianStamp& stamp, double now) {
    if (!layer) return false;
    bool found = false;
    stamp.visit(layer->geometry, [&](int column, int row, double, double) {
      found = found || layer->probability(layer->geometry.index(column, row), now) > 0.5;
    });
    return found;
  }

  bool isTeammate(const Eigen::Vector2d& p, const std::vector<TeammateData::Teammate>& mates) const {
    for (const TeammateData::Teammate& t : mates) {
      if (t.poseKnown && (p - Eigen::Vector2d(t.x, t.y)).norm() < params.teammateRadius) return true;
    }
    return false;
  }
};

FOVEA_MODULE(SharedObstacleMapper, "Occupancy layer of the obstacles teammates reported, fading with message age")
