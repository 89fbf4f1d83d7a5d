#include "GameControllerPacket.h"

#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "GameControllerCodes.h"
#include "GameControllerPacketV12.h"
#include "LittleEndian.h"

namespace {

using namespace little_endian;
using gamecontroller::quoteHeader;
using gamecontroller::stateName;

constexpr char kHeader[4] = {'R', 'G', 'm', 'e'};
constexpr std::size_t kTeamsOffset = 18;
constexpr std::size_t kTeamSize = 90;
constexpr std::size_t kPlayersOffset = 10;
constexpr std::size_t kRobotSize = 4;

const char* setPlayName(int s) {
  static constexpr const char* kNames[] = {"none",     "direct free kick", "indirect free kick", "penalty kick",
                                           "throw-in", "goal kick",        "corner kick"};
  return kNames[s];
}
const char* gamePhaseName(int s) {
  static constexpr const char* kNames[] = {"normal", "penalty shoot-out", "extra time", "timeout"};
  return kNames[s];
}
const char* competitionTypeName(int s) {
  static constexpr const char* kNames[] = {"small", "middle", "large"};
  return s <= 2 ? kNames[s] : "unknown";
}

}  // namespace

GameControllerParseResult parseGameControllerPacket(std::span<const std::uint8_t> b) {
  const std::string size = std::to_string(b.size());
  const std::string expected = std::to_string(GameControllerPacket::kSize);
  if (b.size() < 5) return "GameController packet has " + size + " bytes, expected " + expected;
  for (std::size_t i = 0; i < 4; ++i) {
    if (b[i] != static_cast<std::uint8_t>(kHeader[i])) {
      return "GameController packet header is '" + quoteHeader(b) + "', expected 'RGme'";
    }
  }
  if (b[4] != GameControllerPacket::kVersion) {
    return "GameController packet version is " + std::to_string(b[4]) + ", expected 19 or 12";
  }
  if (b.size() != GameControllerPacket::kSize)
    return "GameController packet has " + size + " bytes, expected " + expected;

  GameControllerPacket p;
  p.packetNumber = b[5];
  p.playersPerTeam = b[6];
  p.competitionType = b[7];
  p.stopped = b[8];
  p.gamePhase = b[9];
  p.state = b[10];
  p.setPlay = b[11];
  p.firstHalf = b[12];
  p.kickingTeam = b[13];
  p.secsRemaining = readI16(b, 14);
  p.secondaryTime = readI16(b, 16);
  for (std::size_t t = 0; t < 2; ++t) {
    const std::size_t at = kTeamsOffset + t * kTeamSize;
    auto& team = p.teams[t];
    team.teamNumber = b[at];
    team.fieldPlayerColour = b[at + 1];
    team.goalkeeperColour = b[at + 2];
    team.goalkeeper = b[at + 3];
    team.score = b[at + 4];
    team.penaltyShot = b[at + 5];
    team.singleShots = readU16(b, at + 6);
    team.messageBudget = readU16(b, at + 8);
    for (std::size_t r = 0; r < GameControllerPacket::kMaxPlayers; ++r) {
      const std::size_t ra = at + kPlayersOffset + r * kRobotSize;
      team.players[r] = {b[ra], b[ra + 1], b[ra + 2], b[ra + 3]};
    }
  }
  // The names are indexed by these codes, so an unknown code must never get past the parser.
  if (p.state > 4) return "GameController packet state is " + std::to_string(p.state) + ", expected 0-4";
  if (p.setPlay > 6) return "GameController packet setPlay is " + std::to_string(p.setPlay) + ", expected 0-6";
  if (p.gamePhase > 3) return "GameController packet gamePhase is " + std::to_string(p.gamePhase) + ", expected 0-3";
  return p;
}

std::vector<std::uint8_t> buildGameControllerPacket(const GameControllerPacket& p) {
  std::vector<std::uint8_t> out(GameControllerPacket::kSize, 0);
  std::span<std::uint8_t> b(out);
  for (std::size_t i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(kHeader[i]);
  b[4] = GameControllerPacket::kVersion;
  b[5] = p.packetNumber;
  b[6] = p.playersPerTeam;
  b[7] = p.competitionType;
  b[8] = p.stopped;
  b[9] = p.gamePhase;
  b[10] = p.state;
  b[11] = p.setPlay;
  b[12] = p.firstHalf;
  b[13] = p.kickingTeam;
  writeU16(b, 14, static_cast<std::uint16_t>(p.secsRemaining));
  writeU16(b, 16, static_cast<std::uint16_t>(p.secondaryTime));
  for (std::size_t t = 0; t < 2; ++t) {
    const std::size_t at = kTeamsOffset + t * kTeamSize;
    const auto& team = p.teams[t];
    b[at] = team.teamNumber;
    b[at + 1] = team.fieldPlayerColour;
    b[at + 2] = team.goalkeeperColour;
    b[at + 3] = team.goalkeeper;
    b[at + 4] = team.score;
    b[at + 5] = team.penaltyShot;
    writeU16(b, at + 6, team.singleShots);
    writeU16(b, at + 8, team.messageBudget);
    for (std::size_t r = 0; r < GameControllerPacket::kMaxPlayers; ++r) {
      const std::size_t ra = at + kPlayersOffset + r * kRobotSize;
      const auto& robot = team.players[r];
      b[ra] = robot.penalty;
      b[ra + 1] = robot.secsTillUnpenalised;
      b[ra + 2] = robot.warnings;
      b[ra + 3] = robot.cautions;
    }
  }
  return out;
}

std::string describeGameControllerPacket(const std::vector<std::uint8_t>& bytes, bool json) {
  if (gameControllerVersionOf(bytes) == GameControllerPacketV12::kVersion)
    return describeGameControllerPacketV12(bytes, json);
  const auto result = parseGameControllerPacket(bytes);
  if (const auto* error = std::get_if<std::string>(&result)) throw std::invalid_argument(*error);
  const auto& p = std::get<GameControllerPacket>(result);
  // Players beyond playersPerTeam are unused slots; show them only if the count is nonsense.
  const std::size_t shown = p.playersPerTeam >= 1 && p.playersPerTeam <= GameControllerPacket::kMaxPlayers
                                ? p.playersPerTeam
                                : GameControllerPacket::kMaxPlayers;
  if (json) {
    nlohmann::ordered_json j;
    j["header"] = "RGme";
    j["version"] = GameControllerPacket::kVersion;
    j["packetNumber"] = p.packetNumber;
    j["playersPerTeam"] = p.playersPerTeam;
    j["competitionType"] = competitionTypeName(p.competitionType);
    j["stopped"] = p.stopped != 0;
    j["gamePhase"] = gamePhaseName(p.gamePhase);
    j["state"] = stateName(p.state);
    j["setPlay"] = setPlayName(p.setPlay);
    j["firstHalf"] = p.firstHalf != 0;
    j["kickingTeam"] = p.kickingTeam;
    j["secsRemaining"] = p.secsRemaining;
    j["secondaryTime"] = p.secondaryTime;
    j["teams"] = nlohmann::ordered_json::array();
    for (const auto& team : p.teams) {
      nlohmann::ordered_json t;
      t["teamNumber"] = team.teamNumber;
      t["fieldPlayerColour"] = team.fieldPlayerColour;
      t["goalkeeperColour"] = team.goalkeeperColour;
      t["goalkeeper"] = team.goalkeeper;
      t["score"] = team.score;
      t["penaltyShot"] = team.penaltyShot;
      t["singleShots"] = team.singleShots;
      t["messageBudget"] = team.messageBudget;
      t["players"] = nlohmann::ordered_json::array();
      for (std::size_t r = 0; r < shown; ++r) {
        const auto& robot = team.players[r];
        t["players"].push_back({{"number", r + 1},
                                {"penalty", robot.penalty},
                                {"secsTillUnpenalised", robot.secsTillUnpenalised},
                                {"warnings", robot.warnings},
                                {"cautions", robot.cautions}});
      }
      j["teams"].push_back(std::move(t));
    }
    return j.dump(2) + "\n";
  }
  std::ostringstream out;
  out << "GameController packet RGme version 19, " << bytes.size() << " bytes\n"
      << "packetNumber: " << int{p.packetNumber} << "\n"
      << "playersPerTeam: " << int{p.playersPerTeam} << "\n"
      << "competitionType: " << competitionTypeName(p.competitionType) << " (" << int{p.competitionType} << ")\n"
      << "stopped: " << (p.stopped ? "yes" : "no") << "\n"
      << "gamePhase: " << gamePhaseName(p.gamePhase) << "\n"
      << "state: " << stateName(p.state) << "\n"
      << "setPlay: " << setPlayName(p.setPlay) << "\n"
      << "firstHalf: " << (p.firstHalf ? "yes" : "no") << "\n"
      << "kickingTeam: "
      << (p.kickingTeam == GameControllerPacket::kNoKickingTeam ? std::string("none") : std::to_string(p.kickingTeam))
      << "\n"
      << "secsRemaining: " << p.secsRemaining << " s\n"
      << "secondaryTime: " << p.secondaryTime << " s\n";
  for (std::size_t t = 0; t < 2; ++t) {
    const auto& team = p.teams[t];
    out << "team[" << t << "]: number " << int{team.teamNumber} << ", fieldPlayerColour " << int{team.fieldPlayerColour}
        << ", goalkeeperColour " << int{team.goalkeeperColour} << ", goalkeeper " << int{team.goalkeeper} << ", score "
        << int{team.score} << ", penaltyShot " << int{team.penaltyShot} << ", singleShots " << team.singleShots
        << ", messageBudget " << team.messageBudget << "\n";
    for (std::size_t r = 0; r < shown; ++r) {
      const auto& robot = team.players[r];
      out << "  player " << r + 1 << ": penalty " << int{robot.penalty} << ", secsTillUnpenalised "
          << int{robot.secsTillUnpenalised} << " s, warnings " << int{robot.warnings} << ", cautions "
          << int{robot.cautions} << "\n";
    }
  }
  return out.str();
}
