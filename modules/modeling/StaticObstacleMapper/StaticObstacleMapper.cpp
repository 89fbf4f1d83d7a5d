// The static obstacle layer: goal posts and landmark poles from FieldDimensions, known before the
// game starts (paper Fig. 4 (b)). A cell is occupied if its centre lies within a post's or pole's
// radius plus `inflation`, or if it contains the post's axis (so that a post thinner than a cell is
// never lost). These cells carry certain occupancy that never decays (reliabilityTimeout 0);
// every other cell stays unknown, so the layer never claims free space and, in the fusion, never
// overrides what vision sees elsewhere. The layer is computed on the first cycle and again only if
// the field or the resolution changes.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/Grid.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/platform/FieldDimensions.h"

struct StaticObstacleMapperParameters {
  double cellSize = 0.05;  ///< m
  double inflation = 0.0;  ///< m
  bool goalPosts = true;
  bool landmarkPoles = true;
};

class StaticObstacleMapper : public fovea::Module<StaticObstacleMapperParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&StaticObstacleMapper::field_);
    d.provide(&StaticObstacleMapper::layer_, "StaticObstacleLayer");
    d.parameter("cellSize", &Params::cellSize, "grid resolution; must match the other layers'")
        .withUnit("m")
        .range(0.005, 0.5);
    d.parameter("inflation", &Params::inflation, "added to every post's and pole's radius")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("goalPosts", &Params::goalPosts, "mark the goal posts");
    d.parameter("landmarkPoles", &Params::landmarkPoles, "mark the landmark poles");
  }

  void update() override {
    const FieldDimensions& field = *field_;
    std::vector<Circle> circles;
    if (params.goalPosts) {
      for (const FieldGoal& g : field.goals) {
        circles.push_back({g.leftPost, 0.5 * g.postDiameter + params.inflation});
        circles.push_back({g.rightPost, 0.5 * g.postDiameter + params.inflation});
      }
    }
    if (params.landmarkPoles) {
      for (const FieldPole& p : field.poles) circles.push_back({p.position, 0.5 * p.diameter + params.inflation});
    }
    const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
    const fovea::GridGeometry grid = fovea::GridGeometry::covering(-half, half, params.cellSize);
    OccupancyLayer& layer = *layer_;
    if (grid == layer.geometry && circles == circles_ && layer.cells.size() == grid.cellCount()) return;
    circles_ = circles;
    layer.reset(grid);
    layer.model = OccupancyLayer::Model::counting;
    layer.reliabilityTimeout = 0.0;
    for (const Circle& c : circles) {
      if (!c.centre.allFinite() || !std::isfinite(c.radius)) {
        ++layer.rejectedObservations;
        continue;
      }
      const fovea::CellIndex low = grid.cellOf(c.centre - Eigen::Vector2d::Constant(c.radius));
      const fovea::CellIndex high = grid.cellOf(c.centre + Eigen::Vector2d::Constant(c.radius));
      const fovea::CellIndex axis = grid.cellOf(c.centre);
      for (int row = std::max(0, low.y()); row <= std::min(grid.rows() - 1, high.y()); ++row) {
        for (int column = std::max(0, low.x()); column <= std::min(grid.columns() - 1, high.x()); ++column) {
          const fovea::CellIndex cell(column, row);
          if (cell != axis && (grid.centreOf(cell) - c.centre).norm() > c.radius) continue;
          const std::size_t i = grid.index(cell);
          if (!layer.observed(i)) layer.observe(i, 0.0, 1.0f, 0.0f, static_cast<float>(layer.logOddsMax));
        }
      }
    }
  }

 private:
  fovea::In<FieldDimensions> field_;
  fovea::Out<OccupancyLayer> layer_;

  struct Circle {
    Eigen::Vector2d centre;
    double radius = 0.0;  ///< m
    bool operator==(const Circle&) const = default;
  };
  std::vector<Circle> circles_;
};

FOVEA_MODULE(StaticObstacleMapper, "Occupancy layer of the goal posts and landmark poles the field file declares")
