#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>

/// A robot's answer to the GameController ("RGrt", version 4), in the wire's units.
struct GameControllerReturnPacket {
  static constexpr std::size_t kSize = 32;
  static constexpr std::uint8_t kVersion = 4;

  std::uint8_t playerNumber = 0;
  std::uint8_t teamNumber = 0;
  bool fallen = false;
  std::array<float, 3> pose{};  ///< x mm, y mm, theta rad, field frame
  float ballAge = -1.0F;        ///< s since the ball was seen, -1 if never
  std::array<float, 2> ball{};  ///< mm, robot-relative
};

/// Encodes the 32 bytes of a return packet (little-endian).
std::array<std::uint8_t, GameControllerReturnPacket::kSize> buildGameControllerReturnPacket(
    const GameControllerReturnPacket& packet);

/// Decodes a return packet (what a scripted GameController receives); the error names header,
/// version or size.
std::variant<GameControllerReturnPacket, std::string> parseGameControllerReturnPacket(
    std::span<const std::uint8_t> bytes);
