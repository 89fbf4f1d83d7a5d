// The fovea program as a user runs it: exit codes and one-line messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "fovea/testing/Program.h"

namespace {

using fovea::testing::ProgramResult;
using fovea::testing::readFile;

/// From the source tree, as a user would type the commands, whatever the test's own directory.
ProgramResult runFovea(const std::string& arguments, const std::string& pluginPath = testPlugins().string()) {
  return fovea::testing::runProgram("FOVEA_PLUGIN_PATH='" + pluginPath + "' " + FOVEA_EXECUTABLE + " " + arguments,
                                    FOVEA_SOURCE_DIR);
}

std::string config(const std::string& name) { return "tests/framework/configs/" + name; }

}  // namespace

TEST(Cli, CheckPrintsTheExecutionOrder) {
  const ProgramResult r = runFovea("check " + config("base.yaml"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("1. Echo"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3. Doubler"), std::string::npos) << r.out;
}

TEST(Cli, CheckRejectsEachMalformedConfigWithOneLine) {
  const std::vector<std::string> bad = {
      "unknown-module.yaml", "wrong-provider.yaml", "provided-twice.yaml", "missing-provider.yaml",
      "cycle.yaml", "unknown-parameter.yaml", "wrong-type.yaml", "out-of-range.yaml", "list-out-of-range.yaml",
      "missing-file.yaml", "malformed.yaml", "unknown-key.yaml", "switched-off.yaml", "type-mismatch.yaml",
      "unknown-parameter-module.yaml", "bad-cycle-time.yaml", "summer-missing.yaml", "initialize-fails.yaml",
      "nothing-here.yaml", "robot-key.yaml"};
  for (const auto& file : bad) {
    const ProgramResult r = runFovea("check " + config(file));
    EXPECT_EQ(r.status, 1) << file;
    EXPECT_EQ(r.out, "") << file;
    ASSERT_FALSE(r.err.empty()) << file;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << file << ": " << r.err;
    EXPECT_EQ(r.err.rfind(config(file), 0), 0u) << file << ": " << r.err;
  }
  EXPECT_EQ(runFovea("check " + config("cycle.yaml")).err,
            config("cycle.yaml") + ": cyclic dependency: CycleA.A -> CycleB.B -> CycleA.A\n");
  EXPECT_EQ(runFovea("check " + config("robot-key.yaml")).err,
            config("robot-key.yaml") + ":2:1: unknown key 'robot'\n");
}

TEST(Cli, CheckLoadsTheScenarioToo) {
  const ProgramResult r = runFovea("check " + config("bad-scenario.yaml"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, config("broken-scenario.txt") + ":1:1: missing key 'field'\n");
}

TEST(Cli, CheckRefusesADeviceAsScenario) {
  const ProgramResult r = runFovea("check " + config("dev-zero-scenario.yaml"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "/dev/zero: is a character device; a YAML file must be a regular file\n");
}

TEST(Cli, ScenarioRobotParametersAreChecked) {
  const ProgramResult r = runFovea("run " + config("robot-parameters.yaml") + " --cycles 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, config("robot-parameters-scenario.txt") +
                       ":10:35: parameter 'Producer.step' value 500 is out of range [0, 100]\n");
}

TEST(Cli, CheckReportsPluginLoadFailure) {
  const ProgramResult r =
      runFovea("check " + config("base.yaml"), testPlugins().string() + ":" + testPlugins("broken").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("Unresolved.so: cannot load plugin: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("undefined symbol"), std::string::npos) << r.err;
}

TEST(Cli, ModulesJsonListsEveryPlugin) {
  const ProgramResult r = runFovea("modules --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  bool sawDoubler = false;
  for (const auto& m : json["modules"]) {
    if (m["name"] == "Doubler") {
      sawDoubler = true;
      EXPECT_EQ(m["requires"][0]["name"], "Raw");
      EXPECT_EQ(m["requires"][0]["type"], "Number");
      EXPECT_EQ(m["provides"][0]["name"], "Doubled");
    }
    if (m["name"] == "Producer") {
      EXPECT_EQ(m["parameters"][0]["name"], "step");
      EXPECT_EQ(m["parameters"][0]["default"], "1");
      EXPECT_EQ(m["parameters"][0]["min"], 0.0);
    }
  }
  EXPECT_TRUE(sawDoubler);
}

TEST(Cli, RunWritesSummary) {
  const fovea::testing::TemporaryDirectory dir("fovea-run");
  const ProgramResult r = runFovea("run " + config("base.yaml") + " --cycles 50 --out " + dir.path().string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(readFile(dir / "summary.json"));
  EXPECT_EQ(summary["cycles"], 50);
  EXPECT_EQ(summary["overruns"], 0);
  EXPECT_GT(summary["cycleTime"]["max"].get<double>(), 0.0);
  EXPECT_TRUE(summary["modules"].contains("Doubler"));
  EXPECT_TRUE(summary["metrics"].is_object());
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(runFovea("check").status, 2);
  EXPECT_EQ(runFovea("frobnicate").status, 2);
  const ProgramResult policy = runFovea("experiment gaze-coverage --policies ActiveGazeControl,LookAtTheSky");
  EXPECT_EQ(policy.status, 2);
  EXPECT_NE(policy.err.find("LookAtTheSky"), std::string::npos) << policy.err;
  const ProgramResult help = runFovea("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("Exit codes"), std::string::npos);
}

TEST(Cli, ModuleFailureAtRunTimeExitsThree) {
  const fovea::testing::TemporaryDirectory dir("fovea-fail");
  std::ofstream(dir / "thrower.yaml") << "providers: {Thrown: Thrower}\n";
  const ProgramResult r = runFovea("run " + (dir / "thrower.yaml").string() + " --cycles 5");
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.err, "module 'Thrower' failed in cycle 1: sensor exploded\n");
}
