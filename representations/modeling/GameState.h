#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <cereal/types/common.hpp>

#include "fovea/Representation.h"

/// The referee's view of the game, from the GameController (Humanoid League, protocol version 19).
struct GameState {
  enum class State : std::uint8_t { initial, ready, set, playing, finished };
  enum class SetPlay : std::uint8_t { none, directFreeKick, indirectFreeKick, penaltyKick, throwIn, goalKick, cornerKick };
  enum class GamePhase : std::uint8_t { normal, penaltyShootout, extraTime, timeout };

  /// One player of the own team as the GameController sees it.
  struct Player {
    int penalty = 0;                   ///< GameController penalty code, 0 = not penalised
    double secsTillUnpenalised = 0.0;  ///< s until the penalty ends
    int warnings = 0;                  ///< number of warnings
    int cautions = 0;                  ///< number of cautions (yellow cards)

    template <class Archive>
    void serialize(Archive& ar) {
      ar(CEREAL_NVP(penalty), CEREAL_NVP(secsTillUnpenalised), CEREAL_NVP(warnings), CEREAL_NVP(cautions));
    }
  };

  State state = State::initial;
  SetPlay setPlay = SetPlay::none;
  GamePhase gamePhase = GamePhase::normal;
  bool stopped = false;         ///< true while the game clock is stopped
  bool firstHalf = true;        ///< true in the first half
  int kickingTeam = 255;        ///< team number of the team that kicks off or takes the set play, 255 = none
  bool ownTeamKicking = false;  ///< kickingTeam is the own team
  double secsRemaining = 0.0;   ///< s left in the half
  double secondaryTime = 0.0;   ///< s of the secondary clock (ready/set countdown, set play time)
  int teamNumber = 0;           ///< own team number (from the configuration)
  int playerNumber = 0;         ///< own player number (from the configuration), 0 = unknown
  int ownScore = 0;             ///< goals of the own team
  int opponentScore = 0;        ///< goals of the opponent
  int opponentTeamNumber = 0;   ///< team number of the opponent, 0 until a packet arrived
  int messageBudget = 0;        ///< team messages the own team may still send in this game
  std::vector<Player> players = std::vector<Player>(20);  ///< own team, index = player number - 1
  int ownPenalty = 0;                  ///< penalty code of this robot, 0 = not penalised
  double ownSecsTillUnpenalised = 0.0; ///< s until this robot's penalty ends
  bool penalised = false;              ///< ownPenalty != 0
  bool connected = false;              ///< a valid packet for the own team arrived within the timeout
  double timeOfLastPacket = -1.0;      ///< s, FrameInfo time of the last accepted packet, -1 = never
  std::uint64_t packetsReceived = 0;   ///< accepted packets since the start
  std::uint64_t packetsRejected = 0;   ///< datagrams rejected (header, version, size, values, other teams)
  std::string lastRejectReason;        ///< why the last datagram was rejected, empty if none was

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(state), CEREAL_NVP(setPlay), CEREAL_NVP(gamePhase), CEREAL_NVP(stopped), CEREAL_NVP(firstHalf),
       CEREAL_NVP(kickingTeam), CEREAL_NVP(ownTeamKicking), CEREAL_NVP(secsRemaining), CEREAL_NVP(secondaryTime),
       CEREAL_NVP(teamNumber), CEREAL_NVP(playerNumber), CEREAL_NVP(ownScore), CEREAL_NVP(opponentScore),
       CEREAL_NVP(opponentTeamNumber), CEREAL_NVP(messageBudget), CEREAL_NVP(players), CEREAL_NVP(ownPenalty),
       CEREAL_NVP(ownSecsTillUnpenalised), CEREAL_NVP(penalised), CEREAL_NVP(connected), CEREAL_NVP(timeOfLastPacket),
       CEREAL_NVP(packetsReceived), CEREAL_NVP(packetsRejected), CEREAL_NVP(lastRejectReason));
  }
};
FOVEA_REPRESENTATION(GameState, 2);
