// The GameController in the loop, end to end: the simulator broadcasts the scenario's states over
// loopback UDP, every robot's GameControllerReceiver hears each packet in the cycle it was sent,
// the robots answer with return packets, the record decodes with `fovea inspect gamecontroller`,
// and the robots stand, walk to their kick-off positions, play and stop as the states say.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "FieldLoader.h"
#include "GameControllerPacket.h"
#include "GameControllerPacketV12.h"
#include "GameControllerReturnPacket.h"
#include "RobotLoader.h"
#include "SimulatedWorld.h"
#include "SimulationRun.h"
#include "fovea/Config.h"
#include "fovea/testing/Harness.h"
#include "fovea/testing/Program.h"
#include "representations/behavior/KickRequest.h"
#include "representations/behavior/NavigationTarget.h"
#include "representations/modeling/GameState.h"

namespace {

fovea::PipelineConfig matchConfig() {
  fovea::ConfigSchema schema;
  schema.pathKeys = {"field", "scenario"};
  return fovea::loadConfig(FOVEA_SOURCE_DIR "/configs/match.yaml", schema);
}

constexpr const char* kScript = FOVEA_SOURCE_DIR "/tests/match/gc-states.yaml";

struct Trace {
  std::vector<double> time;
  std::vector<int> gcState;                     ///< the simulator's GameController
  std::vector<std::vector<int>> robotState;     ///< per robot, its GameState
  std::vector<std::vector<bool>> penalised;     ///< per robot
  std::vector<std::vector<fovea::Pose2>> pose;  ///< per robot, true
};

Trace play(fovea::cli::SimulationRun& run, double seconds) {
  Trace t;
  t.robotState.resize(run.robotCount());
  t.penalised.resize(run.robotCount());
  t.pose.resize(run.robotCount());
  const int cycles = static_cast<int>(std::lround(seconds / 0.033));
  for (int c = 0; c < cycles; ++c) {
    run.runCycle();
    // The world has stepped; the GameController's state is the one the robots heard this cycle.
    t.time.push_back(run.world().time());
    t.gcState.push_back(run.gameController()->state());
    for (std::size_t r = 0; r < run.robotCount(); ++r) {
      const auto& gs = run.pipeline(r).blackboard().get<GameState>();
      t.robotState[r].push_back(static_cast<int>(gs.state));
      t.penalised[r].push_back(gs.penalised);
      t.pose[r].push_back(run.world().robotPose(run.worldIndex(r)));
    }
  }
  return t;
}

std::size_t at(const Trace& t, double time) {
  std::size_t i = 0;
  while (i + 1 < t.time.size() && t.time[i] < time) ++i;
  return i;
}

double moved(const Trace& t, std::size_t r, double from, double to) {
  return (t.pose[r][at(t, to)].translation() - t.pose[r][at(t, from)].translation()).norm();
}

}  // namespace

TEST(Match, RobotsFollowTheGameControllerOverLoopbackAndTheRecordDecodes) {
  fovea::cli::SimulationRun run(matchConfig(), fovea::testing::plugins(), 1, kScript);
  ASSERT_NE(run.gameController(), nullptr);
  ASSERT_EQ(run.robotCount(), 2u);
  const Trace t = play(run, 20.5);

  // Every robot's state is the GameController's in every cycle once the first packet is out.
  for (std::size_t r = 0; r < 2; ++r) {
    for (std::size_t i = 0; i < t.time.size(); ++i)
      ASSERT_EQ(t.robotState[r][i], t.gcState[i]) << "robot " << r << " at " << t.time[i] << " s";
  }
  // Player 2 (robot 0) is penalised from 17 s to 19 s and only then; the keeper never.
  for (std::size_t i = 0; i < t.time.size(); ++i) {
    const bool penalty = t.time[i] > 17.0 + 0.04 && t.time[i] < 19.0;
    if (t.time[i] < 17.0 || t.time[i] > 19.0 + 0.04 || penalty) {
      EXPECT_EQ(t.penalised[0][i], penalty) << t.time[i];
    }
    EXPECT_FALSE(t.penalised[1][i]);
  }
  // Initial: both stand where they were put.
  EXPECT_LT(moved(t, 0, 0.0, 1.0), 1e-6);
  EXPECT_LT(moved(t, 1, 0.0, 1.0), 1e-6);
  // Ready: both walk to their kick-off positions from the field file (the opponent kicks off):
  // player 2 outside the centre circle, player 1 on the own goal-area line.
  const double circle = 0.5 * run.world().field().centreCircleDiameter;
  const Eigen::Vector2d striker(-(circle + 0.2), 0.0);
  const Eigen::Vector2d keeper(-0.5 * run.world().field().length + run.world().field().goalAreaLength, 0.0);
  EXPECT_LT((t.pose[0][at(t, 13.0)].translation() - striker).norm(), 0.3);
  EXPECT_LT((t.pose[1][at(t, 13.0)].translation() - keeper).norm(), 0.3);
  // Set: they stand (after the walk's deceleration).
  EXPECT_LT(moved(t, 0, 13.5, 15.0), 0.02);
  EXPECT_LT(moved(t, 1, 13.5, 15.0), 0.02);
  // Playing: the striker goes for the ball; penalised, it stands; finished, everyone stands.
  EXPECT_GT(moved(t, 0, 15.0, 17.0), 0.1);
  EXPECT_LT(moved(t, 0, 17.6, 19.0), 0.02);
  EXPECT_LT(moved(t, 0, 20.4, 20.5), 0.005);
  EXPECT_LT(moved(t, 1, 20.4, 20.5), 0.005);

  // The record: every GameController packet decodes with `fovea inspect gamecontroller` as the
  // state it was sent in; the robots' return packets (version 4) name both players.
  const fovea::testing::TemporaryDirectory directory("fovea-match");
  const auto record = directory / "gamecontroller";
  run.gameController()->writeRecords(record);
  const auto& records = run.gameController()->records();
  std::set<int> statesSeen;
  std::set<int> players;
  std::size_t packets = 0;
  static const char* kNames[] = {"initial", "ready", "set", "playing", "finished"};
  for (std::size_t i = 0; i < records.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "%05zu-%s.bin", i, records[i].returnPacket ? "return" : "gamecontroller");
    ASSERT_TRUE(std::filesystem::exists(record / name)) << name;
    if (records[i].returnPacket) {
      const auto r = parseGameControllerReturnPacket(records[i].bytes);
      ASSERT_TRUE(std::holds_alternative<GameControllerReturnPacket>(r)) << name;
      players.insert(std::get<GameControllerReturnPacket>(r).playerNumber);
      continue;
    }
    ++packets;
    const auto p = parseGameControllerPacket(records[i].bytes);
    ASSERT_TRUE(std::holds_alternative<GameControllerPacket>(p)) << name;
    const int state = std::get<GameControllerPacket>(p).state;
    EXPECT_EQ(state, t.gcState[at(t, records[i].time + 0.001)]) << name;
    // The program decodes the first packet of each state, as a user would.
    if (statesSeen.insert(state).second) {
      const auto result = fovea::testing::runProgram(std::string(FOVEA_EXECUTABLE) + " inspect gamecontroller " +
                                                     (record / name).string() + " --json");
      ASSERT_EQ(result.status, 0) << result.err;
      const auto json = nlohmann::json::parse(result.out);
      EXPECT_EQ(json.at("state"), kNames[state]) << result.out;
    }
  }
  EXPECT_EQ(statesSeen, (std::set<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(players, (std::set<int>{1, 2}));
  // 2 Hz (every 16th cycle of 33 ms) plus one packet per change: about 39 + 7 in 20.5 s.
  EXPECT_GE(packets, 40u);
  EXPECT_LE(packets, 50u);
}

// The same script from the older GameController (version 12): the robots follow it and answer with
// its 8-byte "alive" message.
TEST(Match, RobotsFollowTheVersion12GameControllerAndAnswerInKind) {
  fovea::Scenario scenario = fovea::loadScenario(kScript);
  scenario.gameController.version = 12;
  fovea::cli::SimulationRun run(matchConfig(), fovea::testing::plugins(), 1, scenario);
  const Trace t = play(run, 14.0);
  for (std::size_t r = 0; r < 2; ++r)
    for (std::size_t i = 0; i < t.time.size(); ++i) ASSERT_EQ(t.robotState[r][i], t.gcState[i]) << t.time[i];
  EXPECT_EQ(t.gcState.back(), 2);
  std::size_t answers = 0;
  for (const auto& r : run.gameController()->records()) {
    if (!r.returnPacket) {
      EXPECT_EQ(r.bytes.size(), GameControllerPacketV12::kSize);
      continue;
    }
    const auto parsed = parseGameControllerReturnPacketV2(r.bytes);
    ASSERT_TRUE(std::holds_alternative<GameControllerReturnPacketV2>(parsed));
    EXPECT_EQ(std::get<GameControllerReturnPacketV2>(parsed).message, GameControllerReturnPacketV2::alive);
    ++answers;
  }
  EXPECT_GE(answers, 20u);  // two robots, once a second, for 13 s
  EXPECT_LT((t.pose[1][at(t, 13.0)].translation() -
             Eigen::Vector2d(-0.5 * run.world().field().length + run.world().field().goalAreaLength, 0.0))
                .norm(),
            0.3);
}

namespace {

/// The kick scene's world without the robot file's error sources and kick noise.
std::unique_ptr<fovea::SimulatedWorld> quietKickWorld() {
  const fovea::Scenario scenario = fovea::loadScenario(FOVEA_SOURCE_DIR "/tests/match/kick.yaml");
  return std::make_unique<fovea::SimulatedWorld>(scenario, fovea::loadField(scenario.fieldFile),
                                                 std::vector<RobotDescription>{fovea::loadRobot(scenario.robotFile)},
                                                 1);
}

KickRequest kickAt(double direction, double speed) {
  KickRequest k;
  k.active = true;
  k.direction = direction;
  k.speed = speed;
  return k;
}

}  // namespace

TEST(Kick, LeavesTheFootAsRequestedAndRollsByTheFieldsDeceleration) {
  auto world = quietKickWorld();
  // Out of reach (0.4 m ahead), behind the robot, or not active: no kick.
  world->setBall({2.4, 0.1}, Eigen::Vector2d::Zero());
  EXPECT_FALSE(world->applyKick(0, kickAt(0.0, 1.0)));
  world->setBall({1.8, 0.1}, Eigen::Vector2d::Zero());
  EXPECT_FALSE(world->applyKick(0, kickAt(0.0, 1.0)));
  world->setBall({2.2, 0.1}, Eigen::Vector2d::Zero());
  EXPECT_FALSE(world->applyKick(0, KickRequest{}));
  // At the foot: the requested speed, 0.3 rad to the left of the robot's heading.
  ASSERT_TRUE(world->applyKick(0, kickAt(0.3, 0.8)));
  EXPECT_TRUE(world->ballVelocity().isApprox(0.8 * Eigen::Vector2d(std::cos(0.3), std::sin(0.3)), 1e-12));
  // One kick per kick motion.
  EXPECT_FALSE(world->applyKick(0, kickAt(0.0, 1.0)));
  // It rolls v^2 / (2 a) before it stops (0.8 m here, short of the goal line and the carpet's edge).
  const double a = world->field().ballRollingDeceleration;
  for (int i = 0; i < 200; ++i) world->step(0.033);
  const double rolled = (world->ballPosition() - Eigen::Vector2d(2.2, 0.1)).norm();
  EXPECT_NEAR(rolled, 0.8 * 0.8 / (2.0 * a), 0.02);
  EXPECT_LT(world->ballVelocity().norm(), 1e-9);
}

TEST(Goal, CountedWhenTheWholeBallCrossesTheLineBetweenThePosts) {
  auto world = quietKickWorld();
  const double line = 0.5 * world->field().length;
  // Beside the posts: no goal.
  world->setBall({line - 0.1, 1.0}, {1.0, 0.0});
  for (int i = 0; i < 30; ++i) world->step(0.033);
  EXPECT_TRUE(world->goals().empty());
  // Between the posts into the opponent goal, then into the own goal.
  world->setBall({line - 0.1, 0.2}, {1.0, 0.0});
  for (int i = 0; i < 30; ++i) world->step(0.033);
  ASSERT_EQ(world->goals().size(), 1u);
  EXPECT_TRUE(world->goals()[0].opponentGoal);
  world->setBall({-line + 0.1, -0.3}, {-1.0, 0.0});
  for (int i = 0; i < 30; ++i) world->step(0.033);
  ASSERT_EQ(world->goals().size(), 2u);
  EXPECT_FALSE(world->goals()[1].opponentGoal);
}

// The striker lined up before the goal kicks, the simulator counts the goal, the GameController
// goes to ready with the opponent's kick-off and the new score, then to set with the ball on the
// centre mark, then to playing, and the robot hears all of it.
TEST(Match, AKickScoresAndTheRefereeRestartsTheGame) {
  fovea::cli::SimulationRun run(matchConfig(), fovea::testing::plugins(), 1,
                                FOVEA_SOURCE_DIR "/tests/match/kick-approach.yaml");
  double goalAt = -1.0, setAt = -1.0, playingAgainAt = -1.0;
  for (int c = 0; c < 400 && playingAgainAt < 0.0; ++c) {
    run.runCycle();
    const double now = run.world().time();
    const int state = run.gameController()->state();
    if (goalAt < 0.0 && !run.world().goals().empty()) {
      goalAt = now;
      EXPECT_EQ(state, 1);  // ready at once
      EXPECT_EQ(run.gameController()->ownScore(), 1);
    }
    if (goalAt >= 0.0 && setAt < 0.0 && state == 2) {
      setAt = now;
      EXPECT_TRUE(run.world().ballPosition().isZero(1e-9));  // placed on the centre mark
    }
    if (setAt >= 0.0 && state == 3) playingAgainAt = now;
  }
  ASSERT_GT(goalAt, 0.0) << "no goal; kicks " << run.world().kicks();
  EXPECT_LT(goalAt, 6.0);
  EXPECT_GE(run.world().kicks(), 1u);
  ASSERT_GT(setAt, 0.0);
  // The referee acts at the first cycle after its time: within one cycle.
  EXPECT_NEAR(setAt - goalAt, 4.0, 0.07);
  ASSERT_GT(playingAgainAt, 0.0);
  EXPECT_NEAR(playingAgainAt - setAt, 1.0, 0.07);
  const GameState& heard = run.pipeline(0).blackboard().get<GameState>();
  EXPECT_EQ(heard.ownScore, 1);
  EXPECT_EQ(heard.state, GameState::State::playing);
  EXPECT_FALSE(heard.ownTeamKicking);  // the team that conceded kicks off
}
