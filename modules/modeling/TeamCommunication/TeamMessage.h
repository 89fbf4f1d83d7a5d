#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

/// The part of a robocup.humanoid.Message that fovea sends and reads, in SI units (the standard's
/// own: metres, radians, seconds).
struct TeamMessage {
  static constexpr std::size_t kMaxSize = 512;  ///< bytes, the league's limit per message

  enum class Team : std::uint8_t { unknown, blue, red };
  enum class State : std::uint8_t { unknown, unpenalised, penalised };

  /// A robot or obstacle the sender detected (the standard's `others`, field 8).
  struct Other {
    int playerNumber = 0;                                ///< 0: not identified (vision cannot tell which robot it is)
    Team team = Team::unknown;                           ///< unknown where vision cannot tell the jersey colour
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, field frame
    /// m^2, of the position; the standard's fmat3 carries (x, y, theta), the heading block stays
    /// zero because an obstacle's heading is not observed.
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  };

  double timestamp = 0.0;  ///< s since the Unix epoch, as the sender's clock said
  State state = State::unknown;
  int playerNumber = 0;  ///< 1-based
  Team team = Team::unknown;
  bool hasPose = false;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();            ///< x m, y m, theta rad, field frame
  Eigen::Matrix3d poseCovariance = Eigen::Matrix3d::Zero();  ///< of (x, y, theta)
  bool hasBall = false;
  Eigen::Vector2d ballPosition = Eigen::Vector2d::Zero();    ///< m, field frame
  Eigen::Vector2d ballVelocity = Eigen::Vector2d::Zero();    ///< m/s, field frame
  Eigen::Matrix2d ballCovariance = Eigen::Matrix2d::Zero();  ///< m^2, of the ball position
  std::vector<Other> others;  ///< detected robots and obstacles, nearest to the sender first
  /// s, the sender's time to the ball as the role negotiation compares it (extension field 104);
  /// negative: not sent.
  double timeToBall = -1.0;
};

/// Serialises to the standard protobuf wire format. Throws std::length_error if the result
/// would exceed TeamMessage::kMaxSize.
std::vector<std::uint8_t> encodeTeamMessage(const TeamMessage& message);

/// encodeTeamMessage() after dropping `others` from the back until the message fits
/// TeamMessage::kMaxSize (the first ones are the sender's nearest, most precise detections).
/// `sentOthers`, if given, receives how many were kept.
std::vector<std::uint8_t> encodeTeamMessageWithinLimit(const TeamMessage& message, std::size_t* sentOthers = nullptr);

/// Either the message or one line saying why the datagram is not a usable team message:
/// more than 512 bytes, not a robocup.humanoid.Message, no current_pose, a timestamp outside
/// google.protobuf.Timestamp's range, non-finite numbers or negative variances (in `others` too:
/// one bad entry rejects the message, as a corrupt sender's other numbers are not trusted either).
/// A standard message from any team decodes; fields fovea does not use are ignored.
std::variant<TeamMessage, std::string> decodeTeamMessage(std::span<const std::uint8_t> bytes);

/// Every field of a standard message as protobuf text format or as JSON (proto3 JSON mapping,
/// field names as in the .proto). Throws std::invalid_argument if the bytes are over 512 or
/// do not parse as a robocup.humanoid.Message.
std::string describeTeamMessage(const std::vector<std::uint8_t>& bytes, bool json);
