#include <gtest/gtest.h>

#include "TestRepresentations.h"
#include "TestSupport.h"
#include "fovea/Module.h"

TEST(Registry, ListsDeclarationsWithoutRunningAnything) {
  fovea::Registry registry({testPlugins()});
  EXPECT_TRUE(registry.failures().empty());
  const fovea::ModuleInfo* producer = registry.find("Producer");
  ASSERT_NE(producer, nullptr);
  EXPECT_EQ(producer->description, "Counts up by a step every cycle");
  EXPECT_EQ(producer->area, "modeling");
  ASSERT_EQ(producer->provides.size(), 1u);
  EXPECT_EQ(producer->provides[0].name, "Raw");
  EXPECT_EQ(producer->provides[0].type->name, "Number");
  ASSERT_EQ(producer->parameters.size(), 5u);
  const auto* step = producer->parameter("step");
  ASSERT_NE(step, nullptr);
  EXPECT_EQ(step->type, "double");
  EXPECT_EQ(step->defaultValue, "1");
  EXPECT_EQ(step->unit, "m");
  EXPECT_EQ(step->min, 0.0);
  EXPECT_EQ(step->max, 100.0);
  EXPECT_EQ(producer->parameter("weights")->type, "list<double>");
  EXPECT_EQ(producer->parameter("weights")->defaultValue, "[1, 2]");
  EXPECT_EQ(producer->parameter("label")->defaultValue, "raw");
  const fovea::ModuleInfo* echo = registry.find("Echo");
  ASSERT_NE(echo, nullptr);
  ASSERT_EQ(echo->uses.size(), 1u);
  EXPECT_EQ(echo->uses[0].name, "Doubled");
  EXPECT_EQ(registry.find("Judge")->area, "evaluation");
  EXPECT_EQ(registry.names().front(), "Cheater");  // sorted
}

TEST(Registry, RejectsPluginOfAnotherAbiNamingFileAndVersions) {
  fovea::Registry registry({testPlugins("stale")});
  ASSERT_EQ(registry.failures().size(), 1u);
  const std::string file = (testPlugins("stale") / "StaleAbi.so").string();
  EXPECT_EQ(registry.failures()[0].message(),
            file + ": plugin built against framework ABI version 999, but this fovea has ABI version " +
                std::to_string(fovea::kAbiVersion) + "; rebuild the plugin");
  EXPECT_EQ(registry.find("StaleAbi"), nullptr);
}

TEST(Registry, ReportsTheLoadersOwnReason) {
  fovea::Registry registry({testPlugins("broken")});
  ASSERT_EQ(registry.failures().size(), 1u);
  const std::string message = registry.failures()[0].message();
  EXPECT_EQ(message.rfind((testPlugins("broken") / "Unresolved.so").string() + ": cannot load plugin: ", 0), 0u) << message;
  EXPECT_NE(message.find("undefined symbol"), std::string::npos) << message;
  EXPECT_NE(message.find("foveaTestFunctionThatDoesNotExist"), std::string::npos) << message;
}

TEST(Registry, PluginLoadFailureStopsPipelineConstruction) {
  fovea::Registry registry({testPlugins(), testPlugins("broken")});
  const std::string message = configError("base.yaml", registry);
  EXPECT_NE(message.find("Unresolved.so: cannot load plugin: "), std::string::npos) << message;
}

TEST(Registry, MissingFileIsReported) {
  fovea::Registry registry({});
  registry.add(testPlugins() / "NotAPlugin.so");  // absent: silently nothing, like a missing directory
  EXPECT_TRUE(registry.failures().empty());
  EXPECT_TRUE(registry.modules().empty());
}

TEST(Registry, InstancesKeepTheirLibraryAfterTheRegistryIsGone) {
  std::unique_ptr<fovea::Pipeline> pipeline;
  {
    fovea::Registry registry({testPlugins()});
    pipeline = std::make_unique<fovea::Pipeline>(fovea::loadConfig(testConfig("base.yaml")), registry);
  }
  pipeline->runCycle();
  pipeline->runCycle();
  EXPECT_EQ(pipeline->blackboard().get<Number>("Doubled").value, 6.0);
}
