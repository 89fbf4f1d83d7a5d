// An example obstacle source written against an installed fovea: circular keep-out zones from
// the configuration (a referee's area, a robot handler's place) as an occupancy layer, so that
// the fused obstacle map and everything downstream avoid them. Adding it to a pipeline takes a
// `providers:` line and one more name in ObstacleMapFusion's `layers:` list.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "fovea/Module.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/platform/FieldDimensions.h"

struct KeepOutZoneSourceParameters {
  double cellSize = 0.05;                            ///< m, must match the other layers'
  std::map<std::string, std::vector<double>> zones;  ///< name -> [x m, y m, radius m], field frame
};

class KeepOutZoneSource : public fovea::Module<KeepOutZoneSourceParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&KeepOutZoneSource::field_).provide(&KeepOutZoneSource::layer_, "KeepOutLayer");
    d.parameter("cellSize", &Params::cellSize, "grid resolution; must match the other layers'")
        .withUnit("m")
        .range(0.005, 0.5);
    d.parameter("zones", &Params::zones, "keep-out circles: name -> [x, y, radius] in the field frame").withUnit("m");
  }

  void initialize() override {
    for (const auto& [name, zone] : params.zones) {
      if (zone.size() != 3 || !(zone[2] > 0.0)) {
        throw std::invalid_argument("zone '" + name + "' must be [x, y, radius] with a positive radius");
      }
    }
  }

  void update() override {
    const FieldDimensions& field = *field_;
    const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
    const fovea::GridGeometry grid = fovea::GridGeometry::covering(-half, half, params.cellSize);
    OccupancyLayer& layer = *layer_;
    if (grid == layer.geometry && layer.cells.size() == grid.cellCount()) return;  // zones never move
    layer.reset(grid);
    layer.reliabilityTimeout = 0.0;  // configured knowledge does not fade
    for (std::size_t i = 0; i < grid.cellCount(); ++i) {
      const Eigen::Vector2d centre = grid.centreOf(grid.cellAt(i));
      for (const auto& [name, zone] : params.zones) {
        if ((centre - Eigen::Vector2d(zone[0], zone[1])).norm() <= zone[2]) layer.observe(i, 0.0, 1.0f, 0.0f, 0.0f);
      }
    }
  }

 private:
  fovea::In<FieldDimensions> field_;
  fovea::Out<OccupancyLayer> layer_;
};
FOVEA_MODULE(KeepOutZoneSource, "Example out-of-tree obstacle source: configured keep-out circles")
