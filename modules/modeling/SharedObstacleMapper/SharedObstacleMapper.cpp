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
//  - a report whose mean cell VisionObstacleLayer (if provided) knows now: where the own camera has
//    evidence, it decides; a teammate's report, offset by two robots' localisation errors, would
//    otherwise sit beside the own camera's obstacle as a second one. The vision layer is USED, not
//    required (a pipeline without vision still maps reports), so it may be last cycle's.
//  - reports from penalised teammates (off the field, their view says nothing about the game).
// The layer is rebuilt every cycle; only the cells stamped last cycle are cleared.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "fovea/Module.h"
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
        .use(&SharedObstacleMapper::visionLayer_, "VisionObstacleLayer");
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

    const OccupancyLayer* own = ownView(grid);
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
        if (own && own->known(grid.index(grid.cellOf(report.position)), now)) continue;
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
  fovea::Out<OccupancyLayer> layer_;
  std::vector<std::size_t> touched_;

  /// The own camera's layer if it shares this layer's geometry (the fusion insists on that too).
  const OccupancyLayer* ownView(const fovea::GridGeometry& grid) const {
    if (!visionLayer_.provided()) return nullptr;
    const OccupancyLayer& v = *visionLayer_;
    return v.geometry == grid && v.cells.size() == grid.cellCount() ? &v : nullptr;
  }

  bool isTeammate(const Eigen::Vector2d& p, const std::vector<TeammateData::Teammate>& mates) const {
    for (const TeammateData::Teammate& t : mates) {
      if (t.poseKnown && (p - Eigen::Vector2d(t.x, t.y)).norm() < params.teammateRadius) return true;
    }
    return false;
  }
};

FOVEA_MODULE(SharedObstacleMapper, "Occupancy layer of the obstacles teammates reported, fading with message age")
