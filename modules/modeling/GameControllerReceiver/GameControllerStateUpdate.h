#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <variant>

#include "representations/modeling/GameState.h"

/// Reads one GameController datagram of either version (told apart by its own version field)
/// into `state`, if it is a valid packet that concerns team `teamNumber`; `playerNumber` picks the
/// own penalty. Returns the version accepted (19 or 12), or the one line saying why the datagram
/// was rejected, in which case `state` is left exactly as it was: a bad datagram (short, wrong
/// header or version, bad codes, another game) never changes what the robot believes. The
/// counters and the time of the last packet are the caller's.
std::variant<int, std::string> applyGameControllerDatagram(std::span<const std::uint8_t> bytes, int teamNumber,
                                                           int playerNumber, GameState& state);
