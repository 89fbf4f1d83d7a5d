#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "TeamMessage.h"
#include "robocup_humanoid.pb.h"

namespace {

void appendFloat(std::vector<std::uint8_t>& b, float f) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, sizeof u);
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}

// Protobuf wire bytes written by hand from the standard's field numbers: state = 2 (varint),
// current_pose = 3 { player_id = 1, position = 2 { x = 1, y = 2, z = 3 }, team = 4 },
// max_walking_speed = 101 (fixed32).
std::vector<std::uint8_t> handMadeMessage() {
  std::vector<std::uint8_t> position = {0x0D};
  appendFloat(position, 1.5F);
  position.push_back(0x15);
  appendFloat(position, -0.5F);
  position.push_back(0x1D);
  appendFloat(position, 0.25F);
  std::vector<std::uint8_t> robot = {0x08, 0x03, 0x12, static_cast<std::uint8_t>(position.size())};
  for (auto byte : position) robot.push_back(byte);
  robot.insert(robot.end(), {0x20, 0x02});                                                    // team = RED
  std::vector<std::uint8_t> b = {0x10, 0x02, 0x1A, static_cast<std::uint8_t>(robot.size())};  // PENALISED
  for (auto byte : robot) b.push_back(byte);
  b.insert(b.end(), {0xAD, 0x06});  // field 101, wire type 5: (101 << 3) | 5 = 813 as varint
  appendFloat(b, 0.3F);
  return b;
}

const std::string& errorOf(const std::variant<TeamMessage, std::string>& r) { return std::get<std::string>(r); }

}  // namespace

TEST(TeamMessage, HandMadeBytesUseTheStandardFieldNumbers) {
  const auto bytes = handMadeMessage();
  robocup::humanoid::Message msg;
  ASSERT_TRUE(msg.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_EQ(msg.state(), robocup::humanoid::PENALISED);
  EXPECT_EQ(msg.current_pose().player_id(), 3U);
  EXPECT_EQ(msg.current_pose().team(), robocup::humanoid::RED);
  EXPECT_EQ(msg.current_pose().position().y(), -0.5F);
  EXPECT_EQ(msg.max_walking_speed(), 0.3F);
  EXPECT_EQ(msg.GetReflection()->GetUnknownFields(msg).field_count(), 0);

  const auto decoded = decodeTeamMessage(bytes);
  ASSERT_TRUE(std::holds_alternative<TeamMessage>(decoded)) << errorOf(decoded);
  const auto m = std::get<TeamMessage>(decoded);
  EXPECT_EQ(m.playerNumber, 3);
  EXPECT_EQ(m.state, TeamMessage::State::penalised);
  EXPECT_EQ(m.team, TeamMessage::Team::red);
  EXPECT_TRUE(m.hasPose);
  EXPECT_DOUBLE_EQ(m.pose.x(), 1.5);
  EXPECT_DOUBLE_EQ(m.pose.z(), 0.25);
  EXPECT_FALSE(m.hasBall);
}

TEST(TeamMessage, RoundTripKeepsPoseCovarianceAndBall) {
  TeamMessage m;
  m.timestamp = 1700000000.25;
  m.state = TeamMessage::State::unpenalised;
  m.playerNumber = 2;
  m.team = TeamMessage::Team::blue;
  m.hasPose = true;
  m.pose = {-1.25, 0.75, -2.0};
  m.poseCovariance << 0.04, 0.01, 0.002, 0.01, 0.09, 0.003, 0.002, 0.003, 0.05;
  m.hasBall = true;
  m.ballPosition = {2.0, -1.0};
  m.ballVelocity = {0.5, 0.25};
  m.ballCovariance << 0.01, 0.002, 0.002, 0.02;
  const auto bytes = encodeTeamMessage(m);
  EXPECT_LE(bytes.size(), TeamMessage::kMaxSize);

  // The covariance travels column-major: fmat3.x is the first column.
  robocup::humanoid::Message msg;
  ASSERT_TRUE(msg.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_FLOAT_EQ(msg.current_pose().covariance().x().z(), 0.002F);
  EXPECT_FLOAT_EQ(msg.current_pose().covariance().z().y(), 0.003F);
  EXPECT_EQ(msg.timestamp().seconds(), 1700000000);
  EXPECT_EQ(msg.timestamp().nanos(), 250000000);

  const auto decoded = decodeTeamMessage(bytes);
  ASSERT_TRUE(std::holds_alternative<TeamMessage>(decoded)) << errorOf(decoded);
  const auto d = std::get<TeamMessage>(decoded);
  EXPECT_EQ(d.playerNumber, 2);
  EXPECT_EQ(d.state, TeamMessage::State::unpenalised);
  EXPECT_EQ(d.team, TeamMessage::Team::blue);
  EXPECT_DOUBLE_EQ(d.timestamp, 1700000000.25);
  EXPECT_TRUE(d.pose.isApprox(m.pose, 1e-6));
  EXPECT_TRUE(d.poseCovariance.isApprox(m.poseCovariance, 1e-6));
  EXPECT_TRUE(d.hasBall);
  EXPECT_TRUE(d.ballPosition.isApprox(m.ballPosition, 1e-6));
  EXPECT_TRUE(d.ballVelocity.isApprox(m.ballVelocity, 1e-6));
  EXPECT_TRUE(d.ballCovariance.isApprox(m.ballCovariance, 1e-6));
}

TEST(TeamMessage, RejectionsSayWhatIsWrong) {
  EXPECT_EQ(errorOf(decodeTeamMessage(std::vector<std::uint8_t>(513, 0))),
            "team message has 513 bytes, more than the 512-byte limit");
  EXPECT_EQ(errorOf(decodeTeamMessage(std::vector<std::uint8_t>{0xFF, 0xFF, 0xFF})),
            "not a robocup.humanoid.Message (protobuf parse failed)");
  EXPECT_EQ(errorOf(decodeTeamMessage(std::vector<std::uint8_t>{0x10, 0x01})), "team message has no current_pose");
  robocup::humanoid::Message badTime;
  badTime.mutable_current_pose()->set_player_id(1);
  badTime.mutable_timestamp()->set_nanos(-1);
  const std::string badTimeBytes = badTime.SerializeAsString();
  EXPECT_EQ(errorOf(decodeTeamMessage(std::vector<std::uint8_t>(badTimeBytes.begin(), badTimeBytes.end()))),
            "team message has an invalid timestamp");
  TeamMessage nan;
  nan.playerNumber = 1;
  nan.hasPose = true;
  nan.pose.x() = std::nan("");
  EXPECT_EQ(errorOf(decodeTeamMessage(encodeTeamMessage(nan))), "team message has a non-finite current_pose.position");
  TeamMessage negative;
  negative.playerNumber = 1;
  negative.hasPose = true;
  negative.poseCovariance(1, 1) = -1.0;
  EXPECT_EQ(errorOf(decodeTeamMessage(encodeTeamMessage(negative))),
            "team message has an invalid current_pose.covariance");
}

TEST(TeamMessage, DescribeRendersTextAndJson) {
  const auto bytes = handMadeMessage();
  const std::string text = describeTeamMessage(bytes, false);
  EXPECT_EQ(text.rfind("robocup.humanoid.Message, " + std::to_string(bytes.size()) + " bytes\n", 0), 0U) << text;
  EXPECT_NE(text.find("player_id: 3"), std::string::npos) << text;
  EXPECT_NE(text.find("state: PENALISED"), std::string::npos) << text;
  const auto j = nlohmann::json::parse(describeTeamMessage(bytes, true));
  EXPECT_EQ(j["state"], "PENALISED");
  EXPECT_EQ(j["current_pose"]["player_id"], 3);
  EXPECT_EQ(j["current_pose"]["team"], "RED");
  EXPECT_DOUBLE_EQ(j["current_pose"]["position"]["x"].get<double>(), 1.5);
}

TEST(TeamMessage, DescribeThrowsOnBadInput) {
  try {
    describeTeamMessage({0x0A, 0x7F}, false);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "not a robocup.humanoid.Message (protobuf parse failed)");
  }
  EXPECT_THROW(describeTeamMessage(std::vector<std::uint8_t>(600, 0), true), std::invalid_argument);
}

namespace {

std::vector<std::uint8_t> position(float x, float y, float z) {
  std::vector<std::uint8_t> b = {0x0D};
  appendFloat(b, x);
  b.push_back(0x15);
  appendFloat(b, y);
  b.push_back(0x1D);
  appendFloat(b, z);
  return b;
}

// Robot { player_id = 1, position = 2, team = 4 } as a length-delimited field `tag`.
void appendRobot(std::vector<std::uint8_t>& b, std::uint8_t tag, std::uint8_t player, std::vector<std::uint8_t> pos,
                 std::uint8_t team) {
  std::vector<std::uint8_t> robot = {0x08, player, 0x12, static_cast<std::uint8_t>(pos.size())};
  robot.insert(robot.end(), pos.begin(), pos.end());
  robot.insert(robot.end(), {0x20, team});
  b.push_back(tag);
  b.push_back(static_cast<std::uint8_t>(robot.size()));
  b.insert(b.end(), robot.begin(), robot.end());
}

}  // namespace

TEST(TeamMessage, OthersRoundTripWithPositionCovarianceAndTeam) {
  TeamMessage m;
  m.playerNumber = 2;
  m.hasPose = true;
  m.pose = {-1.0, 0.5, 0.2};
  TeamMessage::Other a;
  a.position = {0.75, -1.25};
  a.covariance << 0.01, 0.002, 0.002, 0.04;
  TeamMessage::Other b;
  b.playerNumber = 4;
  b.team = TeamMessage::Team::red;
  b.position = {2.5, 1.5};
  b.covariance << 0.09, -0.01, -0.01, 0.0225;
  m.others = {a, b};
  const auto bytes = encodeTeamMessage(m);

  // On the wire: the standard's field 8, one Robot each, covariance columns (x, y) column-major.
  robocup::humanoid::Message msg;
  ASSERT_TRUE(msg.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
  ASSERT_EQ(msg.others_size(), 2);
  EXPECT_EQ(msg.others(0).team(), robocup::humanoid::UNKNOWN_TEAM);
  EXPECT_EQ(msg.others(0).player_id(), 0U);
  EXPECT_FLOAT_EQ(msg.others(0).position().x(), 0.75F);
  EXPECT_FLOAT_EQ(msg.others(0).covariance().x().y(), 0.002F);
  EXPECT_FLOAT_EQ(msg.others(0).covariance().y().y(), 0.04F);
  EXPECT_EQ(msg.others(1).team(), robocup::humanoid::RED);
  EXPECT_EQ(msg.others(1).player_id(), 4U);

  const auto decoded = decodeTeamMessage(bytes);
  ASSERT_TRUE(std::holds_alternative<TeamMessage>(decoded)) << errorOf(decoded);
  const auto& others = std::get<TeamMessage>(decoded).others;
  ASSERT_EQ(others.size(), 2U);
  EXPECT_TRUE(others[0].position.isApprox(a.position, 1e-6));
  EXPECT_TRUE(others[0].covariance.isApprox(a.covariance, 1e-6));
  EXPECT_EQ(others[0].team, TeamMessage::Team::unknown);
  EXPECT_TRUE(others[1].position.isApprox(b.position, 1e-6));
  EXPECT_TRUE(others[1].covariance.isApprox(b.covariance, 1e-6));
  EXPECT_EQ(others[1].team, TeamMessage::Team::red);
  EXPECT_EQ(others[1].playerNumber, 4);
}

// Another team's robot: only standard fields, `others` without covariance, a robot in `others`
// without a position, and a team extension (field 108, packed floats) fovea does not know.
TEST(TeamMessage, StandardFieldsOnlyMessageFromAnotherTeamDecodesItsOthers) {
  std::vector<std::uint8_t> b;
  appendRobot(b, 0x1A, 4, position(-2.0, 1.0, 0.5), 1);   // current_pose, BLUE player 4
  appendRobot(b, 0x42, 1, position(1.5, -0.75, 3.0), 2);  // others[0]: RED player 1
  b.insert(b.end(), {0x42, 0x02, 0x08, 0x03});            // others[1]: player 3, no position
  appendRobot(b, 0x42, 0, position(0.25, 0.5, 0.0), 0);   // others[2]: unidentified
  b.insert(b.end(), {0xE2, 0x06, 0x04});                  // field 108, wire type 2, 4 bytes
  appendFloat(b, 0.8F);

  const auto decoded = decodeTeamMessage(b);
  ASSERT_TRUE(std::holds_alternative<TeamMessage>(decoded)) << errorOf(decoded);
  const auto& m = std::get<TeamMessage>(decoded);
  EXPECT_EQ(m.playerNumber, 4);
  EXPECT_EQ(m.team, TeamMessage::Team::blue);
  ASSERT_EQ(m.others.size(), 2U);  // the robot without a position says nothing about where it is
  EXPECT_EQ(m.others[0].playerNumber, 1);
  EXPECT_EQ(m.others[0].team, TeamMessage::Team::red);
  EXPECT_DOUBLE_EQ(m.others[0].position.x(), 1.5);
  EXPECT_DOUBLE_EQ(m.others[0].position.y(), -0.75);
  EXPECT_TRUE(m.others[0].covariance.isZero());
  EXPECT_EQ(m.others[1].team, TeamMessage::Team::unknown);
  EXPECT_DOUBLE_EQ(m.others[1].position.y(), 0.5);
}

TEST(TeamMessage, BadOthersRejectTheMessage) {
  TeamMessage m;
  m.playerNumber = 1;
  m.others.resize(2);
  m.others[1].position.y() = std::nan("");
  EXPECT_EQ(errorOf(decodeTeamMessage(encodeTeamMessage(m))), "team message has a non-finite others[1].position");
  m.others[1].position.y() = 0.0;
  m.others[0].covariance(1, 1) = -0.5;
  EXPECT_EQ(errorOf(decodeTeamMessage(encodeTeamMessage(m))), "team message has an invalid others[0].covariance");
}

TEST(TeamMessage, OthersBeyondTheByteLimitAreDroppedFromTheBack) {
  TeamMessage m;
  m.playerNumber = 1;
  m.hasPose = true;
  m.pose = {1.0, 1.0, 1.0};
  m.poseCovariance = Eigen::Matrix3d::Identity() * 0.01;
  for (int i = 0; i < 40; ++i) {
    TeamMessage::Other o;
    o.position = {0.1 * i + 0.05, -0.3};
    o.covariance << 0.011, 0.001, 0.001, 0.012;
    m.others.push_back(o);
  }
  EXPECT_THROW(encodeTeamMessage(m), std::length_error);
  std::size_t sent = 0;
  const auto bytes = encodeTeamMessageWithinLimit(m, &sent);
  EXPECT_LE(bytes.size(), TeamMessage::kMaxSize);
  EXPECT_GT(sent, 5U);
  EXPECT_LT(sent, 40U);
  const auto decoded = std::get<TeamMessage>(decodeTeamMessage(bytes));
  ASSERT_EQ(decoded.others.size(), sent);
  EXPECT_NEAR(decoded.others.back().position.x(), 0.1 * static_cast<double>(sent - 1) + 0.05, 1e-6);
  // One more would not have fitted.
  m.others.resize(sent + 1);
  EXPECT_THROW(encodeTeamMessage(m), std::length_error);
}

TEST(TeamMessage, TimeToBallTravelsInExtensionField104) {
  // Hand-made: current_pose { player_id = 2 } and field 104, wire type 5 (fixed32):
  // (104 << 3) | 5 = 837 = varint 0xC5 0x06.
  std::vector<std::uint8_t> b = {0x1A, 0x02, 0x08, 0x02, 0xC5, 0x06};
  appendFloat(b, 4.25F);
  const auto decoded = decodeTeamMessage(b);
  ASSERT_TRUE(std::holds_alternative<TeamMessage>(decoded)) << errorOf(decoded);
  EXPECT_DOUBLE_EQ(std::get<TeamMessage>(decoded).timeToBall, 4.25);

  TeamMessage m;
  m.playerNumber = 2;
  m.timeToBall = 4.25;
  const auto encoded = encodeTeamMessage(m);
  EXPECT_NE(std::search(encoded.begin(), encoded.end(), b.begin() + 4, b.end()), encoded.end());  // field 104
  EXPECT_DOUBLE_EQ(std::get<TeamMessage>(decodeTeamMessage(encoded)).timeToBall, 4.25);
  // Not sent when there is no estimate; a message without it reads as "not sent".
  m.timeToBall = -1.0;
  const auto without = decodeTeamMessage(encodeTeamMessage(m));
  EXPECT_DOUBLE_EQ(std::get<TeamMessage>(without).timeToBall, -1.0);

  std::vector<std::uint8_t> negative = {0x1A, 0x02, 0x08, 0x02, 0xC5, 0x06};
  appendFloat(negative, -2.0F);
  EXPECT_EQ(errorOf(decodeTeamMessage(negative)),
            "team message has an invalid time_to_ball (must be finite and at least 0)");
}
