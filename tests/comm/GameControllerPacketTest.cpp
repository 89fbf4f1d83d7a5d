#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "GameControllerPacket.h"
#include "GameControllerReturnPacket.h"

namespace {

// A version-19 packet written byte by byte at the offsets of the specification, independent of
// the builder under test.
std::vector<std::uint8_t> handMadePacket() {
  std::vector<std::uint8_t> b(198, 0);
  b[0] = 'R';
  b[1] = 'G';
  b[2] = 'm';
  b[3] = 'e';
  b[4] = 19;    // version
  b[5] = 42;    // packetNumber
  b[6] = 4;     // playersPerTeam
  b[7] = 1;     // competitionType middle
  b[8] = 1;     // stopped
  b[9] = 2;     // gamePhase extra time
  b[10] = 3;    // state playing
  b[11] = 5;    // setPlay goal kick
  b[12] = 0;    // second half
  b[13] = 7;    // kickingTeam
  b[14] = 0x2C;  // secsRemaining 300 = 0x012C
  b[15] = 0x01;
  b[16] = 0xF6;  // secondaryTime -10 = 0xFFF6
  b[17] = 0xFF;
  // teams[0] at 18
  b[18] = 7;      // teamNumber
  b[19] = 1;      // fieldPlayerColour
  b[20] = 2;      // goalkeeperColour
  b[21] = 1;      // goalkeeper
  b[22] = 3;      // score
  b[23] = 0;      // penaltyShot
  b[24] = 0x05;   // singleShots 0x0105
  b[25] = 0x01;
  b[26] = 0xB8;   // messageBudget 1208 = 0x04B8
  b[27] = 0x04;
  // teams[0].players[2] at 18 + 10 + 2*4 = 36
  b[36] = 34;  // penalty
  b[37] = 25;  // secsTillUnpenalised
  b[38] = 1;   // warnings
  b[39] = 2;   // cautions
  // teams[1] at 108
  b[108] = 12;
  b[112] = 1;  // score
  // teams[1].players[19] at 108 + 10 + 19*4 = 194
  b[194] = 5;
  b[197] = 9;
  return b;
}

const std::string& errorOf(const GameControllerParseResult& r) { return std::get<std::string>(r); }

}  // namespace

TEST(GameControllerPacket, HandMadePacketParsesToTheSpecifiedFields) {
  const auto result = parseGameControllerPacket(handMadePacket());
  ASSERT_TRUE(std::holds_alternative<GameControllerPacket>(result)) << errorOf(result);
  const auto p = std::get<GameControllerPacket>(result);
  EXPECT_EQ(p.packetNumber, 42);
  EXPECT_EQ(p.playersPerTeam, 4);
  EXPECT_EQ(p.competitionType, 1);
  EXPECT_EQ(p.stopped, 1);
  EXPECT_EQ(p.gamePhase, 2);
  EXPECT_EQ(p.state, 3);
  EXPECT_EQ(p.setPlay, 5);
  EXPECT_EQ(p.firstHalf, 0);
  EXPECT_EQ(p.kickingTeam, 7);
  EXPECT_EQ(p.secsRemaining, 300);
  EXPECT_EQ(p.secondaryTime, -10);
  EXPECT_EQ(p.teams[0].teamNumber, 7);
  EXPECT_EQ(p.teams[0].fieldPlayerColour, 1);
  EXPECT_EQ(p.teams[0].goalkeeperColour, 2);
  EXPECT_EQ(p.teams[0].goalkeeper, 1);
  EXPECT_EQ(p.teams[0].score, 3);
  EXPECT_EQ(p.teams[0].singleShots, 0x0105);
  EXPECT_EQ(p.teams[0].messageBudget, 1208);
  EXPECT_EQ(p.teams[0].players[2].penalty, 34);
  EXPECT_EQ(p.teams[0].players[2].secsTillUnpenalised, 25);
  EXPECT_EQ(p.teams[0].players[2].warnings, 1);
  EXPECT_EQ(p.teams[0].players[2].cautions, 2);
  EXPECT_EQ(p.teams[0].players[1].penalty, 0);
  EXPECT_EQ(p.teams[1].teamNumber, 12);
  EXPECT_EQ(p.teams[1].score, 1);
  EXPECT_EQ(p.teams[1].players[19].penalty, 5);
  EXPECT_EQ(p.teams[1].players[19].cautions, 9);
}

TEST(GameControllerPacket, BuilderReproducesTheHandMadeBytes) {
  const auto bytes = handMadePacket();
  const auto p = std::get<GameControllerPacket>(parseGameControllerPacket(bytes));
  EXPECT_EQ(buildGameControllerPacket(p), bytes);
}

TEST(GameControllerPacket, RejectionsSayWhatIsWrong) {
  auto b = handMadePacket();
  EXPECT_EQ(errorOf(parseGameControllerPacket(std::span(b.data(), 3))), "GameController packet has 3 bytes, expected 198");
  EXPECT_EQ(errorOf(parseGameControllerPacket(std::span(b.data(), 197))), "GameController packet has 197 bytes, expected 198");
  auto longer = b;
  longer.push_back(0);
  EXPECT_EQ(errorOf(parseGameControllerPacket(longer)), "GameController packet has 199 bytes, expected 198");
  auto header = b;
  header[3] = 't';
  EXPECT_EQ(errorOf(parseGameControllerPacket(header)), "GameController packet header is 'RGmt', expected 'RGme'");
  header[0] = 0x01;
  EXPECT_EQ(errorOf(parseGameControllerPacket(header)), "GameController packet header is '\\x01Gmt', expected 'RGme'");
  auto version = b;
  version[4] = 18;
  EXPECT_EQ(errorOf(parseGameControllerPacket(version)), "GameController packet version is 18, expected 19");
  auto state = b;
  state[10] = 5;
  EXPECT_EQ(errorOf(parseGameControllerPacket(state)), "GameController packet state is 5, expected 0-4");
  auto setPlay = b;
  setPlay[11] = 7;
  EXPECT_EQ(errorOf(parseGameControllerPacket(setPlay)), "GameController packet setPlay is 7, expected 0-6");
  auto phase = b;
  phase[9] = 4;
  EXPECT_EQ(errorOf(parseGameControllerPacket(phase)), "GameController packet gamePhase is 4, expected 0-3");
}

TEST(GameControllerPacket, DescribeRendersTextAndJson) {
  const auto b = handMadePacket();
  const std::string text = describeGameControllerPacket(b, false);
  EXPECT_NE(text.find("state: playing\n"), std::string::npos) << text;
  EXPECT_NE(text.find("setPlay: goal kick\n"), std::string::npos);
  EXPECT_NE(text.find("secsRemaining: 300 s\n"), std::string::npos);
  EXPECT_NE(text.find("  player 3: penalty 34, secsTillUnpenalised 25 s, warnings 1, cautions 2\n"), std::string::npos);
  const auto j = nlohmann::json::parse(describeGameControllerPacket(b, true));
  EXPECT_EQ(j["state"], "playing");
  EXPECT_EQ(j["gamePhase"], "extra time");
  EXPECT_EQ(j["secondaryTime"], -10);
  EXPECT_EQ(j["teams"][0]["messageBudget"], 1208);
  ASSERT_EQ(j["teams"][0]["players"].size(), 4U);
  EXPECT_EQ(j["teams"][0]["players"][2]["penalty"], 34);
}

TEST(GameControllerPacket, DescribeThrowsTheParseError) {
  auto b = handMadePacket();
  b[4] = 12;
  try {
    describeGameControllerPacket(b, true);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "GameController packet version is 12, expected 19");
  }
}

TEST(GameControllerReturnPacket, BytesAtTheSpecifiedOffsets) {
  GameControllerReturnPacket r;
  r.playerNumber = 3;
  r.teamNumber = 7;
  r.fallen = true;
  r.pose = {1500.0F, -250.5F, 0.75F};
  r.ballAge = 2.5F;
  r.ball = {800.0F, -120.0F};
  const auto b = buildGameControllerReturnPacket(r);
  ASSERT_EQ(b.size(), 32U);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "RGrt");
  EXPECT_EQ(b[4], 4);
  EXPECT_EQ(b[5], 3);
  EXPECT_EQ(b[6], 7);
  EXPECT_EQ(b[7], 1);
  // Little-endian IEEE-754: 1500.0f = 0x44BB8000.
  EXPECT_EQ(b[8], 0x00);
  EXPECT_EQ(b[9], 0x80);
  EXPECT_EQ(b[10], 0xBB);
  EXPECT_EQ(b[11], 0x44);
  const auto floatAt = [&](std::size_t at) {
    const std::uint32_t u = static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
                            (static_cast<std::uint32_t>(b[at + 2]) << 16) | (static_cast<std::uint32_t>(b[at + 3]) << 24);
    float f = 0.0F;
    std::memcpy(&f, &u, sizeof f);
    return f;
  };
  EXPECT_EQ(floatAt(12), -250.5F);
  EXPECT_EQ(floatAt(16), 0.75F);
  EXPECT_EQ(floatAt(20), 2.5F);
  EXPECT_EQ(floatAt(24), 800.0F);
  EXPECT_EQ(floatAt(28), -120.0F);

  const auto back = parseGameControllerReturnPacket(b);
  ASSERT_TRUE(std::holds_alternative<GameControllerReturnPacket>(back));
  EXPECT_EQ(std::get<GameControllerReturnPacket>(back).pose[1], -250.5F);
}

TEST(GameControllerReturnPacket, RejectionsSayWhatIsWrong) {
  auto b = buildGameControllerReturnPacket({});
  using Result = std::variant<GameControllerReturnPacket, std::string>;
  const auto error = [](const Result& r) { return std::get<std::string>(r); };
  EXPECT_EQ(error(parseGameControllerReturnPacket(std::span(b.data(), 31))), "GameController return packet has 31 bytes, expected 32");
  b[4] = 3;
  EXPECT_EQ(error(parseGameControllerReturnPacket(b)), "GameController return packet version is 3, expected 4");
  b[0] = 'X';
  EXPECT_EQ(error(parseGameControllerReturnPacket(b)), "GameController return packet header is not 'RGrt'");
}
