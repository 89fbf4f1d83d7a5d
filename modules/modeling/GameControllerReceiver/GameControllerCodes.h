#pragma once

#include <cstdint>
#include <span>
#include <string>

// What the packet codecs of both GameController versions share: the game states' names (the same
// codes in versions 12 and 19) and the rendering of a wrong header in an error message.
namespace gamecontroller {

inline const char* stateName(int s) {
  static constexpr const char* kNames[] = {"initial", "ready", "set", "playing", "finished"};
  return kNames[s];
}

/// Appends byte `c` as itself if it is printable ASCII (but not a backslash or quote), else as \xNN.
inline void appendPrintable(std::string& out, std::uint8_t c) {
  if (c >= 0x20 && c < 0x7F && c != '\\' && c != '\'') {
    out += static_cast<char>(c);
  } else {
    static constexpr char kHex[] = "0123456789abcdef";
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 0xF];
  }
}

/// A 4-byte header as printable text, other bytes as \xNN.
inline std::string quoteHeader(std::span<const std::uint8_t> b) {
  std::string out;
  for (std::size_t i = 0; i < 4; ++i) appendPrintable(out, b[i]);
  return out;
}

}  // namespace gamecontroller
