// Every file under configs/, found when the test runs, loaded the way its users load it: each
// pipeline, and each experiment's, as `fovea check` builds it (plugins, providers, parameters,
// scenario, field and robot files; nothing runs), each scenario as a simulation world, each field
// description. A new config file is covered without touching this test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "FieldLoader.h"
#include "SimulatedWorld.h"
#include "fovea/testing/Program.h"

namespace {

namespace fs = std::filesystem;

const fs::path kConfigs = fs::path(FOVEA_SOURCE_DIR) / "configs";

/// The YAML files under configs/, relative to the repository, sorted.
std::vector<fs::path> configFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kConfigs)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(fs::relative(entry.path(), FOVEA_SOURCE_DIR));
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool under(const fs::path& file, const std::string& folder) {
  return file.parent_path() == fs::path("configs") / folder;
}

class ConfigFile : public ::testing::TestWithParam<fs::path> {};

TEST_P(ConfigFile, Loads) {
  const fs::path& file = GetParam();
  if (under(file, "fields")) {
    EXPECT_FALSE(fovea::loadField(file).name.empty());
  } else if (under(file, "scenarios")) {
    EXPECT_FALSE(fovea::SimulatedWorld::fromFiles(file, 1)->cognitionRobots().empty()) << "no robot runs cognition";
  } else {
    // An experiment file is checked by its name: fovea loads the experiment, then its pipeline.
    const std::string argument = under(file, "experiments") ? file.stem().string() : file.string();
    const fovea::testing::ProgramResult r =
        fovea::testing::runProgram(std::string(FOVEA_EXECUTABLE) + " check " + argument);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out.rfind(argument + ": ok, ", 0), 0u) << r.out;
  }
}

INSTANTIATE_TEST_SUITE_P(Configs, ConfigFile, ::testing::ValuesIn(configFiles()),
                         [](const ::testing::TestParamInfo<fs::path>& info) {
                           std::string name = info.param.string();
                           std::replace_if(
                               name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return name;
                         });

// The search itself: the pipelines no other test loads are among the files found.
TEST(Configs, FindsEveryKindOfConfig) {
  const std::vector<fs::path> files = configFiles();
  for (const char* file :
       {"configs/default.yaml", "configs/paper.yaml", "configs/look-at-ball.yaml", "configs/scan-pattern.yaml",
        "configs/scenarios/fig2.yaml", "configs/fields/kidsize-2011.yaml"}) {
    EXPECT_NE(std::find(files.begin(), files.end(), fs::path(file)), files.end()) << file;
  }
}

}  // namespace
