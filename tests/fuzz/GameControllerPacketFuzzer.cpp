// libFuzzer target: the GameController parsers (versions 19 and 12) never crash, and every packet
// they accept is reproduced byte for byte by the builder (every byte is a field, so nothing may be
// lost). A datagram the receiver rejects (short, wrong header or version, bad codes, another team)
// leaves the robot's GameState exactly as it was, whichever version the robot heard last.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "GameControllerPacket.h"
#include "GameControllerPacketV12.h"
#include "GameControllerReturnPacket.h"
#include "GameControllerStateUpdate.h"

namespace {

std::string bytesOf(const GameState& state) {
  std::ostringstream out;
  {
    cereal::BinaryOutputArchive ar(out);
    ar(const_cast<GameState&>(state));
  }
  return out.str();
}

/// A robot of team 1, player 2, that heard a valid packet of `version` (playing, one penalty).
GameState heardVersion(int version) {
  GameState state;
  std::vector<std::uint8_t> bytes;
  if (version == 12) {
    GameControllerPacketV12 p;
    p.state = 3;
    p.teams[0].teamNumber = 1;
    p.teams[1].teamNumber = 2;
    p.teams[0].players[1].penalty = 30;
    bytes = buildGameControllerPacketV12(p);
  } else {
    GameControllerPacket p;
    p.state = 3;
    p.teams[0].teamNumber = 2;
    p.teams[1].teamNumber = 1;
    p.teams[1].players[1].penalty = 4;
    bytes = buildGameControllerPacket(p);
  }
  if (!std::holds_alternative<int>(applyGameControllerDatagram(bytes, 1, 2, state))) __builtin_trap();
  return state;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  const auto result = parseGameControllerPacket(bytes);
  if (const auto* packet = std::get_if<GameControllerPacket>(&result)) {
    if (buildGameControllerPacket(*packet) != bytes) __builtin_trap();
  }
  const auto v12 = parseGameControllerPacketV12(bytes);
  if (const auto* packet = std::get_if<GameControllerPacketV12>(&v12)) {
    if (buildGameControllerPacketV12(*packet) != bytes) __builtin_trap();
  }
  const bool accepted = std::holds_alternative<GameControllerPacket>(result) ||
                        std::holds_alternative<GameControllerPacketV12>(v12);
  for (bool json : {false, true}) {
    try {
      describeGameControllerPacket(bytes, json);
    } catch (const std::invalid_argument&) {
      if (accepted) __builtin_trap();
    }
  }
  const auto answerV2 = parseGameControllerReturnPacketV2(bytes);
  if (const auto* r = std::get_if<GameControllerReturnPacketV2>(&answerV2)) {
    const auto rebuilt = buildGameControllerReturnPacketV2(*r);
    if (std::vector<std::uint8_t>(rebuilt.begin(), rebuilt.end()) != bytes) __builtin_trap();
  }
  const auto answer = parseGameControllerReturnPacket(bytes);
  if (const auto* r = std::get_if<GameControllerReturnPacket>(&answer)) {
    const auto rebuilt = buildGameControllerReturnPacket(*r);
    // The fallen byte is normalised to 0/1 and NaN payloads may change; the size may not.
    if (rebuilt.size() != bytes.size()) __builtin_trap();
  }
  static const GameState kHeard[] = {heardVersion(19), heardVersion(12)};
  for (const GameState& heard : kHeard) {
    GameState state = heard;
    const auto applied = applyGameControllerDatagram(bytes, 1, 2, state);
    if (std::holds_alternative<std::string>(applied)) {
      if (bytesOf(state) != bytesOf(heard)) __builtin_trap();
    } else if (!accepted) {
      __builtin_trap();
    }
  }
  return 0;
}
