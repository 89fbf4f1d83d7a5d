#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fovea/Representation.h"

/// The robot's role in the team, which prioritises what the gaze looks for (EntropyMapProvider).
struct RobotRole {
  enum class Role : std::uint8_t { goalie = 0, striker = 1, defender = 2 };
  Role role = Role::striker;
  double since = 0.0;  ///< s, FrameInfo time at which the current role began

  template <class Archive>
  void serialize(Archive& ar) {
    auto r = static_cast<std::uint8_t>(role);
    ar(cereal::make_nvp("role", r), CEREAL_NVP(since));
    role = r <= 2 ? static_cast<Role>(r) : Role::striker;
  }
};
FOVEA_REPRESENTATION(RobotRole, 1);

/// The role's name as configuration files spell it.
inline std::string_view roleName(RobotRole::Role role) {
  switch (role) {
    case RobotRole::Role::goalie: return "goalie";
    case RobotRole::Role::striker: return "striker";
    case RobotRole::Role::defender: return "defender";
  }
  return "striker";
}

/// The role named `name`, or empty for an unknown name.
inline std::optional<RobotRole::Role> roleFromName(std::string_view name) {
  if (name == "goalie") return RobotRole::Role::goalie;
  if (name == "striker") return RobotRole::Role::striker;
  if (name == "defender") return RobotRole::Role::defender;
  return std::nullopt;
}
