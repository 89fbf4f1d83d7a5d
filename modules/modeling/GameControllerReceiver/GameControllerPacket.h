#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

/// One decoded RoboCup GameController data packet ("RGme", Humanoid League, version 19), with
/// the wire's units and codes unchanged (seconds as integers, enums as numbers).
struct GameControllerPacket {
  static constexpr std::size_t kSize = 198;
  static constexpr std::uint8_t kVersion = 19;
  static constexpr int kMaxPlayers = 20;
  static constexpr std::uint8_t kNoKickingTeam = 255;

  struct Robot {
    std::uint8_t penalty = 0;
    std::uint8_t secsTillUnpenalised = 0;  ///< s
    std::uint8_t warnings = 0;
    std::uint8_t cautions = 0;
  };
  struct Team {
    std::uint8_t teamNumber = 0;
    std::uint8_t fieldPlayerColour = 0;
    std::uint8_t goalkeeperColour = 0;
    std::uint8_t goalkeeper = 0;  ///< player number of the goalkeeper
    std::uint8_t score = 0;
    std::uint8_t penaltyShot = 0;
    std::uint16_t singleShots = 0;  ///< bit i: penalty shot i was successful
    std::uint16_t messageBudget = 0;
    std::array<Robot, kMaxPlayers> players{};
  };

  std::uint8_t packetNumber = 0;
  std::uint8_t playersPerTeam = 4;
  std::uint8_t competitionType = 0;  ///< 0 small, 1 middle, 2 large
  std::uint8_t stopped = 0;
  std::uint8_t gamePhase = 0;  ///< 0 normal, 1 penalty shoot-out, 2 extra time, 3 timeout
  std::uint8_t state = 0;      ///< 0 initial, 1 ready, 2 set, 3 playing, 4 finished
  std::uint8_t setPlay = 0;    ///< 0 none, 1 direct/2 indirect free kick, 3 penalty, 4 throw-in, 5 goal, 6 corner kick
  std::uint8_t firstHalf = 1;
  std::uint8_t kickingTeam = kNoKickingTeam;  ///< team number, 255 = none
  std::int16_t secsRemaining = 0;             ///< s
  std::int16_t secondaryTime = 0;             ///< s
  std::array<Team, 2> teams{};
};

/// Either the packet or one line saying what is wrong with the datagram.
using GameControllerParseResult = std::variant<GameControllerPacket, std::string>;

/// Decodes a version-19 datagram. Rejects, in this order: fewer than 5 bytes, a header other than
/// "RGme", a version other than 19, a size other than 198 bytes, and out-of-range enum codes.
/// (Version 12 has a parser of its own: GameControllerPacketV12.h.)
GameControllerParseResult parseGameControllerPacket(std::span<const std::uint8_t> bytes);

/// Encodes a packet as the GameController sends it (198 bytes), for tests and scripted games.
std::vector<std::uint8_t> buildGameControllerPacket(const GameControllerPacket& packet);

/// The decoded packet, version 19 or 12 as its version field says, as text (one field per line)
/// or as a JSON object. Throws std::invalid_argument with the parse error on a bad datagram.
std::string describeGameControllerPacket(const std::vector<std::uint8_t>& bytes, bool json);
