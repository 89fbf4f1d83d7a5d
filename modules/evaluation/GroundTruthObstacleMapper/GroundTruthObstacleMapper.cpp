// GROUND TRUTH as an obstacle map: every true robot, obstacle pole, goal post and landmark pole
// stamped into a grid as occupied, every other cell known free. For the navigation experiment's
// "truth" map source (docs/navigation.md): the planner on a perfect map is the reference the
// fused grid and the sector model are measured against. It reads GroundTruth, so it is an
// evaluation module and never runs on a robot.

#include <Eigen/Core>
#include <vector>

#include "fovea/Module.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/GroundTruth.h"

struct GroundTruthObstacleMapperParameters {
  double cellSize = 0.05;  ///< m, the fused map's resolution (VisionObstacleMapper's default)
};

class GroundTruthObstacleMapper : public fovea::Module<GroundTruthObstacleMapperParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&GroundTruthObstacleMapper::truth_)
        .require(&GroundTruthObstacleMapper::field_)
        .require(&GroundTruthObstacleMapper::frame_);
    d.provide(&GroundTruthObstacleMapper::map_, "TrueObstacleMap");
    d.parameter("cellSize", &Params::cellSize, "grid resolution").withUnit("m").range(0.005, 0.5);
  }

  void update() override {
    const FieldDimensions& field = *field_;
    ObstacleMap& map = *map_;
    const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
    map.geometry = fovea::GridGeometry::covering(-half, half, params.cellSize);
    map.probability.assign(map.geometry.cellCount(), 0.0f);
    map.known.assign(map.geometry.cellCount(), 1);
    map.time = frame_->time;
    for (const auto* list : {&truth_->robots, &truth_->obstacles})
      for (const GroundTruthObject& o : *list) stamp(map, o.position, o.radius);
    for (const FieldGoal& g : field.goals) {
      stamp(map, g.leftPost, 0.5 * g.postDiameter);
      stamp(map, g.rightPost, 0.5 * g.postDiameter);
    }
    for (const FieldPole& p : field.poles) stamp(map, p.position, 0.5 * p.diameter);
  }

 private:
  // Occupies the cells whose centre lies in the circle, and the cell of its centre (a circle
  // thinner than a cell still blocks).
  static void stamp(ObstacleMap& map, const Eigen::Vector2d& centre, double radius) {
    const fovea::GridGeometry& g = map.geometry;
    const Eigen::Vector2d extent = Eigen::Vector2d::Constant(radius);
    const fovea::CellIndex low = g.clamp(g.cellOf(centre - extent));
    const fovea::CellIndex high = g.clamp(g.cellOf(centre + extent));
    for (int row = low.y(); row <= high.y(); ++row)
      for (int column = low.x(); column <= high.x(); ++column)
        if ((g.centreOf({column, row}) - centre).norm() <= radius) map.probability[g.index(column, row)] = 1.0f;
    if (g.contains(centre)) map.probability[g.index(g.cellOf(centre))] = 1.0f;
  }

  fovea::In<GroundTruth> truth_;
  fovea::In<FieldDimensions> field_;
  fovea::In<FrameInfo> frame_;
  fovea::Out<ObstacleMap> map_;
};

FOVEA_MODULE(GroundTruthObstacleMapper,
             "GROUND TRUTH: the true robots, obstacles and posts as an ObstacleMap (evaluation only, never on a robot)")
