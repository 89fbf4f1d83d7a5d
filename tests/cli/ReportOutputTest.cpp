// The report as the program prints it: the metrics table on standard output carries the values of
// summary.json, and without a terminal no progress line appears anywhere.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "fovea/testing/Program.h"

namespace {

using fovea::testing::ProgramResult;
using fovea::testing::readFile;

ProgramResult runFovea(const std::string& arguments) {
  return fovea::testing::runProgram(std::string(FOVEA_EXECUTABLE) + " " + arguments, FOVEA_SOURCE_DIR);
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string lineStartingWith(const std::string& text, const std::string& start) {
  std::istringstream lines(text);
  for (std::string l; std::getline(lines, l);)
    if (l.rfind(start, 0) == 0) return l;
  return "";
}

TEST(ReportOutput, RunPrintsTheMetricsOfItsSummaryAsATable) {
  const fovea::testing::TemporaryDirectory dir("fovea-report");
  const ProgramResult r = runFovea("run tests/cli/report.yaml --cycles 45 --out " + dir.path().string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto metrics = nlohmann::json::parse(readFile(dir / "summary.json")).at("metrics");
  ASSERT_GT(metrics.at("cycles").get<int>(), 0);

  EXPECT_NE(r.out.find(std::to_string(metrics["cycles"].get<int>()) + " cycles after its warm-up"), std::string::npos)
      << r.out;
  const std::string ball = lineStartingWith(r.out, "  ball model validity ");
  EXPECT_NE(ball.find(fixed(metrics["ballValidity"].get<double>(), 2) + " %"), std::string::npos) << r.out;
  EXPECT_NE(ball.find("Table II: paper 97.01 %"), std::string::npos) << "LookAtBall's column: " << ball;
  const std::string field = lineStartingWith(r.out, "  soccer field observed ");
  EXPECT_NE(field.find(fixed(metrics["fieldObserved"].get<double>(), 2) + " %"), std::string::npos) << r.out;
  const std::string rmse = lineStartingWith(r.out, "  position RMSE ");
  EXPECT_NE(rmse.find(fixed(metrics["localization"]["positionRmse"].get<double>(), 3) + " m"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("metrics: {"), std::string::npos) << "the raw JSON line is gone: " << r.out;

  // Standard error is a pipe here, not a terminal: no progress line on either stream.
  for (const std::string* stream : {&r.out, &r.err}) {
    EXPECT_EQ(stream->find('\r'), std::string::npos) << *stream;
    EXPECT_EQ(stream->find("simulated"), std::string::npos) << *stream;
    EXPECT_EQ(stream->find("cycle 45/45"), std::string::npos) << *stream;
  }
}

TEST(ReportOutput, ExperimentShowsNoProgressLineWithoutATerminal) {
  const ProgramResult experiment = runFovea("experiment run tests/cli/report-experiment.yaml --jobs 2 --json");
  ASSERT_EQ(experiment.status, 0) << experiment.err;
  EXPECT_TRUE(nlohmann::json::accept(experiment.out)) << "standard output is the JSON alone: " << experiment.out;
  EXPECT_EQ(experiment.err.find('\r'), std::string::npos) << experiment.err;
  EXPECT_EQ(experiment.err.find("runs "), std::string::npos) << experiment.err;
  EXPECT_EQ(experiment.err.find("simulated"), std::string::npos) << experiment.err;
}

}  // namespace
