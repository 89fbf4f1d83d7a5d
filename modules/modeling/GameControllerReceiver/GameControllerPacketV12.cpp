#include "GameControllerPacketV12.h"

#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "GameControllerCodes.h"
#include "LittleEndian.h"

namespace {

using namespace little_endian;
using gamecontroller::quoteHeader;
using gamecontroller::stateName;
using Packet = GameControllerPacketV12;

constexpr char kHeader[4] = {'R', 'G', 'm', 'e'};
constexpr std::size_t kTeamsOffset = 24;
constexpr std::size_t kTeamSize = 332;
constexpr std::size_t kCoachOffset = 260;
constexpr std::size_t kPlayersOffset = 266;
constexpr std::size_t kRobotSize = 6;

const char* secondaryStateName(int s) {
  static constexpr const char* kNames[] = {
      "normal",       "penalty shoot-out", "overtime",  "timeout", "direct free kick", "indirect free kick",
      "penalty kick", "corner kick",       "goal kick", "throw-in"};
  return kNames[s];
}
const char* gameTypeName(int s) {
  static constexpr const char* kNames[] = {"KidSize", "AdultSize", "drop-in"};
  return s <= 2 ? kNames[s] : "unknown";
}

Packet::Robot readRobot(std::span<const std::uint8_t> b, std::size_t at) {
  return {b[at], b[at + 1], b[at + 2], b[at + 3], b[at + 4], b[at + 5]};
}
void writeRobot(std::span<std::uint8_t> b, std::size_t at, const Packet::Robot& r) {
  const std::uint8_t bytes[kRobotSize] = {r.penalty,  r.secsTillUnpenalised, r.warnings, r.yellowCards,
                                          r.redCards, r.goalKeeper};
  for (std::size_t i = 0; i < kRobotSize; ++i) b[at + i] = bytes[i];
}

// The coach message is text up to its first NUL; bytes outside printable ASCII are shown as
// \xNN, so that any message prints and is valid JSON.
std::string coachText(const Packet::Team& team) {
  std::string text;
  for (const std::uint8_t c : team.coachMessage) {
    if (c == 0) break;
    gamecontroller::appendPrintable(text, c);
  }
  return text;
}

}  // namespace

int gameControllerVersionOf(std::span<const std::uint8_t> b) {
  return b.size() >= 6 && readU16(b, 4) == Packet::kVersion ? 12 : 19;
}

GameControllerParseResultV12 parseGameControllerPacketV12(std::span<const std::uint8_t> b) {
  const std::string size = std::to_string(b.size());
  if (b.size() < 6) return "GameController packet has " + size + " bytes, expected 688";
  for (std::size_t i = 0; i < 4; ++i) {
    if (b[i] != static_cast<std::uint8_t>(kHeader[i]))
      return "GameController packet header is '" + quoteHeader(b) + "', expected 'RGme'";
  }
  if (readU16(b, 4) != Packet::kVersion)
    return "GameController packet version is " + std::to_string(readU16(b, 4)) + ", expected 12";
  if (b.size() != Packet::kSize) return "GameController packet has " + size + " bytes, expected 688";

  Packet p;
  p.packetNumber = b[6];
  p.playersPerTeam = b[7];
  p.gameType = b[8];
  p.state = b[9];
  p.firstHalf = b[10];
  p.kickOffTeam = b[11];
  p.secondaryState = b[12];
  for (std::size_t i = 0; i < 4; ++i) p.secondaryStateInfo[i] = b[13 + i];
  p.dropInTeam = b[17];
  p.dropInTime = readU16(b, 18);
  p.secsRemaining = readI16(b, 20);
  p.secondaryTime = readI16(b, 22);
  for (std::size_t t = 0; t < 2; ++t) {
    const std::size_t at = kTeamsOffset + t * kTeamSize;
    auto& team = p.teams[t];
    team.teamNumber = b[at];
    team.fieldPlayerColour = b[at + 1];
    team.score = b[at + 2];
    team.penaltyShot = b[at + 3];
    team.singleShots = readU16(b, at + 4);
    team.coachSequence = b[at + 6];
    for (std::size_t i = 0; i < Packet::kCoachMessageSize; ++i) team.coachMessage[i] = b[at + 7 + i];
    team.coach = readRobot(b, at + kCoachOffset);
    for (std::size_t r = 0; r < Packet::kMaxPlayers; ++r)
      team.players[r] = readRobot(b, at + kPlayersOffset + r * kRobotSize);
  }
  // The names are indexed by these codes, so an unknown code must never get past the parser.
  if (p.state > 4) return "GameController packet state is " + std::to_string(p.state) + ", expected 0-4";
  if (p.secondaryState > 9)
    return "GameController packet secondaryState is " + std::to_string(p.secondaryState) + ", expected 0-9";
  return p;
}

std::vector<std::uint8_t> buildGameControllerPacketV12(const GameControllerPacketV12& p) {
  std::vector<std::uint8_t> out(Packet::kSize, 0);
  std::span<std::uint8_t> b(out);
  for (std::size_t i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(kHeader[i]);
  writeU16(b, 4, Packet::kVersion);
  b[6] = p.packetNumber;
  b[7] = p.playersPerTeam;
  b[8] = p.gameType;
  b[9] = p.state;
  b[10] = p.firstHalf;
  b[11] = p.kickOffTeam;
  b[12] = p.secondaryState;
  for (std::size_t i = 0; i < 4; ++i) b[13 + i] = p.secondaryStateInfo[i];
  b[17] = p.dropInTeam;
  writeU16(b, 18, p.dropInTime);
  writeU16(b, 20, static_cast<std::uint16_t>(p.secsRemaining));
  writeU16(b, 22, static_cast<std::uint16_t>(p.secondaryTime));
  for (std::size_t t = 0; t < 2; ++t) {
    const std::size_t at = kTeamsOffset + t * kTeamSize;
    const auto& team = p.teams[t];
    b[at] = team.teamNumber;
    b[at + 1] = team.fieldPlayerColour;
    b[at + 2] = team.score;
    b[at + 3] = team.penaltyShot;
    writeU16(b, at + 4, team.singleShots);
    b[at + 6] = team.coachSequence;
    for (std::size_t i = 0; i < Packet::kCoachMessageSize; ++i) b[at + 7 + i] = team.coachMessage[i];
    writeRobot(b, at + kCoachOffset, team.coach);
    for (std::size_t r = 0; r < Packet::kMaxPlayers; ++r)
      writeRobot(b, at + kPlayersOffset + r * kRobotSize, team.players[r]);
  }
  return out;
}

std::string describeGameControllerPacketV12(const std::vector<std::uint8_t>& bytes, bool json) {
  const auto result = parseGameControllerPacketV12(bytes);
  if (const auto* error = std::get_if<std::string>(&result)) throw std::invalid_argument(*error);
  const auto& p = std::get<Packet>(result);
  // Players beyond playersPerTeam are unused slots; show them only if the count is nonsense.
  const std::size_t shown =
      p.playersPerTeam >= 1 && p.playersPerTeam <= Packet::kMaxPlayers ? p.playersPerTeam : Packet::kMaxPlayers;
  const auto robotJson = [](const Packet::Robot& r) {
    return nlohmann::ordered_json{{"penalty", r.penalty},   {"secsTillUnpenalised", r.secsTillUnpenalised},
                                  {"warnings", r.warnings}, {"yellowCards", r.yellowCards},
                                  {"redCards", r.redCards}, {"goalKeeper", r.goalKeeper != 0}};
  };
  if (json) {
    nlohmann::ordered_json j;
    j["header"] = "RGme";
    j["version"] = Packet::kVersion;
    j["packetNumber"] = p.packetNumber;
    j["playersPerTeam"] = p.playersPerTeam;
    j["gameType"] = gameTypeName(p.gameType);
    j["state"] = stateName(p.state);
    j["firstHalf"] = p.firstHalf != 0;
    j["kickOffTeam"] = p.kickOffTeam;
    j["secondaryState"] = secondaryStateName(p.secondaryState);
    j["secondaryStateInfo"] = p.secondaryStateInfo;
    j["dropInTeam"] = p.dropInTeam;
    j["dropInTime"] = p.dropInTime;
    j["secsRemaining"] = p.secsRemaining;
    j["secondaryTime"] = p.secondaryTime;
    j["teams"] = nlohmann::ordered_json::array();
    for (const auto& team : p.teams) {
      nlohmann::ordered_json t;
      t["teamNumber"] = team.teamNumber;
      t["fieldPlayerColour"] = team.fieldPlayerColour;
      t["score"] = team.score;
      t["penaltyShot"] = team.penaltyShot;
      t["singleShots"] = team.singleShots;
      t["coachSequence"] = team.coachSequence;
      t["coachMessage"] = coachText(team);
      t["coach"] = robotJson(team.coach);
      t["players"] = nlohmann::ordered_json::array();
      for (std::size_t r = 0; r < shown; ++r) {
        nlohmann::ordered_json player{{"number", r + 1}};
        player.update(robotJson(team.players[r]));
        t["players"].push_back(std::move(player));
      }
      j["teams"].push_back(std::move(t));
    }
    return j.dump(2) + "\n";
  }
  std::ostringstream out;
  out << "GameController packet RGme version 12 (Humanoid League), " << bytes.size() << " bytes\n"
      << "packetNumber: " << int{p.packetNumber} << "\n"
      << "playersPerTeam: " << int{p.playersPerTeam} << "\n"
      << "gameType: " << gameTypeName(p.gameType) << " (" << int{p.gameType} << ")\n"
      << "state: " << stateName(p.state) << "\n"
      << "firstHalf: " << (p.firstHalf ? "yes" : "no") << "\n"
      << "kickOffTeam: "
      << (p.kickOffTeam == Packet::kDropBall ? std::string("drop ball") : std::to_string(p.kickOffTeam)) << "\n"
      << "secondaryState: " << secondaryStateName(p.secondaryState) << " (info " << int{p.secondaryStateInfo[0]} << " "
      << int{p.secondaryStateInfo[1]} << " " << int{p.secondaryStateInfo[2]} << " " << int{p.secondaryStateInfo[3]}
      << ")\n"
      << "dropInTeam: " << int{p.dropInTeam} << "\n"
      << "dropInTime: " << (p.dropInTime == 0xFFFF ? std::string("none yet") : std::to_string(p.dropInTime) + " s")
      << "\n"
      << "secsRemaining: " << p.secsRemaining << " s\n"
      << "secondaryTime: " << p.secondaryTime << " s\n";
  const auto robotText = [](const Packet::Robot& r) {
    std::ostringstream s;
    s << "penalty " << int{r.penalty} << ", secsTillUnpenalised " << int{r.secsTillUnpenalised} << " s, warnings "
      << int{r.warnings} << ", yellowCards " << int{r.yellowCards} << ", redCards " << int{r.redCards}
      << (r.goalKeeper ? ", goalkeeper" : "");
    return s.str();
  };
  for (std::size_t t = 0; t < 2; ++t) {
    const auto& team = p.teams[t];
    out << "team[" << t << "]: number " << int{team.teamNumber} << ", fieldPlayerColour " << int{team.fieldPlayerColour}
        << ", score " << int{team.score} << ", penaltyShot " << int{team.penaltyShot} << ", singleShots "
        << team.singleShots << ", coachSequence " << int{team.coachSequence} << "\n";
    if (const std::string text = coachText(team); !text.empty()) out << "  coach message: " << text << "\n";
    out << "  coach: " << robotText(team.coach) << "\n";
    for (std::size_t r = 0; r < shown; ++r) out << "  player " << r + 1 << ": " << robotText(team.players[r]) << "\n";
  }
  return out.str();
}

std::array<std::uint8_t, GameControllerReturnPacketV2::kSize> buildGameControllerReturnPacketV2(
    const GameControllerReturnPacketV2& p) {
  return {'R', 'G', 'r', 't', GameControllerReturnPacketV2::kVersion, p.teamNumber, p.playerNumber, p.message};
}

std::variant<GameControllerReturnPacketV2, std::string> parseGameControllerReturnPacketV2(
    std::span<const std::uint8_t> b) {
  if (b.size() < 5 || b[0] != 'R' || b[1] != 'G' || b[2] != 'r' || b[3] != 't')
    return std::string("GameController return packet header is not 'RGrt'");
  if (b[4] != GameControllerReturnPacketV2::kVersion)
    return "GameController return packet version is " + std::to_string(b[4]) + ", expected 2";
  if (b.size() != GameControllerReturnPacketV2::kSize)
    return "GameController return packet has " + std::to_string(b.size()) + " bytes, expected 8";
  if (b[7] > GameControllerReturnPacketV2::gameInterruptionReady)
    return "GameController return packet message is " + std::to_string(b[7]) + ", expected 0-4";
  return GameControllerReturnPacketV2{b[5], b[6], b[7]};
}
