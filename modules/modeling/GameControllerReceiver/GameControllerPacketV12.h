#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

/// One decoded packet of the Humanoid League's older GameController ("RGme", version 12, 688
/// bytes), which many teams still run, with the wire's units and codes unchanged. It comes on the
/// same port with the same header as version 19; gameControllerVersionOf() tells them apart.
struct GameControllerPacketV12 {
  static constexpr std::size_t kSize = 688;
  static constexpr std::uint16_t kVersion = 12;
  static constexpr int kMaxPlayers = 11;
  static constexpr std::size_t kCoachMessageSize = 253;
  static constexpr std::uint8_t kDropBall = 255;

  struct Robot {
    std::uint8_t penalty = 0;              ///< 0 none, 14 substitute, 30-35 the league's penalties, 255 unknown
    std::uint8_t secsTillUnpenalised = 0;  ///< s
    std::uint8_t warnings = 0;
    std::uint8_t yellowCards = 0;
    std::uint8_t redCards = 0;
    std::uint8_t goalKeeper = 0;  ///< 1 if this robot is the goalkeeper
  };
  struct Team {
    std::uint8_t teamNumber = 0;
    std::uint8_t fieldPlayerColour = 0;
    std::uint8_t score = 0;
    std::uint8_t penaltyShot = 0;
    std::uint16_t singleShots = 0;  ///< bit i: penalty shot i was successful
    std::uint8_t coachSequence = 0;
    std::array<std::uint8_t, kCoachMessageSize> coachMessage{};
    Robot coach;
    std::array<Robot, kMaxPlayers> players{};
  };

  std::uint8_t packetNumber = 0;
  std::uint8_t playersPerTeam = 4;
  std::uint8_t gameType = 0;  ///< 0 KidSize, 1 AdultSize, 2 drop-in
  std::uint8_t state = 0;     ///< 0 initial, 1 ready, 2 set, 3 playing, 4 finished
  std::uint8_t firstHalf = 1;
  std::uint8_t kickOffTeam = kDropBall;  ///< team number, 255 = drop ball
  /// 0 normal, 1 penalty shoot-out, 2 overtime, 3 timeout, 4 direct free kick, 5 indirect free
  /// kick, 6 penalty kick, 7 corner kick, 8 goal kick, 9 throw-in
  std::uint8_t secondaryState = 0;
  std::array<std::uint8_t, 4> secondaryStateInfo{};  ///< team number, phase, 0, 0
  std::uint8_t dropInTeam = 0;
  std::uint16_t dropInTime = 0xFFFF;  ///< s since the last drop-in, 0xffff before the first
  std::int16_t secsRemaining = 0;     ///< s
  std::int16_t secondaryTime = 0;     ///< s
  std::array<Team, 2> teams{};
};

/// The layout a datagram claims by its version field: 12 if the u16 at offset 4 is 12, else 19
/// (whose parser then says what else is wrong). The header is not checked here.
int gameControllerVersionOf(std::span<const std::uint8_t> bytes);

/// Either the packet or one line saying what is wrong with the datagram.
using GameControllerParseResultV12 = std::variant<GameControllerPacketV12, std::string>;

/// Decodes a version-12 datagram. Rejects, in this order: fewer than 6 bytes, a header other than
/// "RGme", a version other than 12, a size other than 688 bytes, and out-of-range codes.
GameControllerParseResultV12 parseGameControllerPacketV12(std::span<const std::uint8_t> bytes);

/// Encodes a packet as the Humanoid League's GameController sends it (688 bytes).
std::vector<std::uint8_t> buildGameControllerPacketV12(const GameControllerPacketV12& packet);

/// The decoded packet as text (one field per line) or as a JSON object. Throws
/// std::invalid_argument with the parse error on a bad datagram.
std::string describeGameControllerPacketV12(const std::vector<std::uint8_t>& bytes, bool json);

/// A robot's answer to the version-12 GameController ("RGrt", version 2, 8 bytes).
struct GameControllerReturnPacketV2 {
  static constexpr std::size_t kSize = 8;
  static constexpr std::uint8_t kVersion = 2;
  enum Message : std::uint8_t { manualPenalise, manualUnpenalise, alive, goalkeeper, gameInterruptionReady };

  std::uint8_t teamNumber = 0;
  std::uint8_t playerNumber = 0;
  std::uint8_t message = alive;
};

std::array<std::uint8_t, GameControllerReturnPacketV2::kSize> buildGameControllerReturnPacketV2(
    const GameControllerReturnPacketV2& packet);

/// Decodes a version-2 return packet; the error names header, version, size or message code.
std::variant<GameControllerReturnPacketV2, std::string> parseGameControllerReturnPacketV2(
    std::span<const std::uint8_t> bytes);
