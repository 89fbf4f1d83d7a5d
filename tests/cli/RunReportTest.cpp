// The metrics table of `fovea run` from a summary: units, scaling, and the targets and paper
// figures only where a document gives them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "RunReport.h"

namespace {

using fovea::cli::metricsReport;

nlohmann::json summary() {
  return nlohmann::json::parse(R"({
    "cycles": 1818,
    "modules": {"VisionObstacleMapper": {"mean": 0.0007}, "ObstacleMapFusion": {"mean": 0.0002},
                "EntropyMapProvider": {"mean": 0.0004}, "ActiveGazeControl": {"mean": 0.0001}},
    "metrics": {"cycles": 1515, "ballValidity": 99.5, "ballValidityRaw": 100.0, "fieldObserved": 62.25,
                "frontObserved": 97.125, "frontObservable": 100.0,
                "localization": {"positionRmse": 0.1114, "headingRmse": 0.0271, "lostShare": 0.02},
                "map": {"precision": 0.625, "recall": 0.8564, "positionError": 0.0283},
                "obstacleErrors": {"grid": {"std": 0.0149, "mean": 0.0534, "count": 120}}}
  })");
}

/// The line of the table whose label is `label` ("" if none).
std::string line(const std::string& table, const std::string& label) {
  std::istringstream lines(table);
  for (std::string l; std::getline(lines, l);)
    if (l.rfind("  " + label + "  ", 0) == 0) return l;
  return "";
}

TEST(RunReport, ShowsEachMetricWithItsUnit) {
  const std::string table = metricsReport(summary(), "ActiveGazeControl");
  EXPECT_NE(table.find("1515 cycles after its warm-up"), std::string::npos) << table;
  EXPECT_NE(line(table, "ball model validity").find("99.50 %"), std::string::npos) << table;
  EXPECT_NE(line(table, "position RMSE").find("0.111 m"), std::string::npos) << table;
  EXPECT_NE(line(table, "heading RMSE").find("0.027 rad"), std::string::npos) << table;
  // lostShare is a fraction in the JSON; the table shows a percentage.
  EXPECT_NE(line(table, "cycles lost (error > 0.5 m)").find("2.00 %"), std::string::npos) << table;
  EXPECT_NE(line(table, "precision").find("0.625"), std::string::npos) << table;
  // Table I's unit: mm.
  EXPECT_NE(line(table, "grid map (ObstacleList), standard deviation").find("14.9 mm"), std::string::npos) << table;
  EXPECT_NE(line(table, "grid map (ObstacleList), samples").find("120"), std::string::npos) << table;
  EXPECT_NE(line(table, "obstacle mapping and fusion").find("0.900 ms"), std::string::npos) << table;
  EXPECT_EQ(table.find("{"), std::string::npos) << "no raw JSON: " << table;
}

TEST(RunReport, PaperColumnFollowsTheHeadBehaviour) {
  const std::string active = metricsReport(summary(), "ActiveGazeControl");
  EXPECT_NE(line(active, "ball model validity").find("Table II: paper 79.96 %, target >= 90 %"), std::string::npos)
      << active;
  EXPECT_NE(line(active, "robot's front observed").find("Table II: paper 100.00 %, target >= 99 %"), std::string::npos);
  const std::string lookAtBall = metricsReport(summary(), "LookAtBall");
  EXPECT_NE(line(lookAtBall, "soccer field observed").find("Table II: paper 53.33 %"), std::string::npos) << lookAtBall;
  EXPECT_EQ(line(lookAtBall, "soccer field observed").find("target"), std::string::npos) << lookAtBall;
  // The paper has no column for a scan pattern, and no document sets it a target.
  const std::string scan = metricsReport(summary(), "ScanPattern");
  EXPECT_EQ(scan.find("Table II"), std::string::npos) << scan;
  EXPECT_EQ(line(scan, "ball model validity").find("target"), std::string::npos) << scan;
  // Metrics no document gives a figure for stand alone.
  EXPECT_EQ(line(active, "position RMSE").find("paper"), std::string::npos) << active;
  EXPECT_EQ(line(active, "position RMSE").find("target"), std::string::npos) << active;
}

TEST(RunReport, SaysSoWhenNoCycleWasEvaluated) {
  nlohmann::json s = summary();
  s["metrics"] = {{"cycles", 0}, {"fieldObserved", 0.0}, {"frontObservable", 0.0}, {"frontObserved", 0.0}};
  const std::string table = metricsReport(s, "ActiveGazeControl");
  EXPECT_NE(table.find("no cycle evaluated"), std::string::npos) << table;
  EXPECT_EQ(line(table, "soccer field observed"), "") << table;
}

TEST(RunReport, ListsMetricsItDoesNotKnowUnderTheirPaths) {
  nlohmann::json s = summary();
  s["metrics"]["map"]["future"] = {{"part", {{"rate", 0.75}}}};
  const std::string table = metricsReport(s, "");
  EXPECT_NE(line(table, "map.future.part.rate").find("0.7500"), std::string::npos) << table;
  EXPECT_EQ(line(table, "map.precision"), "") << "shown above, not repeated: " << table;
}

TEST(RunReport, MapBreakdownPerBandKindTrailAndCause) {
  nlohmann::json s = summary();
  s["metrics"]["map"]["bands"] = {{"1-2", {{"precision", 0.75}, {"recall", 0.5}, {"reported", 4}, {"truths", 6}}}};
  s["metrics"]["map"]["trail"] = {{"mean", 0.125}, {"max", 0.25}, {"samples", 10}};
  s["metrics"]["map"]["falsePositives"] = {{"fieldBoundary", 7}};
  s["metrics"]["map"]["errors"] = nlohmann::json::array();
  const std::string table = metricsReport(s, "");
  EXPECT_NE(line(table, "precision, 1-2 m from the robot").find("0.750"), std::string::npos) << table;
  EXPECT_NE(line(table, "recall, 1-2 m from the robot").find("0.500"), std::string::npos) << table;
  EXPECT_NE(line(table, "trail behind moving obstacles, mean").find("0.125 m"), std::string::npos) << table;
  EXPECT_NE(line(table, "false positives, fieldBoundary").find("7 cycles"), std::string::npos) << table;
  EXPECT_EQ(line(table, "map.bands.1-2.reported"), "") << "counts stay in summary.json: " << table;
  EXPECT_EQ(line(table, "map.errors"), "") << table;
}

TEST(RunReport, NothingWithoutMetrics) {
  nlohmann::json s = summary();
  s["metrics"] = nlohmann::json::object();
  EXPECT_EQ(metricsReport(s, ""), "");
}

}  // namespace
