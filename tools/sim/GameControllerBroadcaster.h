#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Scenario.h"
#include "fovea/net/UdpSocket.h"

namespace fovea {

/// The simulator's GameController: plays the scenario's `gameController:` events and the
/// referee's own part of the rules (after a goal: ready, then set with the ball on the centre
/// mark, then playing), and broadcasts the state as real packets of version 19 or 12 over UDP on
/// loopback, twice a second and at every change, as the RoboCup GameController does. It hears
/// its own broadcasts and the robots' return packets and keeps a record of both.
///
/// Determinism: after each broadcast it waits until its own copy has arrived. The kernel delivers
/// one broadcast to every socket bound to the port in the same pass, so when it returns every
/// robot's receiver holds the packet, and a robot's cycle always sees the packets sent before it.
class GameControllerBroadcaster {
 public:
  /// One datagram heard on loopback.
  struct Record {
    double time = 0.0;          ///< s, simulation time at which it was heard
    bool returnPacket = false;  ///< a robot's answer; else the GameController's own packet
    std::vector<std::uint8_t> bytes;
  };

  /// Sends to `address`:`port` (a broadcast address) and hears return packets on 127.0.0.1:`returnPort`.
  /// Throws std::invalid_argument when a socket cannot be bound.
  GameControllerBroadcaster(const ScenarioGameController& setup, const std::string& address, int port, int returnPort);

  /// Applies the events and the referee's transitions due at `time` (s), broadcasts if a packet
  /// is due, and collects the return packets that arrived.
  void update(double time);
  /// The ball crossed a goal line between the posts at `time`; `ownTeamScored` if it was the
  /// opponent goal. Counts only while playing; then the state goes to ready with the kick-off for
  /// the team that conceded. Returns whether it counted.
  bool goal(bool ownTeamScored, double time);

  int state() const { return state_; }  ///< 0 initial .. 4 finished
  int ownScore() const { return score_[0]; }
  int opponentScore() const { return score_[1]; }
  /// True once after the referee's set following a goal: the simulator puts the ball on the centre mark.
  bool takeBallPlacement();
  /// s of the first change to playing, or empty before it.
  std::optional<double> playingSince() const { return playingSince_; }
  const std::vector<Record>& records() const { return records_; }
  std::uint64_t packetsSent() const { return packetsSent_; }

  /// Writes every record as its own file, `NNNNN-gamecontroller.bin` or `NNNNN-return.bin`, into
  /// `directory` (created), with `index.csv` (time, kind, file, bytes), so that
  /// `fovea inspect gamecontroller` decodes each packet.
  void writeRecords(const std::filesystem::path& directory) const;

 private:
  std::vector<std::uint8_t> packet(double time) const;
  void broadcast(double time);
  void drain(double time);

  ScenarioGameController setup_;
  std::unique_ptr<UdpSocket> sender_;
  std::unique_ptr<UdpSocket> listener_;  ///< hears the own broadcasts, as the robots do
  std::unique_ptr<UdpSocket> returns_;
  UdpEndpoint destination_;
  std::size_t nextEvent_ = 0;
  int state_ = 0;
  std::string kickOff_;                         ///< "own", "opponent" or empty
  std::vector<std::pair<int, int>> penalties_;  ///< own player number, penalty code
  int score_[2] = {0, 0};                       ///< own, opponent
  std::optional<double> setAt_;                 ///< the referee's set after a goal
  std::optional<double> playAt_;                ///< and its playing
  double stateSince_ = 0.0;
  bool placeBall_ = false;
  std::optional<double> playingSince_;
  double lastSend_ = -1e9;
  int sentState_ = -1;
  std::uint8_t packetNumber_ = 0;
  std::uint64_t packetsSent_ = 0;
  std::vector<Record> records_;
};

}  // namespace fovea
