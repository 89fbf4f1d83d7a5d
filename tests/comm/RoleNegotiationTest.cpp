// RoleProvider's `mode: team`: the time to the ball it estimates, the role it agrees on from the
// teammates' times (hysteresis, ties, penalties, no ball, the goalie), and two robots agreeing over
// loopback UDP through TeamCommunication's extension field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "SimulationRun.h"
#include "fovea/Config.h"
#include "fovea/testing/Harness.h"
#include "representations/behavior/Path.h"
#include "representations/behavior/RobotRole.h"
#include "representations/behavior/TimeToBall.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/platform/FrameInfo.h"

namespace {

using fovea::testing::ModuleHarness;
using fovea::testing::PipelineHarness;
using fovea::testing::Platform;
using Role = RobotRole::Role;

Platform inputs() {
  return Platform()
      .clock(&FrameInfo::time)
      .provide<RobotPose>()
      .provide<BallModel>()
      .provide<TeammateData>()
      .provide<GameState>()
      .provide<Path>();
}

void place(PipelineHarness& h, double x, double y, double theta, const Eigen::Vector2d& ball) {
  RobotPose& pose = h.get<RobotPose>();
  pose.x = x;
  pose.y = y;
  pose.theta = theta;
  pose.valid = true;
  BallModel& b = h.get<BallModel>();
  b.position = ball;
  b.covariance = Eigen::Vector4d(0.0001, 0.0001, 1.0, 1.0).asDiagonal();  // 1-sigma 0.01 m
  b.valid = true;
}

void hear(PipelineHarness& h, int player, double time, TeammateData::State state = TeammateData::State::unpenalised) {
  TeammateData& data = h.get<TeammateData>();
  data.ownPlayerNumber = 2;
  data.teammates.clear();
  TeammateData::Teammate mate;
  mate.playerNumber = player;
  mate.state = state;
  mate.timeToBall = time;
  data.teammates.push_back(mate);
}

ModuleHarness teamRoles(const std::string& initialRole = "striker") {
  return ModuleHarness("RoleProvider", {{"mode", YAML::Node("team")}, {"initialRole", YAML::Node(initialRole)}},
                       inputs());
}

}  // namespace

TEST(RoleNegotiation, TimeToBallIsTheWalkPlusTheTurnPlusTheBallsSpread) {
  ModuleHarness h("RoleProvider", {}, inputs());  // mode fixed estimates the time as well
  // 1 m straight ahead, default walk 0.2 m/s and 0.8 rad/s: (1 + 0.01) / 0.2 = 5.05 s.
  place(h, 0.0, 0.0, 0.0, {1.0, 0.0});
  h.cycle(0.0);
  ASSERT_TRUE(h.get<TimeToBall>().valid);
  EXPECT_NEAR(h.get<TimeToBall>().seconds, 5.05, 1e-9);
  // Facing away: plus pi / 0.8 s of turning.
  place(h, 0.0, 0.0, M_PI, {1.0, 0.0});
  h.cycle(0.1);
  EXPECT_NEAR(h.get<TimeToBall>().seconds, 5.05 + M_PI / 0.8, 1e-9);
  // A planned path that ends at the ball counts with its length (the detour), one that ends
  // elsewhere does not.
  Path& path = h.get<Path>();
  path.valid = true;
  path.waypoints = {{0.0, 0.0}, {0.5, 0.5}, {1.0, 0.0}};
  path.length = 2.0 * std::sqrt(0.5);
  path.target = fovea::Pose2(0.8, 0.0, 0.0);
  place(h, 0.0, 0.0, 0.0, {1.0, 0.0});
  h.cycle(0.2);
  EXPECT_NEAR(h.get<TimeToBall>().seconds, (path.length + 0.01) / 0.2, 1e-9);
  path.target = fovea::Pose2(-2.0, 0.0, 0.0);
  h.cycle(0.3);
  EXPECT_NEAR(h.get<TimeToBall>().seconds, 5.05, 1e-9);
  // No valid ball, no estimate.
  h.get<BallModel>().valid = false;
  h.cycle(0.4);
  EXPECT_FALSE(h.get<TimeToBall>().valid);
}

TEST(RoleNegotiation, TheClosestStrikesAndTheStrikersBonusStopsFlicker) {
  ModuleHarness h = teamRoles();
  place(h, 0.0, 0.0, 0.0, {1.0, 0.0});  // 5.05 s
  hear(h, 3, 8.0);
  h.cycle(0.0);
  EXPECT_EQ(h.get<RobotRole>().role, Role::striker);
  EXPECT_NEAR(h.get<TimeToBall>().negotiated, 4.05, 1e-9);  // the striker's 1 s bonus
  // A teammate a little closer than 5.05 s but not by the bonus: the striker keeps the role.
  hear(h, 3, 4.5);
  h.cycle(0.1);
  EXPECT_EQ(h.get<RobotRole>().role, Role::striker);
  // Closer by more than the bonus: it takes over, and the bonus goes with the role.
  hear(h, 3, 3.9);
  h.cycle(0.2);
  EXPECT_EQ(h.get<RobotRole>().role, Role::defender);
  EXPECT_DOUBLE_EQ(h.get<RobotRole>().since, 0.2);
  h.cycle(0.3);
  EXPECT_NEAR(h.get<TimeToBall>().negotiated, 5.05, 1e-9);
  // The new striker's time back at 4.5 s (with its bonus): no swap back.
  hear(h, 3, 4.5);
  h.cycle(0.4);
  EXPECT_EQ(h.get<RobotRole>().role, Role::defender);
  // A penalised teammate is out of the running.
  hear(h, 3, 0.5, TeammateData::State::penalised);
  h.cycle(0.5);
  EXPECT_EQ(h.get<RobotRole>().role, Role::striker);
}

TEST(RoleNegotiation, TiesNoBallPenaltiesAndTheGoalie) {
  ModuleHarness h = teamRoles("defender");
  place(h, 0.0, 0.0, 0.0, {1.0, 0.0});  // 5.05 s, no bonus as a defender
  hear(h, 1, 5.05);                     // the same time from a lower player number
  h.cycle(0.0);
  EXPECT_EQ(h.get<RobotRole>().role, Role::defender);
  hear(h, 3, 5.05);  // the same time from a higher one
  h.cycle(0.1);
  EXPECT_EQ(h.get<RobotRole>().role, Role::striker);
  // Without a ball of its own it yields to any teammate with a time ...
  h.get<BallModel>().valid = false;
  hear(h, 3, 20.0);
  h.cycle(0.2);
  EXPECT_EQ(h.get<RobotRole>().role, Role::defender);
  // ... and strikes (searches) when nobody has one.
  hear(h, 3, -1.0);
  h.cycle(0.3);
  EXPECT_EQ(h.get<RobotRole>().role, Role::striker);
  // Penalised by the GameController: no time, no striking.
  h.get<BallModel>().valid = true;
  h.get<GameState>().penalised = true;
  hear(h, 3, 20.0);
  h.cycle(0.4);
  EXPECT_EQ(h.get<RobotRole>().role, Role::defender);
  EXPECT_FALSE(h.get<TimeToBall>().valid);

  ModuleHarness goalie = teamRoles("goalie");
  place(goalie, 0.0, 0.0, 0.0, {0.2, 0.0});
  hear(goalie, 3, 20.0);
  goalie.cycle(0.0);
  EXPECT_EQ(goalie.get<RobotRole>().role, Role::goalie);
  EXPECT_FALSE(goalie.get<TimeToBall>().valid);

  EXPECT_EQ(fovea::testing::configError([] {
              ModuleHarness("RoleProvider", {{"mode", YAML::Node("vote")}});
            }),
            "test: module 'RoleProvider': mode: unknown mode 'vote' (expected fixed or team)");
}

namespace {

// A robot with team communication and team roles; the test plays localization and ball filter.
PipelineHarness robot(int player, int port) {
  const std::string yaml =
      "cycleTime: 0.033\n"
      "providers: {TeammateData: TeamCommunication, RobotRole: RoleProvider}\n"
      "parameters:\n"
      "  TeamCommunication: {playerNumber: " +
      std::to_string(player) + ", teamNumber: 7, port: " + std::to_string(port) +
      ", bindAddress: 127.255.255.255, destinationAddress: 127.255.255.255, sendInterval: 0.1}\n"
      "  RoleProvider: {mode: team}\n";
  return PipelineHarness::fromYaml(yaml, Platform().clock(&FrameInfo::time).provide<RobotPose>().provide<BallModel>());
}

}  // namespace

TEST(RoleNegotiation, TwoRobotsAgreeOverTeamCommunication) {
  const int port = 30000 + static_cast<int>(::getpid() % 4000) * 5;
  PipelineHarness one = robot(1, port);
  PipelineHarness two = robot(2, port);
  const Eigen::Vector2d ball(1.0, 0.0);
  place(one, 0.0, 0.0, 0.0, ball);   // 5.05 s
  place(two, -2.0, 0.0, 0.0, ball);  // 15.05 s
  // Both start as strikers (the default initial role) and hear each other within a few cycles.
  bool agreed = false;
  double t = 0.0;
  for (int i = 0; i < 100 && !agreed; ++i, t += 0.033) {
    one.cycle(t);
    two.cycle(t);
    ::usleep(1000);  // loopback delivery is fast but not synchronous
    agreed = one.get<RobotRole>().role == Role::striker && two.get<RobotRole>().role == Role::defender;
  }
  ASSERT_TRUE(agreed) << "one: " << roleName(one.get<RobotRole>().role)
                      << ", two: " << roleName(two.get<RobotRole>().role);
  EXPECT_NEAR(two.get<TeammateData>().teammates.at(0).timeToBall, 4.05, 1e-5);  // one's, with the bonus

  // Robot two walks up to the ball: it takes over and robot one yields.
  place(two, 0.9, 0.0, 0.0, ball);  // 0.55 s
  agreed = false;
  for (int i = 0; i < 100 && !agreed; ++i, t += 0.033) {
    one.cycle(t);
    two.cycle(t);
    ::usleep(1000);
    agreed = one.get<RobotRole>().role == Role::defender && two.get<RobotRole>().role == Role::striker;
  }
  EXPECT_TRUE(agreed) << "one: " << roleName(one.get<RobotRole>().role)
                      << ", two: " << roleName(two.get<RobotRole>().role);
}

// The team striker pipeline on the Fig. 2 scene: the keeper stays goalie, and of the two field
// players exactly one strikes once they hear each other, without the roles flickering. 300 cycles
// (10 s); FOVEA_TEAM_ROLES_CYCLES=1800 runs the scene's whole minute.
TEST(TeamRoles, OnTheFig2SceneOneFieldPlayerStrikesWithoutFlicker) {
  fovea::ConfigSchema schema;
  schema.pathKeys = {"field", "scenario"};
  const auto config = fovea::loadConfig(FOVEA_SOURCE_DIR "/configs/team-striker.yaml", schema);
  fovea::cli::SimulationRun run(config, fovea::testing::plugins(), 1, FOVEA_SOURCE_DIR "/configs/scenarios/fig2.yaml");
  ASSERT_EQ(run.robotCount(), 3u);
  std::vector<Role> last(3, Role::striker);
  std::vector<int> changes(3, 0);
  int cycles = 0, oneStriker = 0;
  const int total = std::getenv("FOVEA_TEAM_ROLES_CYCLES") ? std::atoi(std::getenv("FOVEA_TEAM_ROLES_CYCLES")) : 300;
  for (int cycle = 0; cycle < total; ++cycle) {
    run.runCycle();
    int strikers = 0;
    for (std::size_t r = 0; r < 3; ++r) {
      const Role role = run.pipeline(r).blackboard().get<RobotRole>().role;
      if (cycle > 0 && role != last[r]) ++changes[r];
      last[r] = role;
      strikers += role == Role::striker;
    }
    if (cycle * 0.033 < 2.0) continue;  // until the first messages have gone round
    ++cycles;
    oneStriker += strikers == 1;
    for (std::size_t r = 0; r < 3; ++r)
      if (run.robotName(r) == "keeper") {
        EXPECT_EQ(last[r], Role::goalie);
      }
  }
  std::cout << "one striker in " << oneStriker << " of " << cycles << " cycles; role changes " << changes[0] << " "
            << changes[1] << " " << changes[2] << "\n";
  EXPECT_GE(oneStriker, cycles * 95 / 100);
  for (int c : changes) EXPECT_LE(c, 2);
}
