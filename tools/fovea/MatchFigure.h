#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fovea::cli {

/// DIR/match.csv of `fovea run --out DIR` (docs/match.md): once a simulated second the time, the
/// GameController state, the score and every own robot's role.
struct MatchTimeline {
  struct Sample {
    double time = 0.0;               ///< s, simulated
    std::string state;               ///< initial, ready, set, playing, finished
    std::vector<std::string> roles;  ///< one per robot; "-" when the robot has no RobotRole
  };
  std::vector<std::string> robots;  ///< the robots' names, in the file's column order
  std::vector<Sample> samples;      ///< in time order
};

/// Parses match.csv's lines (header first). Throws std::runtime_error naming the line for a
/// header that is not `time,state,goals,goalsAgainst,ROBOT...`, a row with another number of
/// fields, a time that is not a number or does not increase.
MatchTimeline parseMatchTimeline(const std::vector<std::string>& lines);

/// Layout of rolesFigure, px: the plot area begins `kRolesLeft` from the image's left edge and
/// `kRolesTitle` below its top (the title bar) and is `kRolesPlotWidth` wide; time runs linearly
/// from 0 s at its left to the end of the last sample (last time plus the sampling interval) at its
/// right. Robot r's row spans `kRolesRowHeight` from `kRolesTop + r * kRolesRowHeight`; its role
/// band fills the row but `kRolesBandMargin` at top and bottom, where the game state's shade shows.
constexpr int kRolesTitle = 32;
constexpr int kRolesLeft = 110;
constexpr int kRolesPlotWidth = 860;
constexpr int kRolesRight = 30;
constexpr int kRolesTop = 28;
constexpr int kRolesRowHeight = 40;
constexpr int kRolesBandMargin = 8;
constexpr int kRolesAxis = 46;  ///< below the rows: ticks, their labels and the axis label

/// BGR colour of a role's band: striker, supporter, defender, goalie; any other name (also "-",
/// no role) is "none".
cv::Scalar roleColour(const std::string& role);
/// BGR shade of a GameController state behind the rows: initial, ready, set, playing, finished.
cv::Scalar gameStateShade(const std::string& state);

/// The roles of the robots over time: one row per robot, a band per sample in its role's colour,
/// the game state shaded behind, time on the x axis, a title bar and a legend of the roles and
/// states that occur (framed()). Width kRolesLeft + kRolesPlotWidth + kRolesRight. Throws
/// std::invalid_argument for a timeline without samples.
cv::Mat rolesFigure(const MatchTimeline& timeline, const std::string& title);

}  // namespace fovea::cli
