#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "MatchFigure.h"

namespace {

using namespace fovea::cli;

// A hand-written match.csv: ten samples a second apart (the plot spans 0..10 s), the goalie loses
// its role in the last second, the two field players swap striker and defender at 4 s.
const std::vector<std::string> kMatch = {
    "time,state,goals,goalsAgainst,keeper,self,supporter",
    "0,initial,0,0,goalie,striker,striker",
    "1,ready,0,0,goalie,striker,striker",
    "2,ready,0,0,goalie,striker,defender",
    "3,set,0,0,goalie,striker,defender",
    "4,playing,0,0,goalie,defender,striker",
    "5,playing,0,0,goalie,defender,striker",
    "6,playing,1,0,goalie,defender,striker",
    "7,playing,1,0,goalie,defender,striker",
    "8,playing,1,0,goalie,defender,striker",
    "9,playing,1,0,-,defender,striker",
};

// Pixel of the middle of sample `second` in robot `robot`'s band, in the written image: 86 px a
// second (860 px for 10 s), the title bar above the plot.
cv::Point bandMiddle(int robot, int second) {
  return {kRolesLeft + 86 * second + 43, kRolesTitle + kRolesTop + robot * kRolesRowHeight + kRolesRowHeight / 2};
}
// The same sample in the margin above the band, where the game state's shade shows.
cv::Point shadeAbove(int robot, int second) {
  return {kRolesLeft + 86 * second + 43, kRolesTitle + kRolesTop + robot * kRolesRowHeight + kRolesBandMargin / 2};
}

cv::Vec3b colour(const cv::Scalar& s) {
  return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}

TEST(RolesFigure, WritesOneRowPerRobotInItsRolesColourOverTheGameState) {
  const MatchTimeline timeline = parseMatchTimeline(kMatch);
  ASSERT_EQ(timeline.robots, (std::vector<std::string>{"keeper", "self", "supporter"}));
  ASSERT_EQ(timeline.samples.size(), 10u);
  const auto file = std::filesystem::temp_directory_path() / "fovea_roles_test" / "figures" / "roles.png";
  std::filesystem::create_directories(file.parent_path());
  std::filesystem::remove(file);
  ASSERT_TRUE(cv::imwrite(file.string(), rolesFigure(timeline, "roles")));
  ASSERT_TRUE(std::filesystem::exists(file));
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  // Three rows, the axis, the title bar and one row of legend (22 px + 6).
  EXPECT_EQ(image.cols, kRolesLeft + kRolesPlotWidth + kRolesRight);
  EXPECT_EQ(image.rows, kRolesTitle + kRolesTop + 3 * kRolesRowHeight + kRolesAxis + 28);

  auto at = [&](const cv::Point& p) { return image.at<cv::Vec3b>(p.y, p.x); };
  for (int s = 0; s < 9; ++s) EXPECT_EQ(at(bandMiddle(0, s)), colour(roleColour("goalie"))) << "second " << s;
  EXPECT_EQ(at(bandMiddle(0, 9)), colour(roleColour("none")));
  EXPECT_EQ(at(bandMiddle(1, 3)), colour(roleColour("striker")));
  EXPECT_EQ(at(bandMiddle(1, 4)), colour(roleColour("defender")));
  EXPECT_EQ(at(bandMiddle(2, 1)), colour(roleColour("striker")));
  EXPECT_EQ(at(bandMiddle(2, 2)), colour(roleColour("defender")));
  EXPECT_EQ(at(bandMiddle(2, 4)), colour(roleColour("striker")));
  // The game state behind the rows.
  EXPECT_EQ(at(shadeAbove(0, 0)), colour(gameStateShade("initial")));
  EXPECT_EQ(at(shadeAbove(1, 2)), colour(gameStateShade("ready")));
  EXPECT_EQ(at(shadeAbove(2, 3)), colour(gameStateShade("set")));
  EXPECT_EQ(at(shadeAbove(1, 7)), colour(gameStateShade("playing")));
  // Every role and state is told apart by colour.
  const std::vector<std::string> roles = {"striker", "supporter", "defender", "goalie", "none"};
  for (std::size_t i = 0; i < roles.size(); ++i)
    for (std::size_t j = i + 1; j < roles.size(); ++j) EXPECT_NE(roleColour(roles[i]), roleColour(roles[j]));
  std::filesystem::remove_all(file.parent_path().parent_path());
}

TEST(RolesFigure, LongerMatchesKeepTheWidth) {
  std::vector<std::string> lines = {"time,state,goals,goalsAgainst,a"};
  for (int s = 0; s < 180; ++s) lines.push_back(std::to_string(s) + ",playing,0,0," + (s < 90 ? "striker" : "goalie"));
  const cv::Mat image = rolesFigure(parseMatchTimeline(lines), "three minutes");
  EXPECT_EQ(image.cols, kRolesLeft + kRolesPlotWidth + kRolesRight);
  const int y = kRolesTitle + kRolesTop + kRolesRowHeight / 2;
  EXPECT_EQ(image.at<cv::Vec3b>(y, kRolesLeft + kRolesPlotWidth / 4), colour(roleColour("striker")));
  EXPECT_EQ(image.at<cv::Vec3b>(y, kRolesLeft + 3 * kRolesPlotWidth / 4), colour(roleColour("goalie")));
}

std::string errorOf(const std::vector<std::string>& lines) {
  try {
    parseMatchTimeline(lines);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(MatchTimeline, RejectsMalformedFilesNamingTheLine) {
  EXPECT_EQ(errorOf({"time,state,a"}),
            "match.csv line 1: expected the header time,state,goals,goalsAgainst,ROBOT..., got 'time,state,a'");
  EXPECT_EQ(errorOf({kMatch[0], kMatch[1], "1,ready,0,0,goalie"}), "match.csv line 3: expected 7 fields, got 5");
  EXPECT_EQ(errorOf({kMatch[0], "x,ready,0,0,a,b,c"}), "match.csv line 2: time 'x' is not a number");
  EXPECT_EQ(errorOf({kMatch[0], kMatch[2], kMatch[1]}), "match.csv line 3: time 0 does not increase");
  EXPECT_THROW(rolesFigure(parseMatchTimeline({kMatch[0]}), "empty"), std::invalid_argument);
}

}  // namespace
