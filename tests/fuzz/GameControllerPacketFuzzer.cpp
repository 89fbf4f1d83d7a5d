// libFuzzer target: the GameController parsers (versions 19 and 12) never crash, and every packet
// they accept is reproduced byte for byte by the builder (every byte is a field, so nothing may be
// lost).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "GameControllerPacket.h"
#include "GameControllerPacketV12.h"
#include "GameControllerReturnPacket.h"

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
  return 0;
}
