// MatchBehavior on its own: where the defender stands, with and without a ball.
#include <gtest/gtest.h>

#include <cmath>

#include "FieldLoader.h"
#include "fovea/testing/Harness.h"
#include "representations/behavior/KickRequest.h"
#include "representations/behavior/NavigationTarget.h"
#include "representations/behavior/RobotRole.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"

namespace {

using fovea::testing::ModuleHarness;
using fovea::testing::Platform;

ModuleHarness defender() {
  ModuleHarness h("MatchBehavior", {},
                  Platform()
                      .clock(&FrameInfo::time)
                      .provide<BallModel>()
                      .provide<FieldDimensions>()
                      .provide<RobotRole>()
                      .provide<RobotPose>()
                      .provide<GameState>());
  h.get<FieldDimensions>() = fovea::loadField(FOVEA_SOURCE_DIR "/configs/fields/kidsize-2011.yaml");
  h.get<RobotRole>().role = RobotRole::Role::defender;
  GameState& game = h.get<GameState>();
  game.connected = true;
  game.state = GameState::State::playing;
  game.playerNumber = 2;
  // Where the own kick-off left it: `standoff` behind the centre mark, the striker's line-up pose.
  RobotPose& pose = h.get<RobotPose>();
  pose.x = -0.25;
  pose.valid = true;
  return h;
}

}  // namespace

TEST(MatchBehavior, ADefenderWithoutABallLeavesTheLineUpBehindTheCentreMark) {
  ModuleHarness h = defender();
  h.get<BallModel>() = BallModel{};  // never seen: a ball at its feet is below the camera
  h.cycle(0.0);
  const NavigationTarget& target = h.get<NavigationTarget>();
  ASSERT_TRUE(target.active);
  // Half-way from the own goal's centre (-3, 0) to the centre mark, 0.6 m beside that line.
  EXPECT_NEAR(target.pose.translation().x(), -1.5, 1e-9);
  EXPECT_NEAR(std::abs(target.pose.translation().y()), 0.6, 1e-9);
  EXPECT_FALSE(h.get<KickRequest>().active);
}

TEST(MatchBehavior, ADefenderWithABallHoldsItsPlaceBetweenTheBallAndTheOwnGoal) {
  ModuleHarness h = defender();
  BallModel& ball = h.get<BallModel>();
  ball.everSeen = true;
  ball.valid = true;
  ball.position = {1.0, 0.0};
  h.cycle(0.0);
  const NavigationTarget& target = h.get<NavigationTarget>();
  ASSERT_TRUE(target.active);
  EXPECT_NEAR(target.pose.translation().x(), -1.0, 1e-9);  // half of the 4 m from (-3, 0) to the ball
  EXPECT_NEAR(std::abs(target.pose.translation().y()), 0.6, 1e-9);
}
