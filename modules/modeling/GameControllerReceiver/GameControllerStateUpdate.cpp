#include "GameControllerStateUpdate.h"

#include "GameControllerPacket.h"
#include "GameControllerPacketV12.h"

namespace {

// The version-12 packet in version 19's terms, which GameState speaks: its secondary state is
// either a game phase or a set play, whose team is in secondaryStateInfo[0]. Version 12 has no
// clock-stopped flag and no message budget; they stay false and 0.
GameControllerPacket fromVersion12(const GameControllerPacketV12& v12) {
  GameControllerPacket p;
  p.packetNumber = v12.packetNumber;
  p.playersPerTeam = v12.playersPerTeam;
  p.state = v12.state;
  p.firstHalf = v12.firstHalf;
  p.kickingTeam = v12.kickOffTeam;
  p.secsRemaining = v12.secsRemaining;
  p.secondaryTime = v12.secondaryTime;
  if (v12.secondaryState <= 3) {
    p.gamePhase = v12.secondaryState;  // normal, penalty shoot-out, overtime (extra time), timeout
  } else {
    // 4 direct free kick, 5 indirect free kick, 6 penalty kick, 7 corner kick, 8 goal kick, 9 throw-in
    static constexpr std::uint8_t kSetPlay[] = {1, 2, 3, 6, 5, 4};
    p.setPlay = kSetPlay[v12.secondaryState - 4];
    p.kickingTeam = v12.secondaryStateInfo[0];
  }
  for (std::size_t t = 0; t < 2; ++t) {
    const auto& from = v12.teams[t];
    auto& to = p.teams[t];
    to.teamNumber = from.teamNumber;
    to.fieldPlayerColour = from.fieldPlayerColour;
    to.score = from.score;
    to.penaltyShot = from.penaltyShot;
    to.singleShots = from.singleShots;
    for (std::size_t r = 0; r < GameControllerPacketV12::kMaxPlayers; ++r) {
      const auto& robot = from.players[r];
      to.players[r] = {robot.penalty, robot.secsTillUnpenalised, robot.warnings, robot.yellowCards};
      if (robot.goalKeeper) to.goalkeeper = static_cast<std::uint8_t>(r + 1);
    }
  }
  return p;
}

}  // namespace

std::variant<int, std::string> applyGameControllerDatagram(std::span<const std::uint8_t> bytes, int teamNumber,
                                                           int playerNumber, GameState& state) {
  const int version = gameControllerVersionOf(bytes);
  GameControllerPacket p;
  if (version == GameControllerPacketV12::kVersion) {
    auto result = parseGameControllerPacketV12(bytes);
    if (auto* error = std::get_if<std::string>(&result)) return std::move(*error);
    p = fromVersion12(std::get<GameControllerPacketV12>(result));
  } else {
    auto result = parseGameControllerPacket(bytes);
    if (auto* error = std::get_if<std::string>(&result)) return std::move(*error);
    p = std::get<GameControllerPacket>(result);
  }
  int own = -1;
  for (int t = 0; t < 2; ++t)
    if (p.teams[t].teamNumber == teamNumber) own = t;
  if (own < 0) {
    return "GameController packet is for teams " + std::to_string(p.teams[0].teamNumber) + " and " +
           std::to_string(p.teams[1].teamNumber) + ", not team " + std::to_string(teamNumber);
  }
  const auto& team = p.teams[own];
  const auto& opponent = p.teams[1 - own];
  state.state = static_cast<GameState::State>(p.state);
  state.setPlay = static_cast<GameState::SetPlay>(p.setPlay);
  state.gamePhase = static_cast<GameState::GamePhase>(p.gamePhase);
  state.stopped = p.stopped != 0;
  state.firstHalf = p.firstHalf != 0;
  state.kickingTeam = p.kickingTeam;
  state.ownTeamKicking = p.kickingTeam == teamNumber;
  state.secsRemaining = p.secsRemaining;
  state.secondaryTime = p.secondaryTime;
  state.ownScore = team.score;
  state.opponentScore = opponent.score;
  state.opponentTeamNumber = opponent.teamNumber;
  state.messageBudget = team.messageBudget;
  state.players.resize(GameControllerPacket::kMaxPlayers);
  for (std::size_t r = 0; r < GameControllerPacket::kMaxPlayers; ++r) {
    const auto& robot = team.players[r];
    state.players[r] = {robot.penalty, static_cast<double>(robot.secsTillUnpenalised), robot.warnings, robot.cautions};
  }
  const auto& self = state.players[static_cast<std::size_t>(playerNumber - 1)];
  state.ownPenalty = self.penalty;
  state.ownSecsTillUnpenalised = self.secsTillUnpenalised;
  state.penalised = self.penalty != 0;
  return version;
}
