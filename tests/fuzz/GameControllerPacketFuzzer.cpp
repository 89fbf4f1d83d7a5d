// libFuzzer target: the GameController parsers never crash, and every packet they accept is
// reproduced byte for byte by the builder (all 198 bytes are fields, so nothing may be lost).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "GameControllerPacket.h"
#include "GameControllerReturnPacket.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  const auto result = parseGameControllerPacket(bytes);
  if (const auto* packet = std::get_if<GameControllerPacket>(&result)) {
    if (buildGameControllerPacket(*packet) != bytes) __builtin_trap();
  }
  for (bool json : {false, true}) {
    try {
      describeGameControllerPacket(bytes, json);
    } catch (const std::invalid_argument&) {
      if (std::holds_alternative<GameControllerPacket>(result)) __builtin_trap();
    }
  }
  const auto answer = parseGameControllerReturnPacket(bytes);
  if (const auto* r = std::get_if<GameControllerReturnPacket>(&answer)) {
    const auto rebuilt = buildGameControllerReturnPacket(*r);
    // The fallen byte is normalised to 0/1 and NaN payloads may change; the size may not.
    if (rebuilt.size() != bytes.size()) __builtin_trap();
  }
  return 0;
}
