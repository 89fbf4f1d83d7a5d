#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "TeamMessage.h"
#include "fovea/testing/Program.h"

namespace {

using Result = fovea::testing::ProgramResult;

std::filesystem::path scratch(const std::string& name) {
  static const fovea::testing::TemporaryDirectory directory("fovea-inspect");
  return directory / name;
}

void writeBytes(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

Result inspect(const std::string& arguments) {
  return fovea::testing::runProgram(std::string(FOVEA_EXECUTABLE) + " inspect " + arguments);
}

// A version-19 packet written offset by offset from the published layout.
std::vector<std::uint8_t> handMadeGameControllerPacket() {
  std::vector<std::uint8_t> b(198, 0);
  b[0] = 'R', b[1] = 'G', b[2] = 'm', b[3] = 'e';
  b[4] = 19;                    // version
  b[5] = 42;                    // packetNumber
  b[6] = 4;                     // playersPerTeam
  b[9] = 0;                     // gamePhase normal
  b[10] = 2;                    // state set
  b[11] = 3;                    // setPlay penalty kick
  b[12] = 1;                    // firstHalf
  b[13] = 7;                    // kickingTeam
  b[14] = 0x58, b[15] = 0x02;   // secsRemaining 600, little-endian
  b[18] = 7;                    // teams[0].teamNumber
  b[18 + 4] = 3;                // teams[0].score
  b[18 + 10 + 4 * 1] = 1;       // teams[0].players[1].penalty
  b[18 + 10 + 4 * 1 + 1] = 25;  // teams[0].players[1].secsTillUnpenalised
  b[108] = 9;                   // teams[1].teamNumber
  return b;
}

}  // namespace

TEST(InspectCli, DecodesAHandMadeVersion19Packet) {
  writeBytes(scratch("gc.bin"), handMadeGameControllerPacket());
  const Result r = inspect("gamecontroller " + scratch("gc.bin").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["version"], 19);
  EXPECT_EQ(j["packetNumber"], 42);
  EXPECT_EQ(j["state"], "set");
  EXPECT_EQ(j["setPlay"], "penalty kick");
  EXPECT_EQ(j["secsRemaining"], 600);
  EXPECT_EQ(j["kickingTeam"], 7);
  EXPECT_EQ(j["teams"][0]["teamNumber"], 7);
  EXPECT_EQ(j["teams"][0]["score"], 3);
  EXPECT_EQ(j["teams"][0]["players"][1]["penalty"], 1);
  EXPECT_EQ(j["teams"][0]["players"][1]["secsTillUnpenalised"], 25);
  EXPECT_EQ(j["teams"][1]["teamNumber"], 9);

  const Result text = inspect("gamecontroller " + scratch("gc.bin").string());
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("600"), std::string::npos) << text.out;
}

TEST(InspectCli, DecodesTheOlderVersion12PacketByItsVersionField) {
  std::vector<std::uint8_t> b(688, 0);
  b[0] = 'R', b[1] = 'G', b[2] = 'm', b[3] = 'e';
  b[4] = 12;                // version, u16
  b[9] = 1;                 // state ready
  b[11] = 255;              // kickOffTeam: drop ball
  b[12] = 9;                // secondaryState throw-in
  b[24] = 7;                // teams[0].teamNumber
  b[24 + 266 + 6 + 5] = 1;  // teams[0].players[1].goalKeeper
  b[356] = 9;               // teams[1].teamNumber
  writeBytes(scratch("v12.bin"), b);
  const Result r = inspect("gamecontroller " + scratch("v12.bin").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["version"], 12);
  EXPECT_EQ(j["state"], "ready");
  EXPECT_EQ(j["secondaryState"], "throw-in");
  EXPECT_EQ(j["kickOffTeam"], 255);
  EXPECT_EQ(j["teams"][0]["teamNumber"], 7);
  EXPECT_EQ(j["teams"][0]["players"][1]["goalKeeper"], true);
  EXPECT_EQ(j["teams"][1]["teamNumber"], 9);
  const Result text = inspect("gamecontroller " + scratch("v12.bin").string());
  EXPECT_NE(text.out.find("kickOffTeam: drop ball\n"), std::string::npos) << text.out;
}

TEST(InspectCli, RejectsABadPacketWithOneLine) {
  auto bytes = handMadeGameControllerPacket();
  bytes[4] = 18;
  writeBytes(scratch("old.bin"), bytes);
  const Result r = inspect("gamecontroller " + scratch("old.bin").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, scratch("old.bin").string() + ": GameController packet version is 18, expected 19 or 12\n");
  const Result missing = inspect("gamecontroller " + scratch("absent.bin").string());
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err, scratch("absent.bin").string() + ": cannot read file\n");
}

TEST(InspectCli, DecodesAStandardTeamMessage) {
  TeamMessage m;
  m.playerNumber = 3;
  m.hasPose = true;
  m.pose = Eigen::Vector3d(1.5, -0.25, 0.5);
  m.poseCovariance = Eigen::Matrix3d::Identity() * 0.01;
  m.timestamp = 12.5;
  TeamMessage::Other seen;
  seen.position = {0.75, 1.25};
  seen.covariance << 0.04, 0.0, 0.0, 0.09;
  m.others = {seen};
  writeBytes(scratch("team.bin"), encodeTeamMessage(m));
  const Result r = inspect("teammessage " + scratch("team.bin").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["current_pose"]["player_id"], 3);
  EXPECT_DOUBLE_EQ(j["current_pose"]["position"]["x"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["current_pose"]["position"]["y"].get<double>(), -0.25);
  EXPECT_DOUBLE_EQ(j["current_pose"]["position"]["z"].get<double>(), 0.5);
  ASSERT_EQ(j["others"].size(), 1U);
  EXPECT_DOUBLE_EQ(j["others"][0]["position"]["y"].get<double>(), 1.25);
  EXPECT_EQ(j["others"][0]["team"], "UNKNOWN_TEAM");
  EXPECT_NEAR(j["others"][0]["covariance"]["y"]["y"].get<double>(), 0.09, 1e-7);

  writeBytes(scratch("garbage.bin"), {0xff, 0xff, 0xff});
  const Result bad = inspect("teammessage " + scratch("garbage.bin").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("protobuf parse failed"), std::string::npos) << bad.err;
}
