#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "GameControllerPacket.h"
#include "GameControllerPacketV12.h"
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
  b[4] = 19;     // version
  b[5] = 42;     // packetNumber
  b[6] = 4;      // playersPerTeam
  b[7] = 1;      // competitionType middle
  b[8] = 1;      // stopped
  b[9] = 2;      // gamePhase extra time
  b[10] = 3;     // state playing
  b[11] = 5;     // setPlay goal kick
  b[12] = 0;     // second half
  b[13] = 7;     // kickingTeam
  b[14] = 0x2C;  // secsRemaining 300 = 0x012C
  b[15] = 0x01;
  b[16] = 0xF6;  // secondaryTime -10 = 0xFFF6
  b[17] = 0xFF;
  // teams[0] at 18
  b[18] = 7;     // teamNumber
  b[19] = 1;     // fieldPlayerColour
  b[20] = 2;     // goalkeeperColour
  b[21] = 1;     // goalkeeper
  b[22] = 3;     // score
  b[23] = 0;     // penaltyShot
  b[24] = 0x05;  // singleShots 0x0105
  b[25] = 0x01;
  b[26] = 0xB8;  // messageBudget 1208 = 0x04B8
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
  EXPECT_EQ(errorOf(parseGameControllerPacket(std::span(b.data(), 3))),
            "GameController packet has 3 bytes, expected 198");
  EXPECT_EQ(errorOf(parseGameControllerPacket(std::span(b.data(), 197))),
            "GameController packet has 197 bytes, expected 198");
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
  EXPECT_EQ(errorOf(parseGameControllerPacket(version)), "GameController packet version is 18, expected 19 or 12");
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
  b[4] = 13;
  try {
    describeGameControllerPacket(b, true);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "GameController packet version is 13, expected 19 or 12");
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
                            (static_cast<std::uint32_t>(b[at + 2]) << 16) |
                            (static_cast<std::uint32_t>(b[at + 3]) << 24);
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
  EXPECT_EQ(error(parseGameControllerReturnPacket(std::span(b.data(), 31))),
            "GameController return packet has 31 bytes, expected 32");
  b[4] = 3;
  EXPECT_EQ(error(parseGameControllerReturnPacket(b)), "GameController return packet version is 3, expected 4");
  b[0] = 'X';
  EXPECT_EQ(error(parseGameControllerReturnPacket(b)), "GameController return packet header is not 'RGrt'");
}

namespace {

// A version-12 packet (the Humanoid League's older GameController) written byte by byte at the
// offsets of its layout, independent of the builder under test.
std::vector<std::uint8_t> handMadeVersion12Packet() {
  std::vector<std::uint8_t> b(688, 0);
  b[0] = 'R', b[1] = 'G', b[2] = 'm', b[3] = 'e';
  b[4] = 12, b[5] = 0;         // version, u16
  b[6] = 9;                    // packetNumber
  b[7] = 4;                    // playersPerTeam
  b[8] = 0;                    // gameType KidSize
  b[9] = 3;                    // state playing
  b[10] = 0;                   // second half
  b[11] = 12;                  // kickOffTeam
  b[12] = 7;                   // secondaryState corner kick
  b[13] = 12, b[14] = 1;       // secondaryStateInfo: team 12, phase 1
  b[17] = 1;                   // dropInTeam
  b[18] = 0xFF, b[19] = 0xFF;  // dropInTime: none yet
  b[20] = 0x2C, b[21] = 0x01;  // secsRemaining 300
  b[22] = 0xF6, b[23] = 0xFF;  // secondaryTime -10
  // teams[0] at 24
  b[24] = 7;                     // teamNumber
  b[25] = 1;                     // fieldPlayerColour
  b[26] = 2;                     // score
  b[28] = 0x03, b[29] = 0x00;    // singleShots 3
  b[30] = 5;                     // coachSequence
  b[31] = 'g', b[32] = 'o';      // coachMessage "go"
  b[24 + 266 + 6 * 0 + 5] = 1;   // players[0].goalKeeper
  b[24 + 266 + 6 * 2] = 31;      // players[2].penalty physical contact
  b[24 + 266 + 6 * 2 + 1] = 25;  // players[2].secsTillUnpenalised
  b[24 + 266 + 6 * 2 + 3] = 1;   // players[2].yellowCards
  // teams[1] at 24 + 332 = 356
  b[356] = 12;
  b[358] = 1;                     // score
  b[356 + 266 + 6 * 10 + 4] = 1;  // players[10].redCards, the last byte of the packet but one
  return b;
}

}  // namespace

TEST(GameControllerPacketV12, HandMadePacketParsesToTheSpecifiedFields) {
  const auto b = handMadeVersion12Packet();
  EXPECT_EQ(gameControllerVersionOf(b), 12);
  const auto result = parseGameControllerPacketV12(b);
  ASSERT_TRUE(std::holds_alternative<GameControllerPacketV12>(result)) << std::get<std::string>(result);
  const auto& p = std::get<GameControllerPacketV12>(result);
  EXPECT_EQ(p.packetNumber, 9);
  EXPECT_EQ(p.state, 3);
  EXPECT_EQ(p.firstHalf, 0);
  EXPECT_EQ(p.kickOffTeam, 12);
  EXPECT_EQ(p.secondaryState, 7);
  EXPECT_EQ(p.secondaryStateInfo[0], 12);
  EXPECT_EQ(p.secondaryStateInfo[1], 1);
  EXPECT_EQ(p.dropInTeam, 1);
  EXPECT_EQ(p.dropInTime, 0xFFFF);
  EXPECT_EQ(p.secsRemaining, 300);
  EXPECT_EQ(p.secondaryTime, -10);
  EXPECT_EQ(p.teams[0].teamNumber, 7);
  EXPECT_EQ(p.teams[0].score, 2);
  EXPECT_EQ(p.teams[0].singleShots, 3);
  EXPECT_EQ(p.teams[0].coachSequence, 5);
  EXPECT_EQ(p.teams[0].coachMessage[1], 'o');
  EXPECT_EQ(p.teams[0].players[0].goalKeeper, 1);
  EXPECT_EQ(p.teams[0].players[2].penalty, 31);
  EXPECT_EQ(p.teams[0].players[2].secsTillUnpenalised, 25);
  EXPECT_EQ(p.teams[0].players[2].yellowCards, 1);
  EXPECT_EQ(p.teams[1].teamNumber, 12);
  EXPECT_EQ(p.teams[1].score, 1);
  EXPECT_EQ(p.teams[1].players[10].redCards, 1);
  // The builder writes the same bytes.
  EXPECT_EQ(buildGameControllerPacketV12(p), b);
}

TEST(GameControllerPacketV12, TheVersionFieldTellsTheLayoutsApart) {
  GameControllerPacket v19;
  v19.packetNumber = 0;  // version 19 then packet number 0 reads as the u16 19, not 12
  EXPECT_EQ(gameControllerVersionOf(buildGameControllerPacket(v19)), 19);
  v19.packetNumber = 12;
  EXPECT_EQ(gameControllerVersionOf(buildGameControllerPacket(v19)), 19);
  EXPECT_EQ(gameControllerVersionOf(buildGameControllerPacketV12({})), 12);
}

TEST(GameControllerPacketV12, RejectionsSayWhatIsWrong) {
  const auto b = handMadeVersion12Packet();
  EXPECT_EQ(std::get<std::string>(parseGameControllerPacketV12(std::span(b.data(), 687))),
            "GameController packet has 687 bytes, expected 688");
  auto header = b;
  header[0] = 'X';
  EXPECT_EQ(std::get<std::string>(parseGameControllerPacketV12(header)),
            "GameController packet header is 'XGme', expected 'RGme'");
  auto state = b;
  state[9] = 5;
  EXPECT_EQ(std::get<std::string>(parseGameControllerPacketV12(state)),
            "GameController packet state is 5, expected 0-4");
  auto secondary = b;
  secondary[12] = 10;
  EXPECT_EQ(std::get<std::string>(parseGameControllerPacketV12(secondary)),
            "GameController packet secondaryState is 10, expected 0-9");
  // describeGameControllerPacket takes either version by its version field.
  try {
    describeGameControllerPacket(std::vector<std::uint8_t>(b.begin(), b.end() - 1), false);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "GameController packet has 687 bytes, expected 688");
  }
}

TEST(GameControllerPacketV12, DescribeRendersTextAndJson) {
  const auto b = handMadeVersion12Packet();
  const std::string text = describeGameControllerPacket(b, false);
  EXPECT_NE(text.find("version 12 (Humanoid League), 688 bytes"), std::string::npos) << text;
  EXPECT_NE(text.find("secondaryState: corner kick (info 12 1 0 0)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("dropInTime: none yet\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  coach message: go\n"), std::string::npos) << text;
  EXPECT_NE(
      text.find("  player 1: penalty 0, secsTillUnpenalised 0 s, warnings 0, yellowCards 0, redCards 0, goalkeeper\n"),
      std::string::npos)
      << text;
  const auto j = nlohmann::json::parse(describeGameControllerPacket(b, true));
  EXPECT_EQ(j["version"], 12);
  EXPECT_EQ(j["state"], "playing");
  EXPECT_EQ(j["secondaryState"], "corner kick");
  EXPECT_EQ(j["teams"][0]["coachMessage"], "go");
  ASSERT_EQ(j["teams"][0]["players"].size(), 4U);
  EXPECT_EQ(j["teams"][0]["players"][2]["penalty"], 31);
  EXPECT_EQ(j["teams"][0]["players"][0]["goalKeeper"], true);
  // A coach message that is not text still prints, and as valid JSON (found by the fuzzer).
  auto binary = b;
  binary[33] = 0x9D;
  EXPECT_EQ(nlohmann::json::parse(describeGameControllerPacket(binary, true))["teams"][0]["coachMessage"], "go\\x9d");
}

TEST(GameControllerReturnPacketV2, EightBytesAsSpecified) {
  const auto bytes = buildGameControllerReturnPacketV2({7, 3, GameControllerReturnPacketV2::alive});
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin(), bytes.end()),
            (std::vector<std::uint8_t>{'R', 'G', 'r', 't', 2, 7, 3, 2}));
  const auto parsed = parseGameControllerReturnPacketV2(bytes);
  ASSERT_TRUE(std::holds_alternative<GameControllerReturnPacketV2>(parsed));
  EXPECT_EQ(std::get<GameControllerReturnPacketV2>(parsed).teamNumber, 7);
  EXPECT_EQ(std::get<GameControllerReturnPacketV2>(parsed).playerNumber, 3);
  auto bad = bytes;
  bad[7] = 5;
  EXPECT_EQ(std::get<std::string>(parseGameControllerReturnPacketV2(bad)),
            "GameController return packet message is 5, expected 0-4");
  bad = bytes;
  bad[4] = 4;
  EXPECT_EQ(std::get<std::string>(parseGameControllerReturnPacketV2(bad)),
            "GameController return packet version is 4, expected 2");
}
