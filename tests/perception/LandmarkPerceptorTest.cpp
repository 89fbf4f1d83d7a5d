// LandmarkPerceptor on rendered images: goal posts and poles against the field's landmarks.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "VisionMeasures.h"

namespace {

TEST(LandmarkPerceptor, LandmarkPolesIdentifiedByBandOrder) {
  for (const auto& [theta, expected, fieldY] :
       {std::tuple{1.5708, std::vector<std::string>{"yellow", "blue", "yellow"}, 2.4},
        std::tuple{-1.5708, std::vector<std::string>{"blue", "yellow", "blue"}, -2.4}}) {
    VisionRig::Setup setup;
    setup.robot = fovea::Pose2(0.0, 0.0, theta);
    VisionRig rig(setup);
    rig.setHead(0.0, tiltToLookAt(2.4));
    rig.frame();
    const auto& poles = rig.landmarks().poles;
    ASSERT_EQ(poles.size(), 1u);
    EXPECT_EQ(poles[0].bands, expected);
    const Eigen::Vector2d truth = rig.toRobot({0.0, fieldY});
    EXPECT_LT((poles[0].observation.position - truth).norm(), 0.15);
    EXPECT_NEAR(poles[0].observation.bearing, std::atan2(truth.y(), truth.x()), 0.03);
    EXPECT_TRUE(poles[0].observation.footVisible);
  }
}

// Every column through a pole meets it: coarse ones at the bottom band, finer ones (starting
// higher in the image) at a band above, hiding the foot. That is still one pole, with its full
// band order and the foot that is visible.
TEST(LandmarkPerceptor, OnePolePerPoleWhateverBandEachScanlineMet) {
  for (const double dist : {0.8, 1.2, 1.8, 2.5}) {
    for (const double tiltOffset : {0.0, 0.2}) {
      VisionRig::Setup setup;
      setup.robot = fovea::Pose2(0.3, 2.4 - dist, 1.5708);
      VisionRig rig(setup);
      rig.setHead(0.05, tiltToLookAt(dist) + tiltOffset);
      rig.frame();
      const auto& poles = rig.landmarks().poles;
      ASSERT_EQ(poles.size(), 1u) << dist << " " << tiltOffset;
      // Looking down, the top band can leave the image: the bands seen are the bottom ones.
      const std::vector<std::string> all{"yellow", "blue", "yellow"};
      const auto& bands = poles[0].bands;
      ASSERT_GE(bands.size(), tiltOffset == 0.0 ? 3u : 2u) << dist << " " << tiltOffset;
      EXPECT_TRUE(std::equal(bands.begin(), bands.end(), all.begin())) << dist << " " << tiltOffset;
      EXPECT_TRUE(poles[0].observation.footVisible) << dist << " " << tiltOffset;
      const Eigen::Vector2d truth = rig.toRobot({0.0, 2.4});
      EXPECT_LT((poles[0].observation.position - truth).norm(), 0.1 + 0.05 * dist) << dist << " " << tiltOffset;
    }
  }
}

// Two poles in one image (the modern robot's 80 deg field of view, from behind the own goal
// line's end of the field) are two percepts, left to right, each with its own band order.
TEST(LandmarkPerceptor, TwoPolesGiveTwoPercepts) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(-3.5, 0.0, 0.0);
  setup.robotFile = "robots/modern-kidsize.yaml";
  VisionRig rig(setup);
  rig.setHead(0.0, std::atan2(0.74, 4.2));
  rig.frame();
  const auto& poles = rig.landmarks().poles;
  ASSERT_EQ(poles.size(), 2u);
  EXPECT_EQ(poles[0].bands, (std::vector<std::string>{"yellow", "blue", "yellow"}));
  EXPECT_EQ(poles[1].bands, (std::vector<std::string>{"blue", "yellow", "blue"}));
  EXPECT_LT((poles[0].observation.position - rig.toRobot({0.0, 2.4})).norm(), 0.4);
  EXPECT_LT((poles[1].observation.position - rig.toRobot({0.0, -2.4})).norm(), 0.4);
}

TEST(LandmarkPerceptor, GoalPostsWithColourAndSide) {
  VisionRig::Setup setup;
  setup.robot = fovea::Pose2(1.0, 0.0, 0.0);
  VisionRig rig(setup);
  rig.setHead(0.0, tiltToLookAt(2.0));
  rig.frame();
  const auto& posts = rig.landmarks().goalPosts;
  ASSERT_EQ(posts.size(), 2u);
  const FieldGoal& goal = rig.world().field().goals[1];
  for (const auto& p : posts) {
    EXPECT_EQ(p.colour, "yellow");
    ASSERT_NE(p.side, GoalPostPercept::Side::unknown);
    const Eigen::Vector2d truth = rig.toRobot(p.side == GoalPostPercept::Side::left ? goal.leftPost : goal.rightPost);
    EXPECT_LT((p.observation.position - truth).norm(), 0.25);
  }
  EXPECT_EQ(posts[0].side, GoalPostPercept::Side::left);
}

// Facing either goal, straight and obliquely, near and far: every post that gets a side gets the
// right one (checked against the post it actually is), and posts seen together get one each.
TEST(LandmarkPerceptor, GoalPostSidesFacingBothGoalsAndObliquely) {
  int posts = 0, withSide = 0;
  for (const bool yellow : {true, false}) {
    const double goalX = yellow ? 3.0 : -3.0;
    for (const double dist : {1.5, 2.5, 4.0}) {
      for (const double y : {-1.2, 0.0, 1.2}) {
        for (const double look : {-0.35, 0.0, 0.35}) {
          VisionRig::Setup setup;
          const double x = yellow ? goalX - dist : goalX + dist;
          const double towards = std::atan2(-y, goalX - x);
          setup.robot = fovea::Pose2(x, y, towards + look);
          VisionRig rig(setup);
          rig.setHead(-look, tiltToLookAt(dist) - 0.1);
          rig.frame();
          const FieldGoal& goal = rig.world().field().goals[yellow ? 1 : 0];
          ASSERT_EQ(goal.colour, yellow ? "yellow" : "blue");
          for (const auto& p : rig.landmarks().goalPosts) {
            ASSERT_EQ(p.colour, goal.colour);
            ++posts;
            // Which post it is, by bearing (reliable also when the foot is hidden).
            const Eigen::Vector2d left = rig.toRobot(goal.leftPost);
            const Eigen::Vector2d right = rig.toRobot(goal.rightPost);
            const double toLeft = std::abs(p.observation.bearing - std::atan2(left.y(), left.x()));
            const double toRight = std::abs(p.observation.bearing - std::atan2(right.y(), right.x()));
            const bool isLeft = toLeft < toRight;
            ASSERT_LT(std::min(toLeft, toRight), 0.03) << x << " " << y << " " << look;
            if (p.side == GoalPostPercept::Side::unknown) continue;
            ++withSide;
            EXPECT_EQ(p.side, isLeft ? GoalPostPercept::Side::left : GoalPostPercept::Side::right)
                << (yellow ? "yellow" : "blue") << " from " << x << " " << y << " look " << look;
          }
          if (rig.landmarks().goalPosts.size() == 2) {
            EXPECT_NE(rig.landmarks().goalPosts[0].side, GoalPostPercept::Side::unknown)
                << x << " " << y << " " << look;
          }
        }
      }
    }
  }
  EXPECT_GT(posts, 60);
  EXPECT_GT(withSide, 0.8 * posts);
}

// The 2024 field's goals are white, the colour of the lines, which are free on the scanlines: a
// post is the white that rises above the ground up to the horizon.
TEST(LandmarkPerceptor, WhiteGoalPostsOnThe2024Field) {
  for (const auto& [x, y, theta] : {std::array{2.0, 0.0, 0.0}, std::array{2.0, -0.4, 0.0}, std::array{2.5, 1.2, -0.35},
                                    std::array{-2.5, 0.0, 3.14159}}) {
    VisionRig::Setup setup;
    setup.robot = fovea::Pose2(x, y, theta);
    setup.robotFile = "robots/modern-kidsize.yaml";
    setup.fieldFile = "configs/fields/kidsize-2024.yaml";
    VisionRig rig(setup);
    const FieldGoal& goal = rig.world().field().goals[x > 0.0 ? 1 : 0];
    const Eigen::Vector2d centre = 0.5 * (rig.toRobot(goal.leftPost) + rig.toRobot(goal.rightPost));
    rig.setHead(std::atan2(centre.y(), centre.x()), std::atan2(0.74, centre.norm()) - 0.15);
    rig.frame();
    const auto& posts = rig.landmarks().goalPosts;
    ASSERT_EQ(posts.size(), 2u) << x << " " << y;
    EXPECT_EQ(posts[0].side, GoalPostPercept::Side::left) << x << " " << y;
    EXPECT_EQ(posts[1].side, GoalPostPercept::Side::right) << x << " " << y;
    for (const auto& p : posts) {
      EXPECT_EQ(p.colour, "white");
      EXPECT_TRUE(p.observation.footVisible);
      const Eigen::Vector2d truth = rig.toRobot(p.side == GoalPostPercept::Side::left ? goal.leftPost : goal.rightPost);
      EXPECT_LT((p.observation.position - truth).norm(), 0.1 + 0.05 * truth.norm()) << x << " " << y;
    }
    EXPECT_TRUE(rig.landmarks().poles.empty());
  }
}

// Lines, the centre circle and the penalty marks are white too, but lie on the ground.
TEST(LandmarkPerceptor, NoWhitePostsFromFieldLines) {
  for (const auto& [x, y, theta, tilt] : {std::array{-1.0, -2.0, 1.5708, 0.5}, std::array{0.0, 0.0, 1.5708, 0.3},
                                          std::array{0.0, -3.2, 1.5708, 0.3}, std::array{0.0, -1.0, 0.0, 0.8}}) {
    VisionRig::Setup setup;
    setup.robot = fovea::Pose2(x, y, theta);
    setup.robotFile = "robots/modern-kidsize.yaml";
    setup.fieldFile = "configs/fields/kidsize-2024.yaml";
    VisionRig rig(setup);
    rig.setHead(0.0, tilt);
    rig.frame();
    EXPECT_TRUE(rig.landmarks().goalPosts.empty()) << x << " " << y << " " << theta;
  }
}

// Looking down at the ball at its feet the camera sees carpet up to the image top: a line that
// leaves the image there (the centre circle) reaches the top as a post would, but not above the
// field boundary, which lies at the top. The first and last views gave a post before. Not yet:
// from (0.6, -1.3) facing 1.2 rad at tilt 0.9 the circle touching the image's top-left corner
// still gives one (the boundary there lies below the line's top).
TEST(LandmarkPerceptor, NoWhitePostWhereALineLeavesTheImageTop) {
  for (const auto& [x, y, theta, pan, tilt] :
       {std::array{0.3, -1.4, 0.9, 0.0, 1.0}, std::array{0.3, -1.4, 0.6, 0.0, 0.9},
        std::array{1.0, -1.0, 1.9, 0.0, 0.9}, std::array{-0.2, -1.5, 0.3, 0.0, 0.8},
        std::array{1.2, -0.9, 2.4, 0.0, 1.0}}) {
    VisionRig::Setup setup;
    setup.robot = fovea::Pose2(x, y, theta);
    setup.robotFile = "robots/modern-kidsize.yaml";
    setup.fieldFile = "configs/fields/kidsize-2024.yaml";
    VisionRig rig(setup);
    rig.setHead(pan, tilt);
    rig.frame();
    EXPECT_TRUE(rig.landmarks().goalPosts.empty()) << x << " " << y << " " << theta << " " << tilt;
  }
}

// In the sports hall (fovea-vision-report --posts, hall seeds 2 and 3) the wall or a white door
// just above the carpet's far edge, a few px of floor between it and the carpet, was taken for a
// post with its foot hidden, and its width (95-151 px) put it 0.3-0.5 m away on the carpet. A post
// that near would hide the carpet seen right below it.
TEST(LandmarkPerceptor, NoWhitePostOnTheHallsWallAboveTheCarpetsEdge) {
  for (const auto& [x, y, theta, pan, tilt, seed] : {std::array{-0.5948, -1.8166, -0.8382, 0.4325, 0.3871, 2004.0},
                                                     std::array{-0.5715, -0.5508, -0.5050, -0.0594, 0.1739, 2067.0},
                                                     std::array{-1.6025, -0.6589, -1.0014, 0.3944, 0.2580, 3046.0}}) {
    VisionRig::Setup setup = hall2024Setup(fovea::Pose2(x, y, theta));
    setup.seed = static_cast<std::uint64_t>(seed);
    VisionRig rig(setup);
    rig.setHead(pan, tilt);
    rig.frame();
    for (const auto& p : rig.landmarks().goalPosts) {
      const Eigen::Vector2d at = rig.world().robotPose(0) * p.observation.position;
      double off = 1e9;
      for (const auto& g : rig.world().field().goals)
        off = std::min({off, (at - g.leftPost).norm(), (at - g.rightPost).norm()});
      EXPECT_LT(off, 0.3 + 0.15 * p.observation.distance) << x << " " << y << " at " << at.transpose();
    }
  }
}

// The ball lying just in front of a white post in the hall hides the post's foot, and in the
// shade only 2 of the post's 9 px are white: from its width the post stood 19 m away, beyond the
// hall's wall. Its foot cannot lie above its lowest pixel seen, so it is no farther than that
// pixel's ground point, on its goal line.
TEST(LandmarkPerceptor, WhitePostBehindTheBallStaysOnItsGoalLine) {
  VisionRig::Setup setup = hall2024Setup(fovea::Pose2(-0.5037, -0.1988, -2.6978));
  setup.ball = {-3.6041, -1.0607};
  setup.seed = 2003;
  VisionRig rig(setup);
  rig.setHead(-0.1822, 0.1889);
  rig.frame();
  // The post at (-4.5, -1.3): the own goal's, on the negative y side.
  const FieldGoal& goal = rig.world().field().goals[0];
  ASSERT_LT(goal.leftPost.x(), 0.0);
  const Eigen::Vector2d hidden = goal.leftPost.y() < goal.rightPost.y() ? goal.leftPost : goal.rightPost;
  const auto& posts = rig.landmarks().goalPosts;
  ASSERT_FALSE(posts.empty());
  bool found = false;
  for (const auto& p : posts) {
    const Eigen::Vector2d at = rig.world().robotPose(0) * p.observation.position;
    EXPECT_LT(std::abs(at.x()), rig.world().field().carpetHalfLength()) << at.transpose();
    found = found || (at - hidden).norm() < 0.3 + 0.15 * p.observation.distance;
  }
  EXPECT_TRUE(found);
}

}  // namespace
