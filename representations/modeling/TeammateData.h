#pragma once

#include <Eigen/Core>
#include <cereal/types/common.hpp>
#include <cereal/types/vector.hpp>
#include <cstdint>
#include <vector>

#include "fovea/Representation.h"

/// What teammates reported over the standard team communication, and how the link is doing.
struct TeammateData {
  /// Penalty state a teammate reports (the standard message's State).
  enum class State : std::uint8_t { unknown, unpenalised, penalised };

  /// A robot or obstacle a teammate reported having detected (the standard message's `others`).
  struct ReportedObstacle {
    int playerNumber = 0;  ///< of the detected robot if the sender knew it; 0: not identified
    /// Team of the detected robot, in the message's terms (0 unknown, 1 blue, 2 red); unknown where
    /// the sender's vision cannot tell.
    std::uint8_t team = 0;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();    ///< m, field frame
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  ///< m^2, of the position, as sent

    template <class Archive>
    void serialize(Archive& ar) {
      ar(CEREAL_NVP(playerNumber), CEREAL_NVP(team), CEREAL_NVP(position), CEREAL_NVP(covariance));
    }
  };

  /// One teammate's latest message.
  struct Teammate {
    int playerNumber = 0;  ///< 1-based player number of the sender
    State state = State::unknown;
    bool poseKnown = false;  ///< false if the message carried no position
    double x = 0.0;          ///< m, field frame
    double y = 0.0;          ///< m, field frame
    double theta = 0.0;      ///< rad, field frame
    /// Covariance of (x, y, theta) as the teammate sent it (m^2, rad^2, m*rad); zero if not sent.
    Eigen::Matrix3d poseCovariance = Eigen::Matrix3d::Zero();
    bool ballKnown = false;                                    ///< false if the message carried no ball
    Eigen::Vector2d ballPosition = Eigen::Vector2d::Zero();    ///< m, field frame
    Eigen::Vector2d ballVelocity = Eigen::Vector2d::Zero();    ///< m/s, field frame
    Eigen::Matrix2d ballCovariance = Eigen::Matrix2d::Zero();  ///< m^2, ball position covariance
    double timeOfLastMessage = 0.0;                            ///< s, FrameInfo time at which the message was received
    double age = 0.0;                                          ///< s since the message was received
    std::vector<ReportedObstacle> obstacles;                   ///< what the teammate detected, from the same message
    /// s, the teammate's time to the ball as the role negotiation compares it; negative: not sent
    double timeToBall = -1.0;

    template <class Archive>
    void serialize(Archive& ar) {
      ar(CEREAL_NVP(playerNumber), CEREAL_NVP(state), CEREAL_NVP(poseKnown), CEREAL_NVP(x), CEREAL_NVP(y),
         CEREAL_NVP(theta), CEREAL_NVP(poseCovariance), CEREAL_NVP(ballKnown), CEREAL_NVP(ballPosition),
         CEREAL_NVP(ballVelocity), CEREAL_NVP(ballCovariance), CEREAL_NVP(timeOfLastMessage), CEREAL_NVP(age),
         CEREAL_NVP(obstacles), CEREAL_NVP(timeToBall));
    }
  };

  std::vector<Teammate> teammates;     ///< sorted by player number; teammates silent too long are dropped
  int ownPlayerNumber = 0;             ///< this robot's player number (the messages' sender id)
  std::uint64_t packetsReceived = 0;   ///< accepted teammate messages since the start
  std::uint64_t packetsSent = 0;       ///< own messages sent since the start
  std::uint64_t droppedMalformed = 0;  ///< datagrams that were not a valid robocup.humanoid.Message
  std::uint64_t droppedOversized = 0;  ///< datagrams over the 512-byte message limit
  std::uint64_t droppedForeign = 0;    ///< valid messages from outside the team (other colour, bad player number)

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(teammates), CEREAL_NVP(ownPlayerNumber), CEREAL_NVP(packetsReceived), CEREAL_NVP(packetsSent),
       CEREAL_NVP(droppedMalformed), CEREAL_NVP(droppedOversized), CEREAL_NVP(droppedForeign));
  }
};
FOVEA_REPRESENTATION(TeammateData, 3);
