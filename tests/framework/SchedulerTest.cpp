#include <gtest/gtest.h>

#include "TestRepresentations.h"
#include "TestSupport.h"

namespace {
std::unique_ptr<fovea::Pipeline> pipeline(const std::string& file) {
  return std::make_unique<fovea::Pipeline>(fovea::loadConfig(testConfig(file)), testRegistry());
}
}  // namespace

TEST(Scheduler, OrdersProvidersFirstAndBreaksTiesByName) {
  // Echo only USES Doubled, so it is ready at once and sorts before Producer.
  EXPECT_EQ(pipeline("base.yaml")->order(), (std::vector<std::string>{"Echo", "Producer", "Doubler"}));
  EXPECT_EQ(pipeline("summer.yaml")->order(), (std::vector<std::string>{"Echo", "Producer", "Doubler", "Summer"}));
}

TEST(Scheduler, EachCycleUpdatesEveryRepresentationOnce) {
  auto p = pipeline("base.yaml");
  for (int i = 0; i < 3; ++i) p->runCycle();
  EXPECT_EQ(p->cycles(), 3u);
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("Raw").value, 4.5);
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("Doubled").value, 9.0);
}

TEST(Scheduler, UsesSeesLastCyclesValue) {
  auto p = pipeline("base.yaml");
  p->runCycle();
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("Echo").value, 0.0);
  p->runCycle();
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("Echo").value, 3.0);  // Doubled of cycle 1
}

TEST(Scheduler, OverlaySwapsTheProviderAndChangesBehaviour) {
  auto base = pipeline("base.yaml");
  auto swapped = pipeline("swap.yaml");
  base->runCycle();
  swapped->runCycle();
  EXPECT_EQ(swapped->providerOf("Doubled"), "Negator");
  EXPECT_DOUBLE_EQ(base->blackboard().get<Number>("Doubled").value, 3.0);
  EXPECT_DOUBLE_EQ(swapped->blackboard().get<Number>("Doubled").value, -3.0);  // repeat 2 x step 1.5, negated
}

TEST(Scheduler, TwoPipelinesInOneProcessShareNothing) {
  auto a = pipeline("base.yaml");
  auto b = pipeline("base.yaml");
  for (int i = 0; i < 5; ++i) a->runCycle();
  b->runCycle();
  EXPECT_DOUBLE_EQ(a->blackboard().get<Number>("Raw").value, 7.5);
  EXPECT_DOUBLE_EQ(b->blackboard().get<Number>("Raw").value, 1.5);
}

TEST(Scheduler, InputsNamedByParameters) {
  auto p = pipeline("summer.yaml");
  p->runCycle();
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("Sum").value, 1.5 + 3.0);
}

TEST(Scheduler, TimesModulesAndCountsOverrunsNamingTheSlowest) {
  auto config = fovea::loadConfig(testConfig("base.yaml"));
  config.cycleTime = 1e-12;  // every cycle overruns
  fovea::Pipeline p(config, testRegistry());
  std::vector<std::string> warnings;
  p.setWarningHandler([&](const std::string& w) { warnings.push_back(w); });
  for (int i = 0; i < 25; ++i) p.runCycle();
  EXPECT_EQ(p.overruns(), 25u);
  ASSERT_EQ(warnings.size(), 20u);  // then suppressed
  EXPECT_NE(warnings[0].find("cycle 0 took "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("slowest module: "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[19].find("further overrun warnings suppressed"), std::string::npos);
  ASSERT_EQ(p.moduleTimings().size(), 3u);
  for (const auto& t : p.moduleTimings()) EXPECT_EQ(t.time.count(), 25u);
  EXPECT_EQ(p.cycleTimes().count(), 25u);
  EXPECT_GT(p.cycleTimes().max(), 0.0);
}

TEST(Scheduler, NoOverrunWithinBudget) {
  auto p = pipeline("base.yaml");
  for (int i = 0; i < 10; ++i) p->runCycle();
  EXPECT_EQ(p->overruns(), 0u);
}

TEST(Scheduler, ModuleExceptionNamesModuleAndCycle) {
  auto p = fovea::testing::PipelineHarness::fromYaml("providers: {Thrown: Thrower}\n", {}, testRegistry());
  p.cycle();
  try {
    p.cycle();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "module 'Thrower' failed in cycle 1: sensor exploded");
  }
}

TEST(Handles, UsesWithoutProviderIsNotProvidedAndKeepsItsDefault) {
  auto p = pipeline("observer.yaml");
  for (int i = 0; i < 2; ++i) p->runCycle();
  EXPECT_EQ(p->providerOf("Doubled"), "");
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("ObservedProvided").value, 0.0);
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("Observed").value, Number{}.value);
}

TEST(Handles, UsesWithProviderIsProvidedAndReadsTheEntry) {
  auto p = pipeline("observer-provided.yaml");
  for (int i = 0; i < 2; ++i) p->runCycle();
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("ObservedProvided").value, 1.0);
  // Observer sorts before Doubler and only USES Doubled: it reads cycle 1's 2 x 1.5.
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("Observed").value, 3.0);
}

TEST(Handles, InListFollowsTheParametersOrder) {
  auto p = pipeline("polynomial.yaml");
  p->runCycle();
  // digits: [Doubled, Raw] with Raw 1.5 and Doubled 3: 10 x 3 + 1.5 (the other order gives 18).
  EXPECT_DOUBLE_EQ(p->blackboard().get<Number>("Polynomial").value, 31.5);
}

TEST(Handles, MisspelledOutputNameFailsWhenThePipelineIsBuilt) {
  EXPECT_EQ(configError("misspelled-output.yaml", testRegistry()),
            testConfig("misspelled-output.yaml").string() +
                ":4:12: module 'Doubler' does not provide 'Doubeld' (it provides: Doubled)");
}

TEST(Handles, RestrictedRepresentationIsRefusedToAUsesInputOutsideItsArea) {
  fovea::PlatformSpec platform;
  platform.provides.push_back({"Truth", &fovea::typeOps<Number>()});
  platform.restrictedTo["Truth"] = "evaluation";
  fovea::PipelineConfig config;
  config.file = "inline.yaml";
  config.providers["Peek"] = {YAML::Node("Peeker"), {"inline.yaml", 2, 9}};
  try {
    fovea::Pipeline p(config, testRegistry(), platform);
    FAIL() << "no error";
  } catch (const fovea::ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "inline.yaml:2:9: module 'Peeker' (modeling) uses 'Truth', which only evaluation modules may read");
  }
}
