#include <gtest/gtest.h>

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
  robot.insert(robot.end(), {0x20, 0x02});  // team = RED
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
  EXPECT_EQ(errorOf(decodeTeamMessage(encodeTeamMessage(negative))), "team message has an invalid current_pose.covariance");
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
