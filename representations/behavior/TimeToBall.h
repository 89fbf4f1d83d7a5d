#pragma once

#include "fovea/Representation.h"

/// This robot's estimate of the time it needs to reach the ball, which the team's robots compare
/// to agree on who strikes (RoleProvider) and send to each other (TeamCommunication).
struct TimeToBall {
  bool valid = false;    ///< false: no estimate (no valid ball, penalised, or the goalie)
  double seconds = 0.0;  ///< s: walk along the path (or straight) plus turning plus ball uncertainty
  /// s, what the robots compare and send: `seconds` less the striker's bonus while this robot is
  /// the striker, so that every robot decides on the same numbers and the role does not flicker.
  double negotiated = 0.0;

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(valid), CEREAL_NVP(seconds), CEREAL_NVP(negotiated));
  }
};
FOVEA_REPRESENTATION(TimeToBall, 1);
