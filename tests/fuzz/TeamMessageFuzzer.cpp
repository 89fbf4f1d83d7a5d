// libFuzzer target: the team-message decoder and inspector never crash, and whatever the
// decoder accepts can be sent again and decoded again.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "TeamMessage.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  const auto result = decodeTeamMessage(bytes);
  if (const auto* message = std::get_if<TeamMessage>(&result)) {
    if (!std::holds_alternative<TeamMessage>(decodeTeamMessage(encodeTeamMessage(*message)))) __builtin_trap();
  }
  for (bool json : {false, true}) {
    try {
      describeTeamMessage(bytes, json);
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
