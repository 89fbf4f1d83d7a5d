#include "MatchFigure.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "Figures.h"

namespace fovea::cli {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kText(20, 20, 20);
const cv::Scalar kAxis(60, 60, 60);
const char* const kColumns[] = {"time", "state", "goals", "goalsAgainst"};

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// Names in legend order; a role or state not among them draws in its "none" colour.
const std::vector<std::string> kRoles = {"striker", "supporter", "defender", "goalie", "none"};
const std::vector<std::string> kStates = {"initial", "ready", "set", "playing", "finished"};

/// A tick spacing of 1, 2 or 5 times a power of ten giving at most ten intervals.
double tickStep(double span) {
  double step = 1.0;
  while (span / step > 10.0) {
    for (double m : {2.0, 2.5, 2.0}) {  // 1 -> 2 -> 5 -> 10
      step *= m;
      if (span / step <= 10.0) break;
    }
  }
  return step;
}

}  // namespace

MatchTimeline parseMatchTimeline(const std::vector<std::string>& lines) {
  if (lines.empty())
    throw std::runtime_error("match.csv: empty, expected the header time,state,goals,goalsAgainst,ROBOT...");
  const std::vector<std::string> header = fields(lines.front());
  bool good = header.size() > 4;
  for (std::size_t i = 0; good && i < 4; ++i) good = header[i] == kColumns[i];
  if (!good)
    throw std::runtime_error("match.csv line 1: expected the header time,state,goals,goalsAgainst,ROBOT..., got '" +
                             lines.front() + "'");
  MatchTimeline timeline;
  timeline.robots.assign(header.begin() + 4, header.end());
  for (std::size_t n = 1; n < lines.size(); ++n) {
    if (lines[n].empty()) continue;
    const std::vector<std::string> row = fields(lines[n]);
    const std::string where = "match.csv line " + std::to_string(n + 1) + ": ";
    if (row.size() != header.size())
      throw std::runtime_error(where + "expected " + std::to_string(header.size()) + " fields, got " +
                               std::to_string(row.size()));
    MatchTimeline::Sample s;
    std::size_t used = 0;
    try {
      s.time = std::stod(row[0], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != row[0].size() || !std::isfinite(s.time))
      throw std::runtime_error(where + "time '" + row[0] + "' is not a number");
    if (!timeline.samples.empty() && s.time <= timeline.samples.back().time)
      throw std::runtime_error(where + "time " + row[0] + " does not increase");
    s.state = row[1];
    s.roles.assign(row.begin() + 4, row.end());
    timeline.samples.push_back(std::move(s));
  }
  return timeline;
}

cv::Scalar roleColour(const std::string& role) {
  if (role == "striker") return {40, 40, 215};     // red
  if (role == "supporter") return {170, 60, 150};  // purple
  if (role == "defender") return {190, 110, 20};   // blue
  if (role == "goalie") return {0, 150, 240};      // orange
  return {140, 140, 140};                          // grey: none
}

cv::Scalar gameStateShade(const std::string& state) {
  // Pale, so that every role band stands out from every shade.
  if (state == "initial") return {250, 250, 250};
  if (state == "ready") return {200, 245, 250};    // pale yellow
  if (state == "set") return {215, 225, 250};      // pale rose
  if (state == "playing") return {215, 245, 215};  // pale green
  return {215, 215, 215};                          // finished (and unknown): light grey
}

cv::Mat rolesFigure(const MatchTimeline& timeline, const std::string& title) {
  if (timeline.samples.empty()) throw std::invalid_argument("match timeline has no samples to plot");
  const auto& samples = timeline.samples;
  // A sample stands for the time until the next one; the last for one sampling interval.
  const double interval = samples.size() > 1 ? samples.back().time - samples[samples.size() - 2].time : 1.0;
  const double end = samples.back().time + interval;
  const int rows = static_cast<int>(timeline.robots.size());
  const int bottom = kRolesTop + rows * kRolesRowHeight;
  cv::Mat plot(bottom + kRolesAxis, kRolesLeft + kRolesPlotWidth + kRolesRight, CV_8UC3, cv::Scalar(255, 255, 255));
  auto column = [&](double t) {
    return kRolesLeft + static_cast<int>(std::lround(std::clamp(t / end, 0.0, 1.0) * kRolesPlotWidth));
  };
  std::vector<bool> roleSeen(kRoles.size(), false), stateSeen(kStates.size(), false);
  auto mark = [](const std::vector<std::string>& names, std::vector<bool>& seen, const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    seen[it == names.end() ? names.size() - 1 : static_cast<std::size_t>(it - names.begin())] = true;
  };
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int from = column(samples[i].time);
    const int to = column(i + 1 < samples.size() ? samples[i + 1].time : end);
    if (to <= from) continue;
    cv::rectangle(plot, cv::Rect(from, kRolesTop, to - from, bottom - kRolesTop), gameStateShade(samples[i].state),
                  cv::FILLED);
    mark(kStates, stateSeen, samples[i].state);
    for (int r = 0; r < rows; ++r) {
      const std::string& role = samples[i].roles[static_cast<std::size_t>(r)];
      const int top = kRolesTop + r * kRolesRowHeight + kRolesBandMargin;
      cv::rectangle(plot, cv::Rect(from, top, to - from, kRolesRowHeight - 2 * kRolesBandMargin), roleColour(role),
                    cv::FILLED);
      mark(kRoles, roleSeen, role);
    }
  }
  // Robot names left of their rows, the axis and its ticks below them.
  for (int r = 0; r < rows; ++r) {
    const int middle = kRolesTop + r * kRolesRowHeight + kRolesRowHeight / 2;
    cv::putText(plot, timeline.robots[static_cast<std::size_t>(r)], {8, middle + 5}, kFont, 0.45, kText, 1,
                cv::LINE_AA);
  }
  cv::putText(plot, "robot / role", {8, kRolesTop - 10}, kFont, 0.45, kText, 1, cv::LINE_AA);
  cv::line(plot, {kRolesLeft, bottom}, {kRolesLeft + kRolesPlotWidth, bottom}, kAxis, 1);
  const double step = tickStep(end);
  for (double t = 0.0; t <= end + 1e-9; t += step) {
    const int x = column(t);
    cv::line(plot, {x, bottom}, {x, bottom + 5}, kAxis, 1);
    std::ostringstream label;
    label << t;
    int baseline = 0;
    const int width = cv::getTextSize(label.str(), kFont, 0.4, 1, &baseline).width;
    cv::putText(plot, label.str(), {x - width / 2, bottom + 19}, kFont, 0.4, kText, 1, cv::LINE_AA);
  }
  const std::string axis = "time [s], simulated";
  int baseline = 0;
  const int width = cv::getTextSize(axis, kFont, 0.45, 1, &baseline).width;
  cv::putText(plot, axis, {kRolesLeft + (kRolesPlotWidth - width) / 2, bottom + 40}, kFont, 0.45, kText, 1,
              cv::LINE_AA);
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < kRoles.size(); ++i)
    if (roleSeen[i]) legend.push_back({kRoles[i], roleColour(kRoles[i])});
  for (std::size_t i = 0; i < kStates.size(); ++i)
    if (stateSeen[i]) legend.push_back({"game " + kStates[i], gameStateShade(kStates[i])});
  return framed(plot, title, legend);
}

}  // namespace fovea::cli
