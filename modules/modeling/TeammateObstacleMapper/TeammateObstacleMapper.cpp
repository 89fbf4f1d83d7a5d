// The teammate obstacle layer: every teammate's reported Gaussian pose as a robot footprint
// (paper Fig. 4 (c)).
//
// A teammate at mean (x, y) with position covariance Sigma_pose (the 2x2 block it sent) is laid as
// a Gaussian with covariance Sigma_pose + (robotRadius^2 / 4) I: a disc of radius R has variance
// R^2 / 4 along each axis, so the footprint is the disc spread by the pose uncertainty (moment
// matched). A cell at Mahalanobis distance d <= stampSigmas gets the weight w = exp(-d^2 / 2) as
// occupied evidence (c_o, c_f) = (0.5 + w / 2, 0.5 - w / 2): p = 0.5 + w / 2 at full reliability,
// never below 0.5, because a teammate's report says where a robot is, not where none is.
// The cells are stamped with the time the message was received and the layer's reliability
// timeout is fadeTime, so a teammate fades linearly to unknown as its message ages (the layer's
// lazy decay does the fading). Penalised teammates are left out: they are off the field.
// The layer is rebuilt every cycle; only the cells stamped last cycle are cleared.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/Grid.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/TeammateData.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

struct TeammateObstacleMapperParameters {
  double cellSize = 0.05;    ///< m
  double robotRadius = 0.2;  ///< m
  double fadeTime = 2.0;     ///< s
  double stampSigmas = 2.0;
};

class TeammateObstacleMapper : public fovea::Module<TeammateObstacleMapperParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&TeammateObstacleMapper::teammates_)
        .require(&TeammateObstacleMapper::frame_)
        .require(&TeammateObstacleMapper::field_);
    d.provide(&TeammateObstacleMapper::layer_, "TeammateObstacleLayer");
    d.parameter("cellSize", &Params::cellSize, "grid resolution; must match the other layers'")
        .withUnit("m")
        .range(0.005, 0.5);
    d.parameter("robotRadius", &Params::robotRadius, "radius of a teammate's footprint").withUnit("m").range(0.01, 1.0);
    d.parameter("fadeTime", &Params::fadeTime, "message age at which a teammate has faded to unknown")
        .withUnit("s")
        .range(0.01, 60.0);
    d.parameter("stampSigmas", &Params::stampSigmas, "Mahalanobis radius of the footprint").range(1.0, 5.0);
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

    const Eigen::Matrix2d footprint = Eigen::Matrix2d::Identity() * (0.25 * params.robotRadius * params.robotRadius);
    for (const TeammateData::Teammate& t : teammates_->teammates) {
      if (!t.poseKnown || t.state == TeammateData::State::penalised) continue;
      const Eigen::Vector2d mean(t.x, t.y);
      const Eigen::Matrix2d poseCovariance = t.poseCovariance.topLeftCorner<2, 2>();
      if (!mean.allFinite() || !poseCovariance.allFinite() || !std::isfinite(t.timeOfLastMessage)) {
        ++layer.rejectedObservations;
        continue;
      }
      if (now - t.timeOfLastMessage >= params.fadeTime) continue;
      // A teammate's covariance is positive semidefinite if it is valid at all; a negative
      // variance is a corrupt message and only the footprint is kept.
      const Eigen::Matrix2d spread =
          poseCovariance.diagonal().minCoeff() >= 0.0 ? poseCovariance : Eigen::Matrix2d::Zero();
      layer.stampFootprint(mean, spread + footprint, params.stampSigmas, t.timeOfLastMessage, touched_);
    }
  }

 private:
  fovea::In<TeammateData> teammates_;
  fovea::In<FrameInfo> frame_;
  fovea::In<FieldDimensions> field_;
  fovea::Out<OccupancyLayer> layer_;
  std::vector<std::size_t> touched_;
};

FOVEA_MODULE(TeammateObstacleMapper, "Occupancy layer of the teammates' reported poses, fading with message age")
