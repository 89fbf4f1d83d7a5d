#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

// Explicit little-endian byte access, so that the wire layout never depends on the host's
// struct padding or byte order.
namespace little_endian {

inline std::uint16_t readU16(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}
inline std::int16_t readI16(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::int16_t>(readU16(b, at));
}
inline std::uint32_t readU32(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
         (static_cast<std::uint32_t>(b[at + 2]) << 16) | (static_cast<std::uint32_t>(b[at + 3]) << 24);
}
inline float readF32(std::span<const std::uint8_t> b, std::size_t at) { return std::bit_cast<float>(readU32(b, at)); }

inline void writeU16(std::span<std::uint8_t> b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v & 0xFF);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
inline void writeU32(std::span<std::uint8_t> b, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF);
}
inline void writeF32(std::span<std::uint8_t> b, std::size_t at, float v) {
  writeU32(b, at, std::bit_cast<std::uint32_t>(v));
}

}  // namespace little_endian
