#include "GameControllerReturnPacket.h"

#include "LittleEndian.h"

namespace {
constexpr char kHeader[4] = {'R', 'G', 'r', 't'};
}

std::array<std::uint8_t, GameControllerReturnPacket::kSize> buildGameControllerReturnPacket(
    const GameControllerReturnPacket& p) {
  using namespace little_endian;
  std::array<std::uint8_t, GameControllerReturnPacket::kSize> out{};
  std::span<std::uint8_t> b(out);
  for (std::size_t i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(kHeader[i]);
  b[4] = GameControllerReturnPacket::kVersion;
  b[5] = p.playerNumber;
  b[6] = p.teamNumber;
  b[7] = p.fallen ? 1 : 0;
  for (std::size_t i = 0; i < 3; ++i) writeF32(b, 8 + 4 * i, p.pose[i]);
  writeF32(b, 20, p.ballAge);
  for (std::size_t i = 0; i < 2; ++i) writeF32(b, 24 + 4 * i, p.ball[i]);
  return out;
}

std::variant<GameControllerReturnPacket, std::string> parseGameControllerReturnPacket(std::span<const std::uint8_t> b) {
  using namespace little_endian;
  if (b.size() < 5 || b[0] != 'R' || b[1] != 'G' || b[2] != 'r' || b[3] != 't') {
    return std::string("GameController return packet header is not 'RGrt'");
  }
  if (b[4] != GameControllerReturnPacket::kVersion) {
    return "GameController return packet version is " + std::to_string(b[4]) + ", expected 4";
  }
  if (b.size() != GameControllerReturnPacket::kSize) {
    return "GameController return packet has " + std::to_string(b.size()) + " bytes, expected 32";
  }
  GameControllerReturnPacket p;
  p.playerNumber = b[5];
  p.teamNumber = b[6];
  p.fallen = b[7] != 0;
  for (std::size_t i = 0; i < 3; ++i) p.pose[i] = readF32(b, 8 + 4 * i);
  p.ballAge = readF32(b, 20);
  for (std::size_t i = 0; i < 2; ++i) p.ball[i] = readF32(b, 24 + 4 * i);
  return p;
}
