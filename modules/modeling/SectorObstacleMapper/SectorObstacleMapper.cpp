// The sector model as an obstacle map, so that a planner can walk on it: each sector that reports
// an obstacle at distance d occupies its arc from d to d + `depth` (the model keeps only the
// nearest point of each sector, so what lies behind it is not known, and an obstacle is about a
// robot deep); every other cell is unknown. Placed in the field frame through RobotPose, on a grid
// like the fused map's. The navigation experiment's "sector" map source (docs/navigation.md).

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/Pose2.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/SectorObstacleModel.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

struct SectorObstacleMapperParameters {
  double cellSize = 0.05;  ///< m, the fused map's resolution (VisionObstacleMapper's default)
  double depth = 0.2;      ///< m, assumption: a robot's or pole's diameter
};

class SectorObstacleMapper : public fovea::Module<SectorObstacleMapperParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&SectorObstacleMapper::sectors_)
        .require(&SectorObstacleMapper::pose_)
        .require(&SectorObstacleMapper::field_)
        .require(&SectorObstacleMapper::frame_);
    d.provide(&SectorObstacleMapper::map_, "SectorObstacleMap");
    d.parameter("cellSize", &Params::cellSize, "grid resolution").withUnit("m").range(0.005, 0.5);
    d.parameter("depth", &Params::depth, "depth of the occupied arc behind a sector's nearest point")
        .withUnit("m")
        .range(0.0, 2.0);
  }

  void update() override {
    const FieldDimensions& field = *field_;
    const SectorObstacleModel& model = *sectors_;
    ObstacleMap& map = *map_;
    const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
    map.geometry = fovea::GridGeometry::covering(-half, half, params.cellSize);
    map.probability.assign(map.geometry.cellCount(), 0.5f);
    map.known.assign(map.geometry.cellCount(), 0);
    map.time = frame_->time;
    const RobotPose& pose = *pose_;
    if (!pose.valid || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) ||
        model.sectorWidth <= 0.0)
      return;
    const auto count = static_cast<std::size_t>(std::ceil(2.0 * std::numbers::pi / model.sectorWidth - 1e-9));
    nearest_.assign(count, std::numeric_limits<double>::infinity());
    double farthest = 0.0;
    for (const SectorObstacle& o : model.obstacles) {
      const double distance = o.relative.norm();
      double& nearest = nearest_[sectorOf(o.relative, model.sectorWidth, count)];
      nearest = std::min(nearest, distance);
      farthest = std::max(farthest, distance);
    }
    if (model.obstacles.empty()) return;
    const fovea::Pose2 robot(pose.x, pose.y, pose.theta);
    const fovea::Pose2 toRobot = robot.inverse();
    const fovea::GridGeometry& g = map.geometry;
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(farthest + params.depth);
    const fovea::CellIndex low = g.clamp(g.cellOf(robot.translation() - reach));
    const fovea::CellIndex high = g.clamp(g.cellOf(robot.translation() + reach));
    for (int row = low.y(); row <= high.y(); ++row) {
      for (int column = low.x(); column <= high.x(); ++column) {
        const Eigen::Vector2d local = toRobot * g.centreOf({column, row});
        const double distance = local.norm();
        const double nearest = nearest_[sectorOf(local, model.sectorWidth, count)];
        if (distance < nearest || distance > nearest + params.depth) continue;
        const std::size_t i = g.index(column, row);
        map.probability[i] = 1.0f;
        map.known[i] = 1;
      }
    }
  }

 private:
  // The sector of a robot-relative point, as SectorObstacleModel numbers them (from -pi).
  static std::size_t sectorOf(const Eigen::Vector2d& p, double width, std::size_t count) {
    const double bearing = std::atan2(p.y(), p.x());
    const auto k = static_cast<std::size_t>(std::max(0.0, std::floor((bearing + std::numbers::pi) / width)));
    return std::min(k, count - 1);
  }

  fovea::In<SectorObstacleModel> sectors_;
  fovea::In<RobotPose> pose_;
  fovea::In<FieldDimensions> field_;
  fovea::In<FrameInfo> frame_;
  fovea::Out<ObstacleMap> map_;
  std::vector<double> nearest_;  ///< m per sector; infinity: nothing reported
};

FOVEA_MODULE(SectorObstacleMapper,
             "The sector model's obstacles as an ObstacleMap in the field frame (each reported sector's arc occupied)")
