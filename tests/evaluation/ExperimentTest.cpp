#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace {

// A short Table I run through the fovea program: one seed, one distance, 8 simulated seconds
// (5 s warm-up, so about 6 samples per model).
TEST(ObstacleAccuracyExperiment, WritesResultsJsonInTheReferenceFormat) {
  const auto dir = std::filesystem::temp_directory_path() / ("fovea-eval-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string command = std::string(FOVEA_EXECUTABLE) +
                              " experiment obstacle-accuracy --seeds 1 --distances 1.5 --duration 8 --out " + dir.string() +
                              " > " + (dir.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(dir / "results.json");
  ASSERT_TRUE(in) << "no results.json";
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_EQ(r.at("mode"), "image");
  EXPECT_EQ(r.at("seeds"), 1);
  ASSERT_EQ(r.at("experiments").size(), 1u);
  const auto& e = r["experiments"][0];
  EXPECT_DOUBLE_EQ(e.at("distance").get<double>(), 1.5);
  for (const char* model : {"grid", "sector"}) {
    EXPECT_GT(e.at(model).at("count").get<int>(), 0) << model;
    // Each model sees the pole: its estimates lie within half a metre of it on average.
    EXPECT_LT(e.at(model).at("mean").get<double>(), 0.5) << model;
    EXPECT_GE(e.at(model).at("std").get<double>(), 0.0) << model;
  }
  std::filesystem::remove_all(dir);
  std::filesystem::remove(dir.string() + ".log");
}

}  // namespace
