// The out-of-tree plugin, loaded from its own build directory next to the installed plugins,
// becomes one more layer of the fused obstacle map through nothing but YAML.
#include <gtest/gtest.h>

#include "FieldLoader.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

TEST(Sdk, OutOfTreeLayerIsFusedIntoTheObstacleMap) {
  fovea::Registry registry({std::filesystem::path(FOVEA_SDK_PREFIX) / "lib" / "fovea" / "plugins", FOVEA_SDK_BUILD});
  ASSERT_TRUE(registry.failures().empty()) << registry.failures().front().message();
  ASSERT_NE(registry.find("KeepOutZoneSource"), nullptr);

  fovea::ConfigSchema schema;
  schema.pathKeys = {"scenario"};
  const auto config = fovea::loadConfig("tests/sdk/keep-out.yaml", schema);
  fovea::PlatformSpec platform;
  platform.provides = {{"FrameInfo", &fovea::typeOps<FrameInfo>()}, {"FieldDimensions", &fovea::typeOps<FieldDimensions>()}};
  fovea::Pipeline pipeline(config, registry, platform);
  pipeline.blackboard().get<FieldDimensions>() = fovea::loadField("configs/fields/kidsize-2011.yaml");
  pipeline.runCycle();

  const auto& map = pipeline.blackboard().get<ObstacleMap>();
  const auto zone = map.geometry.cellOf({1.0, -1.0});
  const auto beside = map.geometry.cellOf({1.0, -1.5});
  EXPECT_GT(map.probabilityAt(zone), 0.9);
  EXPECT_DOUBLE_EQ(map.probabilityAt(beside), 0.5);  // nobody knows this cell
}
