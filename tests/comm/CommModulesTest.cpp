#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <sstream>
#include <thread>

#include "GameControllerPacket.h"
#include "GameControllerPacketV12.h"
#include "GameControllerReturnPacket.h"
#include "TeamMessage.h"
#include "fovea/testing/Harness.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "robocup_humanoid.pb.h"

namespace {

// Ports derived from the process id, so that concurrent test processes do not hear each other.
int basePort() { return 20000 + static_cast<int>(::getpid() % 4000) * 10; }

const char* kLoopbackBroadcast = "127.255.255.255";

// One robot: a pipeline with a single module, fed by a platform that writes FrameInfo and,
// standing in for the localization, RobotPose and BallModel (which the modules only use).
class Robot : public fovea::testing::ModuleHarness {
 public:
  Robot(const std::string& module, const std::map<std::string, YAML::Node>& parameters)
      : ModuleHarness(module, parameters,
                      fovea::testing::Platform().clock(&FrameInfo::time).provide<RobotPose>().provide<BallModel>()) {}
  RobotPose& pose() { return get<RobotPose>(); }
  BallModel& ball() { return get<BallModel>(); }
};

std::map<std::string, YAML::Node> teamParameters(int player, int port, const std::string& colour = "unknown") {
  return {{"playerNumber", YAML::Node(player)},
          {"teamNumber", YAML::Node(7)},
          {"port", YAML::Node(port)},
          {"bindAddress", YAML::Node(kLoopbackBroadcast)},
          {"destinationAddress", YAML::Node(kLoopbackBroadcast)},
          {"teamColour", YAML::Node(colour)},
          {"sendInterval", YAML::Node(0.5)},
          {"teammateTimeout", YAML::Node(2.0)}};
}

// Steps a robot until a condition holds; loopback delivery is fast but not synchronous.
template <class Condition>
bool stepUntil(Robot& robot, double time, Condition condition) {
  for (int i = 0; i < 200; ++i) {
    robot.cycle(time);
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

class TestSocket {
 public:
  explicit TestSocket(int bindPort = 0) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    const int on = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &on, sizeof on);
    timeval timeout{1, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    sockaddr_in local = address("127.0.0.1", bindPort);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local), 0);
  }
  ~TestSocket() { ::close(fd_); }
  static sockaddr_in address(const char* ip, int port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, ip, &a.sin_addr);
    return a;
  }
  void send(const char* ip, int port, std::span<const std::uint8_t> bytes) {
    const sockaddr_in to = address(ip, port);
    ASSERT_EQ(::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(bytes.size()));
  }
  std::vector<std::uint8_t> receive() {
    std::vector<std::uint8_t> buffer(2048);
    const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), 0);
    buffer.resize(n < 0 ? 0 : static_cast<std::size_t>(n));
    return buffer;
  }

 private:
  int fd_ = -1;
};

}  // namespace

TEST(TeamCommunication, TwoRobotsExchangePosesOverLoopbackUdp) {
  const int port = basePort();
  Robot one("TeamCommunication", teamParameters(1, port));
  Robot two("TeamCommunication", teamParameters(2, port));
  one.pose().x = 1.25;
  one.pose().y = -0.5;
  one.pose().theta = 0.3;
  one.pose().covariance = Eigen::Vector3d(0.01, 0.04, 0.02).asDiagonal();
  one.ball().valid = true;
  one.ball().position = {2.0, 1.0};
  one.ball().covariance(0, 0) = 0.05;
  two.pose().x = -2.0;

  one.cycle(0.0);
  ASSERT_TRUE(stepUntil(two, 0.0, [&] { return !two.get<TeammateData>().teammates.empty(); }));
  const auto& heard = two.get<TeammateData>().teammates;
  ASSERT_EQ(heard.size(), 1U);
  EXPECT_EQ(heard[0].playerNumber, 1);
  EXPECT_TRUE(heard[0].poseKnown);
  EXPECT_NEAR(heard[0].x, 1.25, 1e-6);
  EXPECT_NEAR(heard[0].y, -0.5, 1e-6);
  EXPECT_NEAR(heard[0].theta, 0.3, 1e-6);
  EXPECT_NEAR(heard[0].poseCovariance(1, 1), 0.04, 1e-7);
  EXPECT_TRUE(heard[0].ballKnown);
  EXPECT_NEAR(heard[0].ballPosition.x(), 2.0, 1e-6);
  EXPECT_NEAR(heard[0].ballCovariance(0, 0), 0.05, 1e-7);
  EXPECT_EQ(heard[0].state, TeammateData::State::unknown);  // no GameState provider

  // Robot two's first message went out in its first cycle; robot one hears it and not itself.
  ASSERT_TRUE(stepUntil(one, 0.1, [&] { return !one.get<TeammateData>().teammates.empty(); }));
  ASSERT_EQ(one.get<TeammateData>().teammates.size(), 1U);
  EXPECT_EQ(one.get<TeammateData>().teammates[0].playerNumber, 2);
  EXPECT_NEAR(one.get<TeammateData>().teammates[0].x, -2.0, 1e-6);
  EXPECT_FALSE(one.get<TeammateData>().teammates[0].ballKnown);
  EXPECT_EQ(one.get<TeammateData>().droppedMalformed, 0U);
}

TEST(TeamCommunication, SilentTeammatesAgeAndAreDropped) {
  const int port = basePort() + 1;
  Robot one("TeamCommunication", teamParameters(1, port));
  Robot two("TeamCommunication", teamParameters(2, port));
  one.cycle(10.0);
  ASSERT_TRUE(stepUntil(two, 10.0, [&] { return !two.get<TeammateData>().teammates.empty(); }));
  two.cycle(11.5);
  ASSERT_EQ(two.get<TeammateData>().teammates.size(), 1U);
  EXPECT_DOUBLE_EQ(two.get<TeammateData>().teammates[0].age, 1.5);
  two.cycle(12.1);
  EXPECT_TRUE(two.get<TeammateData>().teammates.empty());
}

TEST(TeamCommunication, BadDatagramsAreCountedNotFatal) {
  const int port = basePort() + 2;
  Robot robot("TeamCommunication", teamParameters(1, port, "blue"));
  robot.cycle(0.0);
  TestSocket raw;
  const std::vector<std::uint8_t> garbage = {0xFF, 0xFF, 0xFF, 0x01};
  raw.send(kLoopbackBroadcast, port, garbage);
  raw.send(kLoopbackBroadcast, port, std::vector<std::uint8_t>(513, 0x08));
  raw.send(kLoopbackBroadcast, port, std::vector<std::uint8_t>(9000, 0x00));
  TeamMessage other;
  other.playerNumber = 30;
  raw.send(kLoopbackBroadcast, port, encodeTeamMessage(other));
  other.playerNumber = 3;
  other.team = TeamMessage::Team::red;
  raw.send(kLoopbackBroadcast, port, encodeTeamMessage(other));
  TeamMessage own;
  own.playerNumber = 1;
  raw.send(kLoopbackBroadcast, port, encodeTeamMessage(own));
  TeamMessage mate;
  mate.playerNumber = 4;
  mate.team = TeamMessage::Team::blue;
  raw.send(kLoopbackBroadcast, port, encodeTeamMessage(mate));

  ASSERT_TRUE(stepUntil(robot, 0.1, [&] { return robot.get<TeammateData>().packetsReceived == 1; }));
  const auto& data = robot.get<TeammateData>();
  EXPECT_EQ(data.droppedMalformed, 1U);
  EXPECT_EQ(data.droppedOversized, 2U);
  EXPECT_EQ(data.droppedForeign, 2U);
  ASSERT_EQ(data.teammates.size(), 1U);
  EXPECT_EQ(data.teammates[0].playerNumber, 4);
  EXPECT_FALSE(data.teammates[0].poseKnown);
}

TEST(TeamCommunication, SentMessagesAreStandardAndWithinBudget) {
  const int port = basePort() + 3;
  TestSocket listener;
  Robot robot("TeamCommunication", teamParameters(5, port, "red"));
  // The listener is a second socket on the robot's port, like a teammate.
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  const int on = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEPORT, &on, sizeof on);
  timeval timeout{1, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  const sockaddr_in local = TestSocket::address(kLoopbackBroadcast, port);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local), 0);
  robot.pose().x = 3.0;
  robot.cycle(0.0);
  robot.cycle(0.2);  // within sendInterval: nothing sent
  robot.cycle(0.5);
  std::vector<std::uint8_t> buffer(2048);
  int messages = 0;
  for (;;) {
    const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (n < 0) break;
    ASSERT_LE(static_cast<std::size_t>(n), TeamMessage::kMaxSize);
    const auto decoded = decodeTeamMessage(std::span(buffer.data(), static_cast<std::size_t>(n)));
    ASSERT_TRUE(std::holds_alternative<TeamMessage>(decoded));
    EXPECT_EQ(std::get<TeamMessage>(decoded).playerNumber, 5);
    EXPECT_EQ(std::get<TeamMessage>(decoded).team, TeamMessage::Team::red);
    EXPECT_NEAR(std::get<TeamMessage>(decoded).pose.x(), 3.0, 1e-6);
    ++messages;
  }
  ::close(fd);
  EXPECT_EQ(messages, 2);
  EXPECT_EQ(robot.get<TeammateData>().packetsSent, 2U);
}

// The shared obstacle layer end to end: robot B (fovea) sends its ObstacleList as `others`, a
// robot of another team's software (player 4, standard fields only) sends its own; robot A's
// SharedObstacleMapper lays both and its fusion lists them, leaving out A itself and B.
TEST(TeamCommunication, TeammatesReportsReachTheFusedMap) {
  const int port = basePort() + 4;
  auto team = [&](int player) {
    fovea::testing::Parameters p;
    for (const auto& [name, value] : teamParameters(player, port)) p["TeamCommunication"][name] = value;
    return p;
  };
  fovea::testing::PipelineHarness b(
      fovea::testing::makeConfig({{"TeammateData", "TeamCommunication"}}, team(2)),
      fovea::testing::Platform().clock(&FrameInfo::time).provide<RobotPose>().provide<ObstacleList>());
  fovea::testing::Parameters aParameters = team(1);
  aParameters["ObstacleMapFusion"]["layers"] = YAML::Load("[TeammateObstacleLayer, SharedObstacleLayer]");
  fovea::testing::PipelineHarness a(
      fovea::testing::makeConfig({{"TeammateData", "TeamCommunication"},
                                  {"TeammateObstacleLayer", "TeammateObstacleMapper"},
                                  {"SharedObstacleLayer", "SharedObstacleMapper"},
                                  {"ObstacleMap", "ObstacleMapFusion"},
                                  {"ObstacleList", "ObstacleMapFusion"}},
                                 aParameters),
      fovea::testing::Platform().clock(&FrameInfo::time).provide<RobotPose>().provide<FieldDimensions>());
  a.get<RobotPose>().x = -1.0;
  a.get<RobotPose>().y = 0.0;

  RobotPose& pose = b.get<RobotPose>();
  pose.x = 2.5;
  pose.y = 1.0;
  pose.covariance = Eigen::Vector3d(0.01, 0.01, 0.0004).asDiagonal();
  auto obstacle = [](Eigen::Vector2d at) {
    Obstacle o;
    o.centroid = at;
    o.min = at - Eigen::Vector2d::Constant(0.1);
    o.max = at + Eigen::Vector2d::Constant(0.1);
    o.covariance = Eigen::Matrix2d::Identity() * 0.001;
    return o;
  };
  b.get<ObstacleList>().obstacles = {obstacle({-1.0, 0.05}), obstacle({1.0, -0.5})};

  robocup::humanoid::Message foreign;
  foreign.mutable_current_pose()->set_player_id(4);
  foreign.mutable_current_pose()->mutable_position()->set_x(-2.0);
  auto* seen = foreign.add_others();
  seen->mutable_position()->set_x(0.5f);
  seen->mutable_position()->set_y(1.5f);
  const std::string bytes = foreign.SerializeAsString();
  TestSocket raw;
  raw.send(kLoopbackBroadcast, port, std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));

  b.cycle(0.0);
  bool heard = false;
  for (int i = 0; i < 200 && !heard; ++i) {
    a.cycle(0.0);
    heard = a.get<TeammateData>().teammates.size() == 2;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(heard);
  const TeammateData::Teammate& fromB = a.get<TeammateData>().teammates[0];
  ASSERT_EQ(fromB.playerNumber, 2);
  ASSERT_EQ(fromB.obstacles.size(), 2U);
  // Nearest to B first; B's pose uncertainty carried to the obstacle: position block plus the
  // heading variance times the lever arm (-1.5, -1.5) turned across, (1.5, -1.5).
  EXPECT_TRUE(fromB.obstacles[0].position.isApprox(Eigen::Vector2d(1.0, -0.5), 1e-6));
  EXPECT_NEAR(fromB.obstacles[0].covariance(0, 0), 0.001 + 0.01 + 0.0004 * 2.25, 1e-7);
  EXPECT_NEAR(fromB.obstacles[0].covariance(0, 1), -0.0004 * 2.25, 1e-7);
  EXPECT_EQ(fromB.obstacles[0].team, 0);

  const std::vector<Obstacle>& fused = a.get<ObstacleList>().obstacles;
  auto listed = [&](Eigen::Vector2d at) {
    return std::count_if(fused.begin(), fused.end(),
                         [&](const Obstacle& o) { return (o.centroid - at).norm() < 0.05; });
  };
  EXPECT_EQ(listed({1.0, -0.5}), 1);   // B's report
  EXPECT_EQ(listed({0.5, 1.5}), 1);    // the foreign robot's report
  EXPECT_EQ(listed({2.5, 1.0}), 1);    // B's own footprint (TeammateObstacleLayer)
  EXPECT_EQ(listed({-2.0, 0.0}), 1);   // player 4's own footprint
  EXPECT_EQ(listed({-1.0, 0.05}), 0);  // A itself, as B saw it
  EXPECT_EQ(fused.size(), 4U);
}

// Only what the own camera supports is sent: an obstacle that is in the list through another
// layer (a teammate's report, a static post) would otherwise echo between robots, and one the
// camera last saw more than reportAge ago would reach teammates as news.
TEST(TeamCommunication, SendsOnlyObstaclesTheOwnCameraSupports) {
  const int port = basePort() + 5;
  fovea::testing::Parameters p;
  for (const auto& [name, value] : teamParameters(6, port)) p["TeamCommunication"][name] = value;
  fovea::testing::PipelineHarness robot(fovea::testing::makeConfig({{"TeammateData", "TeamCommunication"}}, p),
                                        fovea::testing::Platform()
                                            .clock(&FrameInfo::time)
                                            .provide<RobotPose>()
                                            .provide<ObstacleList>()
                                            .provide<OccupancyLayer>("VisionObstacleLayer"));
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  const int on = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEPORT, &on, sizeof on);
  const sockaddr_in local = TestSocket::address(kLoopbackBroadcast, port);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local), 0);

  OccupancyLayer& vision = robot.get<OccupancyLayer>("VisionObstacleLayer");
  vision.reset(fovea::GridGeometry::covering({-3.7, -2.7}, {3.7, 2.7}, 0.05));
  const fovea::GridGeometry& grid = vision.geometry;
  // Seen occupied at 0.9 s; a cell of the second obstacle seen free.
  vision.observe(grid.index(grid.cellOf(Eigen::Vector2d(1.01, 0.51))), 0.9, 1.0f, 0.0f, 0.0f);
  vision.observe(grid.index(grid.cellOf(Eigen::Vector2d(-1.01, 0.51))), 0.9, 0.0f, 1.0f, 0.0f);
  // Seen occupied at 0.2 s: still in the layer (p > 0.5) at 1 s, but 0.8 s old.
  vision.observe(grid.index(grid.cellOf(Eigen::Vector2d(2.01, -0.99))), 0.2, 1.0f, 0.0f, 0.0f);
  ASSERT_GT(vision.probability(grid.index(grid.cellOf(Eigen::Vector2d(2.01, -0.99))), 1.0), 0.5);
  auto obstacle = [](Eigen::Vector2d at) {
    Obstacle o;
    o.centroid = at;
    o.min = at - Eigen::Vector2d::Constant(0.05);
    o.max = at + Eigen::Vector2d::Constant(0.05);
    return o;
  };
  robot.get<ObstacleList>().obstacles = {obstacle({1.0, 0.5}), obstacle({-1.0, 0.5}), obstacle({0.0, -1.5}),
                                         obstacle({2.0, -1.0})};
  robot.cycle(1.0);

  std::vector<std::uint8_t> buffer(2048);
  const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
  ::close(fd);
  ASSERT_GT(n, 0);
  const auto decoded = decodeTeamMessage(std::span(buffer.data(), static_cast<std::size_t>(n)));
  ASSERT_TRUE(std::holds_alternative<TeamMessage>(decoded));
  const auto& others = std::get<TeamMessage>(decoded).others;
  ASSERT_EQ(others.size(), 1U);
  EXPECT_TRUE(others[0].position.isApprox(Eigen::Vector2d(1.0, 0.5), 1e-6));
}

namespace {

std::map<std::string, YAML::Node> gameControllerParameters(int port, int returnPort) {
  return {
      {"teamNumber", YAML::Node(7)}, {"playerNumber", YAML::Node(2)},        {"bindAddress", YAML::Node("127.0.0.1")},
      {"port", YAML::Node(port)},    {"returnPort", YAML::Node(returnPort)}, {"returnInterval", YAML::Node(1.0)},
      {"timeout", YAML::Node(2.0)}};
}

GameControllerPacket playingPacket() {
  GameControllerPacket p;
  p.state = 3;
  p.setPlay = 1;
  p.kickingTeam = 7;
  p.secsRemaining = 512;
  p.secondaryTime = 20;
  p.teams[0].teamNumber = 12;
  p.teams[0].score = 2;
  p.teams[1].teamNumber = 7;
  p.teams[1].score = 1;
  p.teams[1].messageBudget = 1100;
  p.teams[1].players[1] = {34, 15, 0, 1};
  return p;
}

}  // namespace

TEST(GameControllerReceiver, ProvidesGameStateAndAnswersWithReturnPackets) {
  const int port = basePort() + 4;
  const int returnPort = basePort() + 5;
  TestSocket gameController(returnPort);
  Robot robot("GameControllerReceiver", gameControllerParameters(port, returnPort));
  robot.pose().x = 1.5;
  robot.pose().y = -0.25;
  robot.pose().theta = 0.5;
  robot.ball().everSeen = true;
  robot.ball().timeSinceLastSeen = 0.75;
  robot.ball().relativePosition = {0.8, -0.1};

  robot.cycle(0.0);
  EXPECT_FALSE(robot.get<GameState>().connected);
  gameController.send("127.0.0.1", port, buildGameControllerPacket(playingPacket()));
  ASSERT_TRUE(stepUntil(robot, 0.1, [&] { return robot.get<GameState>().packetsReceived == 1; }));
  const auto& gs = robot.get<GameState>();
  EXPECT_TRUE(gs.connected);
  EXPECT_EQ(gs.state, GameState::State::playing);
  EXPECT_EQ(gs.setPlay, GameState::SetPlay::directFreeKick);
  EXPECT_TRUE(gs.ownTeamKicking);
  EXPECT_DOUBLE_EQ(gs.secsRemaining, 512.0);
  EXPECT_DOUBLE_EQ(gs.secondaryTime, 20.0);
  EXPECT_EQ(gs.ownScore, 1);
  EXPECT_EQ(gs.opponentScore, 2);
  EXPECT_EQ(gs.opponentTeamNumber, 12);
  EXPECT_EQ(gs.messageBudget, 1100);
  EXPECT_EQ(gs.ownPenalty, 34);
  EXPECT_TRUE(gs.penalised);
  EXPECT_DOUBLE_EQ(gs.ownSecsTillUnpenalised, 15.0);
  EXPECT_EQ(gs.players[1].cautions, 1);
  EXPECT_DOUBLE_EQ(gs.timeOfLastPacket, 0.1);

  const auto answer = gameController.receive();
  const auto parsed = parseGameControllerReturnPacket(answer);
  ASSERT_TRUE(std::holds_alternative<GameControllerReturnPacket>(parsed)) << answer.size();
  const auto& r = std::get<GameControllerReturnPacket>(parsed);
  EXPECT_EQ(r.playerNumber, 2);
  EXPECT_EQ(r.teamNumber, 7);
  EXPECT_FALSE(r.fallen);
  EXPECT_FLOAT_EQ(r.pose[0], 1500.0F);
  EXPECT_FLOAT_EQ(r.pose[1], -250.0F);
  EXPECT_FLOAT_EQ(r.pose[2], 0.5F);
  EXPECT_FLOAT_EQ(r.ballAge, 0.75F);
  EXPECT_FLOAT_EQ(r.ball[0], 800.0F);
  EXPECT_FLOAT_EQ(r.ball[1], -100.0F);

  robot.cycle(2.2);  // more than the timeout after the last packet
  EXPECT_FALSE(robot.get<GameState>().connected);
}

TEST(GameControllerReceiver, RejectsBadPacketsWithACounter) {
  const int port = basePort() + 6;
  TestSocket gameController(basePort() + 7);
  Robot robot("GameControllerReceiver", gameControllerParameters(port, basePort() + 7));
  robot.cycle(0.0);
  auto packet = buildGameControllerPacket(playingPacket());
  auto header = packet;
  header[2] = 'x';
  gameController.send("127.0.0.1", port, header);
  auto version = packet;
  version[4] = 18;
  gameController.send("127.0.0.1", port, version);
  ASSERT_TRUE(stepUntil(robot, 0.1, [&] { return robot.get<GameState>().packetsRejected == 2; }));
  EXPECT_EQ(robot.get<GameState>().lastRejectReason, "GameController packet version is 18, expected 19 or 12");
  auto longer = packet;
  longer.resize(300, 0);
  gameController.send("127.0.0.1", port, longer);
  ASSERT_TRUE(stepUntil(robot, 0.2, [&] { return robot.get<GameState>().packetsRejected == 3; }));
  EXPECT_EQ(robot.get<GameState>().lastRejectReason, "GameController packet has 300 bytes, expected 198");
  auto otherGame = playingPacket();
  otherGame.teams[1].teamNumber = 8;
  gameController.send("127.0.0.1", port, buildGameControllerPacket(otherGame));
  ASSERT_TRUE(stepUntil(robot, 0.3, [&] { return robot.get<GameState>().packetsRejected == 4; }));
  EXPECT_EQ(robot.get<GameState>().lastRejectReason, "GameController packet is for teams 12 and 8, not team 7");
  EXPECT_EQ(robot.get<GameState>().packetsReceived, 0U);
  EXPECT_FALSE(robot.get<GameState>().connected);
  EXPECT_EQ(robot.get<GameState>().state, GameState::State::initial);
}

TEST(GameControllerReceiver, SpeaksTheOlderVersion12AndAnswersInKind) {
  const int port = basePort() + 8;
  const int returnPort = basePort() + 9;
  TestSocket gameController(returnPort);
  Robot robot("GameControllerReceiver", gameControllerParameters(port, returnPort));
  robot.cycle(0.0);
  GameControllerPacketV12 p;
  p.state = 2;           // set
  p.secondaryState = 8;  // goal kick
  p.secondaryStateInfo[0] = 12;
  p.kickOffTeam = 7;
  p.secsRemaining = 401;
  p.teams[0].teamNumber = 7;
  p.teams[0].score = 3;
  p.teams[0].players[1] = {31, 20, 1, 1, 0, 0};  // this robot (player 2): physical contact
  p.teams[0].players[0].goalKeeper = 1;
  p.teams[1].teamNumber = 12;
  gameController.send("127.0.0.1", port, buildGameControllerPacketV12(p));
  ASSERT_TRUE(stepUntil(robot, 0.1, [&] { return robot.get<GameState>().packetsReceived == 1; }))
      << robot.get<GameState>().lastRejectReason;
  const auto& gs = robot.get<GameState>();
  EXPECT_TRUE(gs.connected);
  EXPECT_EQ(gs.state, GameState::State::set);
  // The set play's team is the opponent's, not the kick-off team.
  EXPECT_EQ(gs.setPlay, GameState::SetPlay::goalKick);
  EXPECT_EQ(gs.kickingTeam, 12);
  EXPECT_FALSE(gs.ownTeamKicking);
  EXPECT_EQ(gs.gamePhase, GameState::GamePhase::normal);
  EXPECT_DOUBLE_EQ(gs.secsRemaining, 401.0);
  EXPECT_EQ(gs.ownScore, 3);
  EXPECT_EQ(gs.opponentTeamNumber, 12);
  EXPECT_EQ(gs.ownPenalty, 31);
  EXPECT_TRUE(gs.penalised);
  EXPECT_EQ(gs.players[1].cautions, 1);

  // The answer is the 8-byte version-2 "alive", not version 19's 32-byte return.
  const auto answer = gameController.receive();
  const auto parsed = parseGameControllerReturnPacketV2(answer);
  ASSERT_TRUE(std::holds_alternative<GameControllerReturnPacketV2>(parsed)) << answer.size();
  const auto& r = std::get<GameControllerReturnPacketV2>(parsed);
  EXPECT_EQ(r.teamNumber, 7);
  EXPECT_EQ(r.playerNumber, 2);
  EXPECT_EQ(r.message, GameControllerReturnPacketV2::alive);

  // An overtime phase maps onto version 19's extra time.
  p.secondaryState = 2;
  ++p.packetNumber;
  gameController.send("127.0.0.1", port, buildGameControllerPacketV12(p));
  ASSERT_TRUE(stepUntil(robot, 0.2, [&] { return robot.get<GameState>().packetsReceived == 2; }));
  EXPECT_EQ(robot.get<GameState>().gamePhase, GameState::GamePhase::extraTime);
  EXPECT_EQ(robot.get<GameState>().setPlay, GameState::SetPlay::none);
  EXPECT_EQ(robot.get<GameState>().kickingTeam, 7);
}

namespace {

/// GameState without the reject counters, which a rejected datagram is meant to move.
GameState withoutRejects(GameState s) {
  s.packetsRejected = 0;
  s.lastRejectReason.clear();
  return s;
}

std::string serialized(const GameState& s) {
  std::ostringstream out;
  {
    cereal::JSONOutputArchive ar(out);
    ar(cereal::make_nvp("state", const_cast<GameState&>(s)));
  }
  return out.str();
}

}  // namespace

// Short, wrong-version and other-team datagrams of both versions, after a valid packet of either
// version: the robot's state (game state, penalty, score, connection, packet time) stays as the
// valid packet left it; only the reject counter moves.
TEST(GameControllerReceiver, BadInputNeverChangesTheStateInEitherVersion) {
  for (const int version : {19, 12}) {
    SCOPED_TRACE("after a valid version-" + std::to_string(version) + " packet");
    const int port = basePort() + (version == 19 ? 6 : 8);  // the ports of the tests above, free again
    TestSocket gameController(port + 1);
    Robot robot("GameControllerReceiver", gameControllerParameters(port, port + 1));
    robot.cycle(0.0);
    std::vector<std::uint8_t> valid;
    std::vector<std::uint8_t> otherTeam;
    if (version == 19) {
      valid = buildGameControllerPacket(playingPacket());
      auto other = playingPacket();
      other.teams[1].teamNumber = 9;
      otherTeam = buildGameControllerPacket(other);
    } else {
      GameControllerPacketV12 p;
      p.state = 2;
      p.teams[0].teamNumber = 7;
      p.teams[1].teamNumber = 12;
      p.teams[0].players[1].penalty = 31;
      valid = buildGameControllerPacketV12(p);
      p.teams[0].teamNumber = 9;
      otherTeam = buildGameControllerPacketV12(p);
    }
    gameController.send("127.0.0.1", port, valid);
    ASSERT_TRUE(stepUntil(robot, 0.1, [&] { return robot.get<GameState>().packetsReceived == 1; }));
    const GameState heard = robot.get<GameState>();
    ASSERT_TRUE(heard.connected);
    ASSERT_TRUE(heard.penalised);

    std::vector<std::vector<std::uint8_t>> bad;
    for (const auto& packet : {buildGameControllerPacket(playingPacket()), valid}) {
      for (std::size_t size : {0UL, 4UL, 5UL, 6UL, 100UL, packet.size() - 1})
        bad.emplace_back(packet.begin(), packet.begin() + size);
    }
    auto v18 = buildGameControllerPacket(playingPacket());
    v18[4] = 18;
    bad.push_back(v18);
    GameControllerPacketV12 v12;
    v12.teams[0].teamNumber = 7;
    auto v13 = buildGameControllerPacketV12(v12);
    v13[4] = 13;
    bad.push_back(v13);
    auto v12AsV19 = buildGameControllerPacketV12(v12);
    v12AsV19[5] = 0;
    v12AsV19[4] = 19;  // version 19 claimed, 688 bytes
    bad.push_back(v12AsV19);
    bad.push_back(otherTeam);
    std::uint64_t rejected = heard.packetsRejected;
    for (std::size_t i = 0; i < bad.size(); ++i) {
      gameController.send("127.0.0.1", port, bad[i]);
      const double now = 0.2 + 0.1 * static_cast<double>(i);
      ASSERT_TRUE(stepUntil(robot, now, [&] { return robot.get<GameState>().packetsRejected == rejected + 1; }))
          << "datagram " << i << " of " << bad[i].size() << " bytes";
      rejected = robot.get<GameState>().packetsRejected;
      GameState now_ = robot.get<GameState>();
      // The connection ages with the clock; everything the packet said stays.
      now_.connected = heard.connected;
      EXPECT_EQ(serialized(withoutRejects(now_)), serialized(withoutRejects(heard))) << "datagram " << i;
    }
  }
}
