#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

// `fovea experiment ARGUMENTS --out DIR` in a fresh temporary DIR, removed again at the end.
class ExperimentRun {
 public:
  ExperimentRun(const std::string& name, const std::string& arguments)
      : dir_(std::filesystem::temp_directory_path() / ("fovea-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    command_ = std::string(FOVEA_EXECUTABLE) + " experiment " + name + " " + arguments + " --out " + dir_.string() +
               " > " + log() + " 2>&1";
    status_ = std::system(command_.c_str());
  }
  ~ExperimentRun() {
    std::filesystem::remove_all(dir_);
    std::filesystem::remove(log());
  }
  ExperimentRun(const ExperimentRun&) = delete;
  ExperimentRun& operator=(const ExperimentRun&) = delete;

  /// Fails the test unless the run exited with 0 and wrote results.json.
  nlohmann::json results() const {
    EXPECT_EQ(status_, 0) << command_;
    std::ifstream in(dir_ / "results.json");
    EXPECT_TRUE(in) << "no results.json";
    return in ? nlohmann::json::parse(in) : nlohmann::json::object();
  }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::string log() const { return dir_.string() + ".log"; }

  std::filesystem::path dir_;
  std::string command_;
  int status_ = -1;
};

// A short Table I run through the fovea program: one seed, one distance, 8 simulated seconds
// (5 s warm-up, so about 6 samples per model).
TEST(ObstacleAccuracyExperiment, WritesResultsJsonInTheReferenceFormat) {
  const ExperimentRun run("obstacle-accuracy", "--seeds 1 --distances 1.5 --duration 8");
  const nlohmann::json r = run.results();
  ASSERT_FALSE(r.empty());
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
}

// Table II end to end, one seed: the full pipeline on rendered images, active gaze and look-at-ball
// (the scan pattern is left out, and the run cut to 40 s, the first 30 s of the loop, to save time
// under the sanitizers). On seed 1 active gaze reaches 100 / 87.4 / 99.3 % (ball / field / front)
// and look-at-ball 100 / 52.8 / 36.1 %; the test asks the targets of the mean over seeds.
TEST(GazeCoverageExperiment, ActiveGazeKeepsTheBallAndCoversTheFieldAndTheFront) {
  const ExperimentRun run("gaze-coverage", "--seeds 1 --duration 40 --policies ActiveGazeControl,LookAtBall");
  const nlohmann::json r = run.results();
  ASSERT_FALSE(r.empty());
  const nlohmann::json& policies = r.at("policies");
  auto metric = [&](const char* policy, const char* name) {
    return policies.at(policy).at(name).at("mean").get<double>();
  };
  EXPECT_GE(metric("ActiveGazeControl", "ballValidity"), 90.0);
  EXPECT_GE(metric("ActiveGazeControl", "fieldObserved"), 80.0);
  EXPECT_GE(metric("ActiveGazeControl", "frontObserved"), 99.0);
  // Looking at the ball keeps it, but sees little of the field and only part of the front.
  EXPECT_GE(metric("LookAtBall", "ballValidity"), 95.0);
  EXPECT_GT(metric("ActiveGazeControl", "fieldObserved"), metric("LookAtBall", "fieldObserved") + 15.0);
  EXPECT_GT(metric("ActiveGazeControl", "frontObserved"), metric("LookAtBall", "frontObserved") + 50.0);
  // The body turns towards the ball, so looking at it sees part of the front (the paper's 45 %);
  // facing the direction of travel it saw 11 %.
  EXPECT_GT(metric("LookAtBall", "frontObserved"), 25.0);
  EXPECT_FALSE(policies.contains("ScanPattern")) << "--policies left it out";
  for (const char* policy : {"ActiveGazeControl", "LookAtBall"}) {
    EXPECT_LE(metric(policy, "frontObserved"), metric(policy, "frontObservable"))
        << policy << ": observed above its ceiling";
  }
  EXPECT_TRUE(std::filesystem::exists(run.dir() / "figures")) << "no Fig. 5 panels";
}

}  // namespace
