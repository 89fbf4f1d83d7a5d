// Every configuration error a user can make, each pinned to its one-line message.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "TestRepresentations.h"
#include "TestSupport.h"

namespace {

class ConfigErrors : public ::testing::Test {
 protected:
  fovea::Registry registry{{testPlugins()}};
  std::string path(const std::string& name) { return testConfig(name).string(); }
};

}  // namespace

TEST_F(ConfigErrors, ValidConfigBuilds) { EXPECT_EQ(configError("base.yaml", registry), ""); }

TEST_F(ConfigErrors, UnknownModuleWithSuggestion) {
  EXPECT_EQ(configError("unknown-module.yaml", registry),
            path("unknown-module.yaml") + ":3:12: unknown module 'Dobler' (did you mean 'Doubler'?)");
}

TEST_F(ConfigErrors, ModuleThatDoesNotProvideTheRepresentation) {
  EXPECT_EQ(configError("wrong-provider.yaml", registry),
            path("wrong-provider.yaml") + ":2:8: module 'Doubler' does not provide 'Raw' (it provides: Doubled)");
}

TEST_F(ConfigErrors, RepresentationProvidedTwice) {
  EXPECT_EQ(configError("provided-twice.yaml", registry),
            path("provided-twice.yaml") + ":3:9: representation 'Raw' provided twice: by 'Producer' and by 'Twin'");
}

TEST_F(ConfigErrors, RepresentationProvidedByThePlatformToo) {
  fovea::PlatformSpec platform;
  platform.provides.push_back({"Raw", &fovea::typeOps<Number>()});
  EXPECT_EQ(configError("base.yaml", registry, platform),
            path("base.yaml") + ":3:8: representation 'Raw' provided twice: by the platform and by 'Producer'");
}

TEST_F(ConfigErrors, MissingProviderNamesWhoRequiresIt) {
  EXPECT_EQ(configError("missing-provider.yaml", registry),
            path("missing-provider.yaml") + ": no provider for 'Raw', required by 'Doubler'");
}

TEST_F(ConfigErrors, SwitchedOffButRequired) {
  EXPECT_EQ(configError("switched-off.yaml", registry),
            path("switched-off.yaml") + ":3:8: 'Raw' is switched off, but 'Doubler' requires it");
}

TEST_F(ConfigErrors, CyclicDependencyWithFullPath) {
  EXPECT_EQ(configError("cycle.yaml", registry),
            path("cycle.yaml") + ": cyclic dependency: CycleA.A -> CycleB.B -> CycleA.A");
}

TEST_F(ConfigErrors, UnknownParameterWithSuggestion) {
  EXPECT_EQ(
      configError("unknown-parameter.yaml", registry),
      path("unknown-parameter.yaml") + ":4:5: unknown parameter 'stpe' of module 'Producer' (did you mean 'step'?)");
}

TEST_F(ConfigErrors, ParametersForUnknownModule) {
  EXPECT_EQ(configError("unknown-parameter-module.yaml", registry),
            path("unknown-parameter-module.yaml") +
                ":3:3: parameters for unknown module 'Prodcer' (did you mean 'Producer'?)");
}

TEST_F(ConfigErrors, ParameterOfTheWrongType) {
  EXPECT_EQ(configError("wrong-type.yaml", registry),
            path("wrong-type.yaml") + ":4:11: parameter 'Producer.step' expects a finite number, got 'fast'");
}

TEST_F(ConfigErrors, ParameterOutOfRange) {
  EXPECT_EQ(configError("out-of-range.yaml", registry),
            path("out-of-range.yaml") + ":4:11: parameter 'Producer.step' value 500 is out of range [0, 100]");
  EXPECT_EQ(configError("list-out-of-range.yaml", registry),
            path("list-out-of-range.yaml") + ":4:14: parameter 'Producer.weights' value 20 is out of range [0, 10]");
}

TEST_F(ConfigErrors, TypeMismatchBetweenProviderAndReader) {
  EXPECT_EQ(
      configError("type-mismatch.yaml", registry),
      path("type-mismatch.yaml") + ":3:12: 'Raw' is a 'Number' from 'Producer', but 'TextReader' reads it as a 'Text'");
}

TEST_F(ConfigErrors, MissingFile) {
  EXPECT_EQ(configError("missing-file.yaml", registry),
            path("missing-file.yaml") + ":1:10: extends 'not-there.yaml': no such file " + path("not-there.yaml"));
  EXPECT_EQ(configError("nothing-here.yaml", registry), path("nothing-here.yaml") + ": no such file");
}

TEST_F(ConfigErrors, MalformedYaml) {
  EXPECT_EQ(configError("malformed.yaml", registry),
            path("malformed.yaml") + ":4:1: malformed YAML: end of sequence flow not found");
}

TEST_F(ConfigErrors, UnknownTopLevelKey) {
  EXPECT_EQ(configError("unknown-key.yaml", registry),
            path("unknown-key.yaml") + ":1:1: unknown key 'provders' (did you mean 'providers'?)");
}

TEST_F(ConfigErrors, BadCycleTime) {
  EXPECT_EQ(configError("bad-cycle-time.yaml", registry),
            path("bad-cycle-time.yaml") + ":2:12: 'cycleTime' must be a number of seconds in (0, 10), got '-1'");
}

TEST_F(ConfigErrors, InputsNamedByAParameterAreChecked) {
  EXPECT_EQ(configError("summer.yaml", registry), "");
  EXPECT_EQ(configError("summer-missing.yaml", registry),
            path("summer-missing.yaml") + ": no provider for 'Tripled', required by 'Summer'");
}

TEST_F(ConfigErrors, InitializeCanRejectParameters) {
  EXPECT_EQ(configError("initialize-fails.yaml", registry),
            path("initialize-fails.yaml") + ": module 'Thrower': failAtCycle 0 would fail before the first cycle");
}

TEST_F(ConfigErrors, RestrictedRepresentationOnlyForItsArea) {
  fovea::PlatformSpec platform;
  platform.provides.push_back({"Truth", &fovea::typeOps<Number>()});
  platform.restrictedTo["Truth"] = "evaluation";
  fovea::PipelineConfig config;
  config.file = "inline.yaml";
  config.providers["Verdict"] = {YAML::Node("Judge"), {"inline.yaml", 2, 12}};
  EXPECT_NO_THROW(fovea::Pipeline(config, registry, platform));
  config.providers["Cheat"] = {YAML::Node("Cheater"), {"inline.yaml", 3, 10}};
  try {
    fovea::Pipeline pipeline(config, registry, platform);
    FAIL() << "no error";
  } catch (const fovea::ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "inline.yaml:3:10: module 'Cheater' (modeling) requires 'Truth', which only evaluation modules may read");
  }
}

TEST(Config, OverlaysMergePerKeyAndResolvePathsAgainstTheIncludingFile) {
  fovea::ConfigSchema schema;
  schema.pathKeys = {"robot"};
  const auto config = fovea::loadConfig(testConfig("swap.yaml"), schema);
  EXPECT_EQ(config.providers.at("Doubled").node.Scalar(), "Negator");
  EXPECT_EQ(config.providers.at("Raw").node.Scalar(), "Producer");
  EXPECT_EQ(config.parameters.at("Producer").at("step").node.Scalar(), "1.5");
  EXPECT_EQ(config.parameters.at("Producer").at("repeat").node.Scalar(), "2");
  EXPECT_DOUBLE_EQ(config.cycleTime, 0.033);
}

TEST(YamlFile, OnlyRegularFilesUpToTheLimitAreRead) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("fovea-yaml-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto errorOf = [](const fs::path& file) {
    try {
      fovea::loadYamlFile(file);
    } catch (const fovea::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(errorOf(dir), dir.string() + ": is a directory; a YAML file must be a regular file");
  // Reading either would never end: /dev/zero has no end, a FIFO blocks until a writer comes.
  EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero: is a character device; a YAML file must be a regular file");
  const fs::path fifo = dir / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf(fifo), fifo.string() + ": is a FIFO; a YAML file must be a regular file");
  // Sparse: no disk space, and refused from its size before a byte is read.
  const fs::path big = dir / "big.yaml";
  std::ofstream(big) << "name: big\n";
  fs::resize_file(big, fovea::kMaxYamlFileSize + 1);
  EXPECT_EQ(errorOf(big), big.string() + ": too large for a YAML file (16777217 bytes; at most 16 MiB)");
  fs::resize_file(big, 10);
  EXPECT_EQ(fovea::loadYamlFile(big)["name"].as<std::string>(), "big");
  fs::remove_all(dir);
}

// Experiments build one configuration per variant from a copy of the pipeline's; a copy shares
// its YAML nodes with the original. A value assigned in the copy stays its own: while Located's
// assignment was YAML::Node's, which writes through, the base and every other variant built from
// it had the value too (the localization experiment's figure-eight runs walked the wing oval's
// loop).
TEST(Config, SettingAValueInACopyLeavesTheOriginalAsItWas) {
  fovea::PipelineConfig base;
  base.parameters["SelfLocator"]["startPose"] = {YAML::Load("[-3.0, -2.0, 0.588]"), {}};
  base.providers["HeadMotionRequest"] = {YAML::Node("ActiveGazeControl"), {}};
  fovea::PipelineConfig wing = base;
  wing.parameters["SelfLocator"]["startPose"] = fovea::Located{YAML::Load("[-3.5, 0.0, 0.0]"), {}};
  wing.providers["HeadMotionRequest"] = fovea::Located{YAML::Node("LookAtBall"), {}};
  fovea::PipelineConfig other = base;
  for (const fovea::PipelineConfig* c : {&base, &other}) {
    EXPECT_DOUBLE_EQ(c->parameters.at("SelfLocator").at("startPose").node[0].as<double>(), -3.0);
    EXPECT_EQ(c->providers.at("HeadMotionRequest").node.as<std::string>(), "ActiveGazeControl");
  }
  EXPECT_DOUBLE_EQ(wing.parameters.at("SelfLocator").at("startPose").node[0].as<double>(), -3.5);
  EXPECT_EQ(wing.providers.at("HeadMotionRequest").node.as<std::string>(), "LookAtBall");
}
