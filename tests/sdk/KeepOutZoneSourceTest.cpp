// The example plugin tested as an out-of-tree project tests its modules: with the installed
// harness (fovea::testing), on the installed plugins and the plugin just built.
#include <gtest/gtest.h>

#include <cmath>

#include "fovea/testing/Harness.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

namespace {

using fovea::testing::ModuleHarness;

const fovea::Registry& plugins() { return fovea::testing::plugins({FOVEA_INSTALLED_PLUGINS, EXAMPLE_PLUGINS}); }

const std::map<std::string, YAML::Node> kHandlerZone = {{"zones", YAML::Load("{handler: [1.0, -1.0, 0.3]}")}};

TEST(KeepOutZoneSource, MarksTheCellsInsideEachCircleOccupied) {
  ModuleHarness h("KeepOutZoneSource", kHandlerZone, {}, plugins());
  h.cycle();
  const OccupancyLayer& layer = h.get<OccupancyLayer>("KeepOutLayer");
  const fovea::GridGeometry& grid = layer.geometry;
  // The default FieldDimensions: 6 x 4 m inside a 0.7 m border, at the default 5 cm.
  EXPECT_EQ(grid.columns(), 148);
  EXPECT_EQ(grid.rows(), 108);
  int inside = 0;
  for (std::size_t i = 0; i < grid.cellCount(); ++i) {
    const bool zone = (grid.centreOf(grid.cellAt(i)) - Eigen::Vector2d(1.0, -1.0)).norm() <= 0.3;
    ASSERT_EQ(layer.known(i, 1e4), zone) << i;  // configured knowledge never fades
    if (zone) {
      ASSERT_DOUBLE_EQ(layer.probability(i, 1e4), 1.0);
      ++inside;
    }
  }
  // About pi r^2 / cell area = 113 cells.
  EXPECT_NEAR(inside, M_PI * 0.3 * 0.3 / (0.05 * 0.05), 8.0);
}

TEST(KeepOutZoneSource, RejectsAZoneWithoutARadius) {
  EXPECT_EQ(fovea::testing::configError([] {
              ModuleHarness("KeepOutZoneSource", {{"zones", YAML::Load("{referee: [0.0, 1.0]}")}}, {}, plugins());
            }),
            "test: module 'KeepOutZoneSource': zone 'referee' must be [x, y, radius] with a positive radius");
}

// Through nothing but YAML, the zone becomes one more layer of the fused obstacle map.
TEST(KeepOutZoneSource, IsFusedIntoTheObstacleMap) {
  fovea::ConfigSchema schema;
  schema.pathKeys = {"scenario"};
  auto h = fovea::testing::PipelineHarness::fromFile(
      KEEP_OUT_CONFIG, fovea::testing::Platform().clock(&FrameInfo::time).provide<FieldDimensions>(), schema,
      plugins());
  h.cycle(0.0);
  const auto& map = h.get<ObstacleMap>();
  EXPECT_GT(map.probabilityAt(map.geometry.cellOf({1.0, -1.0})), 0.9);
  EXPECT_DOUBLE_EQ(map.probabilityAt(map.geometry.cellOf({1.0, -1.5})), 0.5);  // nobody knows this cell
}

}  // namespace
