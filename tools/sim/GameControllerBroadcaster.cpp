#include "GameControllerBroadcaster.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "GameControllerPacket.h"
#include "GameControllerPacketV12.h"

namespace fovea {

namespace {

constexpr double kSendInterval = 0.5;  // s: the GameController's 2 Hz
constexpr double kHalf = 600.0;        // s: a half's length, for the packets' clock
// How long to wait for the own copy of a broadcast: loopback delivers within microseconds; the
// bound only keeps a broken network setup from hanging the run.
constexpr auto kDeliveryWait = std::chrono::milliseconds(500);
constexpr std::size_t kBufferSize = 2048;

}  // namespace

GameControllerBroadcaster::GameControllerBroadcaster(const ScenarioGameController& setup, const std::string& address,
                                                     int port, int returnPort)
    : setup_(setup) {
  destination_ = UdpEndpoint::parse("GameController address", address, port);
  sender_ = std::make_unique<UdpSocket>(UdpEndpoint::parse("GameController sender", "127.0.0.1", 0), true);
  listener_ = std::make_unique<UdpSocket>(destination_, false);
  returns_ = std::make_unique<UdpSocket>(UdpEndpoint::parse("GameController return", "127.0.0.1", returnPort), false);
}

std::vector<std::uint8_t> GameControllerBroadcaster::packet(double time) const {
  const int teams[2] = {setup_.ownTeam, setup_.opponentTeam};
  const int kicking = kickOff_ == "own" ? setup_.ownTeam : kickOff_ == "opponent" ? setup_.opponentTeam : 255;
  // The secondary clock counts down the referee's ready and set; the rules' 45 s for a scripted ready.
  double secondary = 0.0;
  if (state_ == 1) secondary = setAt_ ? *setAt_ - time : std::max(0.0, 45.0 - (time - stateSince_));
  const auto secsRemaining = static_cast<std::int16_t>(std::max(0.0, kHalf - time));
  if (setup_.version == 12) {
    GameControllerPacketV12 p;
    p.packetNumber = packetNumber_;
    p.playersPerTeam = static_cast<std::uint8_t>(setup_.playersPerTeam);
    p.state = static_cast<std::uint8_t>(state_);
    p.kickOffTeam = static_cast<std::uint8_t>(kicking);
    p.secsRemaining = secsRemaining;
    p.secondaryTime = static_cast<std::int16_t>(secondary);
    for (int t = 0; t < 2; ++t) {
      p.teams[t].teamNumber = static_cast<std::uint8_t>(teams[t]);
      p.teams[t].fieldPlayerColour = static_cast<std::uint8_t>(t);
      p.teams[t].score = static_cast<std::uint8_t>(score_[t]);
    }
    p.teams[0].players[0].goalKeeper = 1;
    for (const auto& [player, penalty] : penalties_)
      p.teams[0].players[static_cast<std::size_t>(player - 1)].penalty = static_cast<std::uint8_t>(penalty);
    return buildGameControllerPacketV12(p);
  }
  GameControllerPacket p;
  p.packetNumber = packetNumber_;
  p.playersPerTeam = static_cast<std::uint8_t>(setup_.playersPerTeam);
  p.state = static_cast<std::uint8_t>(state_);
  p.kickingTeam = static_cast<std::uint8_t>(kicking);
  p.secsRemaining = secsRemaining;
  p.secondaryTime = static_cast<std::int16_t>(secondary);
  for (int t = 0; t < 2; ++t) {
    p.teams[t].teamNumber = static_cast<std::uint8_t>(teams[t]);
    p.teams[t].fieldPlayerColour = static_cast<std::uint8_t>(t);
    p.teams[t].goalkeeper = 1;
    p.teams[t].score = static_cast<std::uint8_t>(score_[t]);
    p.teams[t].messageBudget = 1200;
  }
  for (const auto& [player, penalty] : penalties_)
    p.teams[0].players[static_cast<std::size_t>(player - 1)].penalty = static_cast<std::uint8_t>(penalty);
  return buildGameControllerPacket(p);
}

void GameControllerBroadcaster::update(double time) {
  bool changed = false;
  auto enter = [&](int state) {
    if (state != state_) stateSince_ = time;
    state_ = state;
    changed = true;
  };
  while (nextEvent_ < setup_.events.size() && setup_.events[nextEvent_].time <= time) {
    const GameControllerEvent& e = setup_.events[nextEvent_++];
    enter(e.state);
    kickOff_ = e.kickOff;
    penalties_ = e.penalties;
    // A scripted state overrides the referee's own sequence after a goal.
    setAt_.reset();
    playAt_.reset();
  }
  if (setAt_ && time >= *setAt_) {
    enter(2);
    setAt_.reset();
    playAt_ = time + setup_.setDuration;
    placeBall_ = true;
  }
  if (playAt_ && time >= *playAt_) {
    enter(3);
    playAt_.reset();
  }
  if (state_ == 3 && !playingSince_) playingSince_ = time;
  drain(time);
  // A change goes out at once (a new state, a penalty), as the GameController sends on every change.
  if (changed || state_ != sentState_ || time - lastSend_ >= kSendInterval - 1e-9) broadcast(time);
}

bool GameControllerBroadcaster::goal(bool ownTeamScored, double time) {
  if (state_ != 3) return false;
  ++score_[ownTeamScored ? 0 : 1];
  state_ = 1;
  stateSince_ = time;
  kickOff_ = ownTeamScored ? "opponent" : "own";
  setAt_ = time + setup_.readyAfterGoal;
  playAt_.reset();
  return true;
}

bool GameControllerBroadcaster::takeBallPlacement() {
  const bool place = placeBall_;
  placeBall_ = false;
  return place;
}

void GameControllerBroadcaster::broadcast(double time) {
  const std::vector<std::uint8_t> bytes = packet(time);
  ++packetNumber_;
  lastSend_ = time;
  sentState_ = state_;
  if (!sender_->send(destination_, bytes.data(), bytes.size())) return;
  ++packetsSent_;
  const auto deadline = std::chrono::steady_clock::now() + kDeliveryWait;
  std::uint8_t buffer[kBufferSize];
  while (std::chrono::steady_clock::now() < deadline) {
    if (const auto n = listener_->receive(buffer, sizeof buffer)) {
      records_.push_back({time, false, std::vector<std::uint8_t>(buffer, buffer + std::min(*n, kBufferSize))});
      if (records_.back().bytes == bytes) return;
      continue;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
}

void GameControllerBroadcaster::drain(double time) {
  std::uint8_t buffer[kBufferSize];
  while (const auto n = returns_->receive(buffer, sizeof buffer))
    records_.push_back({time, true, std::vector<std::uint8_t>(buffer, buffer + std::min(*n, kBufferSize))});
}

void GameControllerBroadcaster::writeRecords(const std::filesystem::path& directory) const {
  std::filesystem::create_directories(directory);
  std::ofstream index(directory / "index.csv");
  index << "time,kind,file,bytes\n";
  for (std::size_t i = 0; i < records_.size(); ++i) {
    const Record& r = records_[i];
    char name[64];
    std::snprintf(name, sizeof name, "%05zu-%s.bin", i, r.returnPacket ? "return" : "gamecontroller");
    std::ofstream out(directory / name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(r.bytes.data()), static_cast<std::streamsize>(r.bytes.size()));
    index << r.time << ',' << (r.returnPacket ? "return" : "gamecontroller") << ',' << name << ',' << r.bytes.size()
          << '\n';
  }
  if (!index) throw std::runtime_error("cannot write " + (directory / "index.csv").string());
}

}  // namespace fovea
